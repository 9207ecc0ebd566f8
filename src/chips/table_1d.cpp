#include "chips/table_1d.hpp"

#include <algorithm>
#include <stdexcept>

namespace tachopll {

double Table1D::operator()(double at) const {
  if (x.empty() || x.size() != y.size()) throw std::logic_error("Table1D: empty or mismatched");
  if (x.size() == 1) return y.front();
  size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  i = std::clamp<size_t>(i, 1, x.size() - 1);
  const double t = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + t * (y[i] - y[i - 1]);
}

}  // namespace tachopll
