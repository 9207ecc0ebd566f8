#include "sim/direction_detector.hpp"

namespace tachopll {

std::vector<bool> ForwardFlags(const std::vector<EncoderEdge>& a, const std::vector<EncoderEdge>& b,
                               const std::vector<double>& times) {
  std::vector<bool> out;
  out.reserve(times.size());
  bool forward = true;
  bool b_high = !b.empty() && !b.front().rising;
  size_t ia = 0, ib = 0;
  for (double t : times) {
    for (; ia < a.size() && a[ia].t <= t; ++ia) {
      if (a[ia].rising) continue;
      // B's level at A's falling edge: B's edges at or before it.
      for (; ib < b.size() && b[ib].t <= a[ia].t; ++ib) b_high = b[ib].rising;
      forward = b_high;
    }
    out.push_back(forward);
  }
  return out;
}

}  // namespace tachopll
