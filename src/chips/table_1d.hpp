#pragma once

#include <vector>

namespace tachopll {

/// A function of one variable given at knots, interpolated linearly between them and
/// extrapolated linearly from the end segments (datasheet rows given at 5/10/15 V, say).
struct Table1D {
  std::vector<double> x;  ///< strictly increasing knots.
  std::vector<double> y;  ///< values at the knots, same size as x.

  /// y(x) by linear interpolation; outside [x.front(), x.back()] by extending the end segment.
  double operator()(double at) const;
};

}  // namespace tachopll
