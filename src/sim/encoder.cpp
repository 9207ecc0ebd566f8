#include "sim/encoder.hpp"

#include <algorithm>
#include <cmath>

#include "sim/random.hpp"

namespace tachopll {
namespace {

double Poly(const std::array<double, 6>& c, double x) {
  return c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * (c[4] + x * c[5]))));
}
double DPoly(const std::array<double, 6>& c, double x) {
  return c[1] + x * (2 * c[2] + x * (3 * c[3] + x * (4 * c[4] + x * 5 * c[5])));
}

// The τ in [a, b] where the monotonic polynomial reaches `level` (Newton, kept in the bracket,
// bisection when Newton leaves it; to 1e-13 s).
double Solve(const std::array<double, 6>& c, double level, double a, double b) {
  double fa = Poly(c, a) - level;
  double x = 0.5 * (a + b);
  for (int i = 0; i < 100; ++i) {
    const double f = Poly(c, x) - level;
    if ((f < 0) == (fa < 0)) {
      a = x;
      fa = f;
    } else {
      b = x;
    }
    const double d = DPoly(c, x);
    double next = d != 0.0 ? x - f / d : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (std::abs(next - x) < 1e-13 || b - a < 1e-13) return next;
    x = next;
  }
  return x;
}

}  // namespace

EncoderModel EncoderModel::FromSpec(const Spec& spec, std::uint64_t seed) {
  EncoderModel e;
  e.holes = spec.encoder.holes;
  e.turns_per_wheel_turn = spec.encoder.turns_per_wheel_turn;
  e.wheel_diameter_m = spec.wheel.diameter.value();
  e.duty_cycle = spec.encoder.duty_cycle;
  e.edge_jitter_s = spec.encoder.edge_jitter.value();
  e.hole_position_error_rad = spec.encoder.hole_position_error_rad;
  e.seed = seed;
  return e;
}

double EncoderModel::CyclesPerMetre() const {
  return holes * turns_per_wheel_turn / (3.14159265358979323846 * wheel_diameter_m);
}

std::vector<EncoderEdge> EncoderModel::Edges(const MotorTrajectory& motion, Second t0,
                                             Second t1) const {
  NormalSource rng(seed);
  // Hole offsets in cycles, bounded so that a hole never swallows its neighbour's edge.
  const double limit = 0.45 * std::min(duty_cycle, 1.0 - duty_cycle);
  std::vector<double> delta(static_cast<size_t>(holes));
  for (double& d : delta) {
    d = std::clamp(rng.Next(hole_position_error_rad * holes / (2 * 3.14159265358979323846)),
                   -limit, limit);
  }
  const double k = CyclesPerMetre();
  std::vector<EncoderEdge> edges;
  const double lo = t0.value(), hi = t1.value();

  // Levels (in cycles) in ascending order around cycle m: rising at m + δ, falling at m + duty + δ.
  auto level_of = [&](long index) {  // index = 2m (rising) or 2m + 1 (falling)
    const long m = index >= 0 ? index / 2 : -((-index + 1) / 2);
    const bool rising = index - 2 * m == 0;
    const long hole = ((m % holes) + holes) % holes;
    return m + (rising ? 0.0 : duty_cycle) + delta[static_cast<size_t>(hole)];
  };
  auto is_rising = [](long index) { return (index % 2 + 2) % 2 == 0; };

  for (size_t i = 0; i < motion.intervals(); ++i) {
    const double ta = motion.t(i), tb = motion.t(i + 1);
    if (tb <= lo || ta >= hi) continue;
    const auto& c = motion.coefficients(i);
    // Split where the wheel stops or turns so that every piece is monotonic in s.
    std::vector<double> cuts{0.0};
    const int probes = 8;
    for (int p = 1; p <= probes; ++p) {
      const double xa = (tb - ta) * (p - 1) / probes, xb = (tb - ta) * p / probes;
      if ((DPoly(c, xa) > 0) != (DPoly(c, xb) > 0)) {
        double a = xa, b = xb;
        for (int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (a + b);
          if ((DPoly(c, mid) > 0) == (DPoly(c, a) > 0)) a = mid; else b = mid;
        }
        cuts.push_back(0.5 * (a + b));
      }
    }
    cuts.push_back(tb - ta);
    for (size_t p = 0; p + 1 < cuts.size(); ++p) {
      const double xa = cuts[p], xb = cuts[p + 1];
      const double pa = Poly(c, xa) * k, pb = Poly(c, xb) * k;
      if (pa == pb) continue;
      const bool forward = pb > pa;
      const double plo = std::min(pa, pb), phi = std::max(pa, pb);
      // Candidate level indices whose level lies in (plo, phi]; hole offsets are below ½ cycle.
      long first = static_cast<long>(std::floor(plo)) * 2 - 2;
      const long last = static_cast<long>(std::floor(phi)) * 2 + 3;
      std::vector<std::pair<double, bool>> found;
      for (long idx = first; idx <= last; ++idx) {
        const double level = level_of(idx);
        // Crossing s upward reaches a level in (pa, pb]; downward in [pb, pa).
        const bool in = forward ? (level > pa && level <= pb) : (level >= pb && level < pa);
        if (!in) continue;
        const double x = Solve(c, level / k, xa, xb);
        const double t = ta + x;
        // Moving backwards, a rising-level crossing closes the hole: a falling edge.
        const bool rising = forward ? is_rising(idx) : !is_rising(idx);
        found.emplace_back(t, rising);
      }
      std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
        return a.first < b.first;
      });
      for (const auto& [t, rising] : found) {
        if (t >= lo && t < hi) edges.push_back({t, rising});
      }
    }
  }
  if (edge_jitter_s > 0.0) {
    for (EncoderEdge& e : edges) e.t += rng.Next(edge_jitter_s);
    // Jitter larger than the edge spacing must not reorder the wave: keep it a valid sequence.
    for (size_t i = 1; i < edges.size(); ++i) edges[i].t = std::max(edges[i].t, edges[i - 1].t);
  }
  return edges;
}

}  // namespace tachopll
