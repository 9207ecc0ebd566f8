#include "sim/loop_settling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tachopll {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// 1/σ of a·s² + b·s + k = 0, σ the smallest decay rate of its roots; +∞ without a bound.
double SlowRootTimeConstant(double a, double b, double k) {
  if (!(k > 0.0) || !(a > 0.0) || !(b > 0.0)) return kInf;
  const double disc = b * b - 4.0 * a * k;
  // Underdamped: both roots decay at b/(2a). Overdamped: the slow root, in the form that does not
  // cancel, 2k/(b + √disc).
  const double sigma = disc < 0.0 ? b / (2.0 * a) : 2.0 * k / (b + std::sqrt(disc));
  return sigma > 0.0 ? 1.0 / sigma : kInf;
}

}  // namespace

double SlowestSettlingTimeS(const PllCircuit& c, double f_hz) {
  const double v = c.vco.InputFor(f_hz);
  const double kv = 2 * kPi * c.vco.GainHzPerV(v);
  const double vdd = c.vdd.value();
  const double r1 = c.filter.r3.value() + c.filter.drive_resistance.value();
  const double r4 = c.filter.kind == LoopFilterKind::kLagLead ? c.filter.r4.value() : 0.0;
  const double c2 = c.filter.c2.value();
  double loop = kInf;
  if (c.comparator == PhaseComparator::kPc1) {
    const double k = vdd / kPi * kv;
    loop = SlowRootTimeConstant((r1 + r4) * c2, 1.0 + k * r4 * c2, k);
  } else {
    // The pump current differs up (VDD − V) and down (V). Underdamped, the smaller is the slower
    // loop; overdamped, the slow root tends to 1/(R4·C2) from above as the gain grows, so the
    // larger can be: both are taken, the slower kept.
    loop = 0.0;
    for (double drive : {v, vdd - v}) {
      const double k = drive / (2 * kPi * (r1 + r4)) * kv;
      loop = std::max(loop, SlowRootTimeConstant(c2, k * r4 * c2, k));
    }
  }
  if (!std::isfinite(loop)) return kInf;
  // The post-filter sections follow the loop in cascade: a section whose time constant is near
  // another's makes a double pole, which decays as (1 + t/τ)·e^(−t/τ). The sum of the time
  // constants bounds the cascade's slowest tail whatever their spacing.
  double total = loop;
  for (const PostFilterStage& p : c.filter.post) total += p.TimeConstant();
  return total;
}

}  // namespace tachopll
