#include "sim/loop_settling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tachopll {

double SlowestSettlingTimeS(const PllCircuit& c, double f_hz) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double v = c.vco.InputFor(f_hz);
  const double kv = 2 * kPi * c.vco.GainHzPerV(v);
  const double vdd = c.vdd.value();
  const double r1 = c.filter.r3.value() + c.filter.drive_resistance.value();
  const double r4 = c.filter.kind == LoopFilterKind::kLagLead ? c.filter.r4.value() : 0.0;
  const double c2 = c.filter.c2.value();
  // a·s² + b·s + k = 0 in both models.
  double a = 0.0, b = 0.0, k = 0.0;
  if (c.comparator == PhaseComparator::kPc1) {
    k = vdd / kPi * kv;
    a = (r1 + r4) * c2;
    b = 1.0 + k * r4 * c2;
  } else {
    const double ki = std::min(v, vdd - v) / (2 * kPi * (r1 + r4));
    k = ki * kv;
    a = c2;
    b = k * r4 * c2;
  }
  if (!(k > 0.0) || !(a > 0.0) || !(b > 0.0)) return kInf;
  const double disc = b * b - 4.0 * a * k;
  // Underdamped: both roots decay at b/(2a). Overdamped: the slow root, in the form that does not
  // cancel, 2k/(b + √disc).
  const double sigma = disc < 0.0 ? b / (2.0 * a) : 2.0 * k / (b + std::sqrt(disc));
  if (!(sigma > 0.0)) return kInf;
  double slowest = 1.0 / sigma;
  for (const PostFilterStage& p : c.filter.post) slowest = std::max(slowest, p.TimeConstant());
  return slowest;
}

}  // namespace tachopll
