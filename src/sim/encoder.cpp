#include "sim/encoder.hpp"

#include <algorithm>
#include <array>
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
  // The first guess on the chord: a 1 ms piece is nearly linear (the chord's error is of order the
  // curvature times the piece's length squared), so Newton needs fewer steps than from the midpoint.
  const double fb = Poly(c, b) - level;
  double x = fb != fa ? a + (b - a) * (fa / (fa - fb)) : 0.5 * (a + b);
  if (!(x > a && x < b)) x = 0.5 * (a + b);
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
    // The bracket is closed: a step onto its end is kept. Where Newton had landed on the root, the
    // bracket's end moved there (b = x, f = 0) and the next step stays on it; an open bracket
    // turned that step into a bisection, and the solve then halved its way to the root in 10 to
    // 30 steps (13 a solve on average at the 16.8 kHz sweep point, against 1.9 now).
    if (!(next >= a && next <= b)) next = 0.5 * (a + b);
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
  e.multiplier = Multiplier(spec.pll.front_end);
  e.pulse_s = FrontEndPulseS(spec);
  e.channels = spec.encoder.channels;
  e.phase_error_deg = spec.encoder.phase_error_deg;
  return e;
}

double FrontEndPulseS(const Spec& spec) {
  const int k = Multiplier(spec.pll.front_end);
  if (k == 1) return 0.0;
  const double d = spec.encoder.duty_cycle, q = 0.25 + spec.encoder.phase_error_deg / 360.0;
  std::vector<double> at{0.0, d};
  if (k == 4) at.insert(at.end(), {q, std::fmod(d + q, 1.0)});
  std::sort(at.begin(), at.end());
  double gap = 1.0 - at.back() + at.front();
  for (size_t i = 1; i < at.size(); ++i) gap = std::min(gap, at[i] - at[i - 1]);
  const double f = spec.encoder.holes * spec.encoder.turns_per_wheel_turn * spec.motion.max_speed.value() /
                   (3.14159265358979323846 * spec.wheel.diameter.value());
  return 0.25 * gap / (1.05 * f);
}

EncoderModel EncoderModel::ChannelB() const {
  EncoderModel b = *this;
  b.channel_offset_cycles = 0.25 + phase_error_deg / 360.0;
  return b;
}

double EncoderModel::CyclesPerMetre() const {
  return holes * turns_per_wheel_turn / (3.14159265358979323846 * wheel_diameter_m);
}

namespace {

// Hole offsets in cycles (normal, fixed per hole, seeded), bounded so that a hole never swallows
// its neighbour's edge.
std::vector<double> HoleOffsets(const EncoderModel& e, NormalSource& rng) {
  const double limit = 0.45 * std::min(e.duty_cycle, 1.0 - e.duty_cycle);
  std::vector<double> delta(static_cast<size_t>(e.holes));
  for (double& d : delta) {
    d = std::clamp(rng.Next(e.hole_position_error_rad * e.holes / (2 * 3.14159265358979323846)),
                   -limit, limit);
  }
  return delta;
}

// The points in [0, tb − ta] where the wheel stops or turns (ds/dt changes sign), so that every
// piece between them is monotonic in s: 0, at most one per probe span, and the length. A fixed
// array, not a vector: Edges asks this of every 1 ms interval of the motor grid, most of them
// with no encoder edge at all (the Pioneer's 20 s runs: ~20 000 intervals, ~2 000 edges).
struct Cuts {
  static constexpr int kProbes = 8;
  std::array<double, kProbes + 2> at{};
  int size{0};
};
Cuts MonotonicCuts(const std::array<double, 6>& c, double length) {
  Cuts cuts;
  cuts.at[cuts.size++] = 0.0;
  constexpr int probes = Cuts::kProbes;
  // The slope's sign at each probe point, each evaluated once (span p is [x_{p−1}, x_p]).
  std::array<bool, probes + 1> up{};
  for (int p = 0; p <= probes; ++p) up[static_cast<size_t>(p)] = DPoly(c, length * p / probes) > 0;
  for (int p = 1; p <= probes; ++p) {
    if (up[static_cast<size_t>(p - 1)] == up[static_cast<size_t>(p)]) continue;
    const double xa = length * (p - 1) / probes, xb = length * p / probes;
    double a = xa, b = xb;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (a + b);
      if ((DPoly(c, mid) > 0) == (DPoly(c, a) > 0)) a = mid; else b = mid;
    }
    cuts.at[cuts.size++] = 0.5 * (a + b);
  }
  cuts.at[cuts.size++] = length;
  return cuts;
}

// Level index 2m is the rising edge of cycle m (at m + δ), 2m + 1 its falling edge (m + duty + δ).
struct Levels {
  Levels(const EncoderModel& encoder, const std::vector<double>& offsets) : e(encoder), delta(offsets) {
    for (double d : delta) {
      dmin = std::min(dmin, d);
      dmax = std::max(dmax, d);
    }
  }
  const EncoderModel& e;
  const std::vector<double>& delta;
  double dmin{0.0}, dmax{0.0};  ///< the hole offsets' extremes (cycles)
  double Of(long index) const {
    const long m = index >= 0 ? index / 2 : -((-index + 1) / 2);
    const bool rising = index - 2 * m == 0;
    const long hole = ((m % e.holes) + e.holes) % e.holes;
    return m + (rising ? 0.0 : e.duty_cycle) + delta[static_cast<size_t>(hole)] + e.channel_offset_cycles;
  }
  static bool Rising(long index) { return (index % 2 + 2) % 2 == 0; }
  /// Whether some level may lie in [lo, hi] (cycles): every rising level lies in
  /// m + offset + [dmin, dmax] and every falling one in m + offset + duty + [dmin, dmax] for an
  /// integer m; a band that misses [lo, hi] by more than the slack cannot hold one. The slack,
  /// 1e-9 cycles plus 1e-12 of the cycle count, covers the rounding of Of's sum and of this
  /// test's (a few ulps, 2.2e-16 of the count each) many times over.
  bool MayHoldLevel(double lo, double hi) const {
    const double slack = 1e-9 + 1e-12 * (std::abs(lo) + std::abs(hi));
    const auto band_hit = [&](double start) {
      const double a = lo - start - (dmax - dmin) - slack, b = hi - start + slack;
      return std::floor(b) >= std::ceil(a);
    };
    const double off = e.channel_offset_cycles + dmin;
    return band_hit(off) || band_hit(off + e.duty_cycle);
  }
};

// The edges of one monotonic piece [xa, xb] of interval i, in time order, into `found` (cleared
// first; the caller's buffer, so that a piece with no edge allocates nothing).
void PieceEdges(const Levels& levels, const std::array<double, 6>& c, double ta, double xa, double xb, double k,
                std::vector<std::pair<double, bool>>& found) {
  found.clear();
  const double pa = Poly(c, xa) * k, pb = Poly(c, xb) * k;
  if (pa == pb) return;
  const bool forward = pb > pa;
  const double plo = std::min(pa, pb), phi = std::max(pa, pb);
  // Most 1 ms pieces of a slow encoder hold no edge: a test on the levels' bands saves the
  // candidates' index arithmetic (two divisions by the hole count each).
  if (!levels.MayHoldLevel(plo, phi)) return;
  // Candidate level indices whose level lies in (plo, phi]; hole offsets are below ½ cycle.
  const long first = static_cast<long>(std::floor(plo)) * 2 - 2;
  const long last = static_cast<long>(std::floor(phi)) * 2 + 3;
  for (long idx = first; idx <= last; ++idx) {
    const double level = levels.Of(idx);
    // Crossing s upward reaches a level in (pa, pb]; downward in [pb, pa).
    const bool in = forward ? (level > pa && level <= pb) : (level >= pb && level < pa);
    if (!in) continue;
    // Moving backwards, a rising-level crossing closes the hole: a falling edge.
    const bool rising = forward ? Levels::Rising(idx) : !Levels::Rising(idx);
    found.emplace_back(ta + Solve(c, level / k, xa, xb), rising);
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
}

}  // namespace

std::vector<EncoderEdge> EncoderModel::Edges(const MotorTrajectory& motion, Second t0,
                                             Second t1) const {
  NormalSource rng(seed);
  const std::vector<double> delta = HoleOffsets(*this, rng);
  const Levels levels{*this, delta};
  const double k = CyclesPerMetre();
  std::vector<EncoderEdge> edges;
  const double lo = t0.value(), hi = t1.value();
  std::vector<std::pair<double, bool>> found;
  for (size_t i = 0; i < motion.intervals(); ++i) {
    const double ta = motion.t(i), tb = motion.t(i + 1);
    if (tb <= lo || ta >= hi) continue;
    const auto& c = motion.coefficients(i);
    const Cuts cuts = MonotonicCuts(c, tb - ta);
    for (int p = 0; p + 1 < cuts.size; ++p) {
      PieceEdges(levels, c, ta, cuts.at[static_cast<size_t>(p)], cuts.at[static_cast<size_t>(p + 1)], k, found);
      for (const auto& [t, rising] : found) {
        if (t >= lo && t < hi) edges.push_back({t, rising});
      }
    }
  }
  if (edge_jitter_s > 0.0) {
    // B's sensor jitters on its own: a stream of its own after the disc's (shared) hole errors.
    if (channel_offset_cycles != 0.0) rng = NormalSource(seed * 6364136223846793005ull + 1442695040888963407ull);
    for (EncoderEdge& e : edges) e.t += rng.Next(edge_jitter_s);
    // Jitter larger than the edge spacing must not reorder the wave: keep it a valid sequence.
    for (size_t i = 1; i < edges.size(); ++i) edges[i].t = std::max(edges[i].t, edges[i - 1].t);
  }
  return edges;
}

std::vector<EncoderEdge> EncoderModel::SigEdges(const MotorTrajectory& motion, Second t0, Second t1) const {
  std::vector<EncoderEdge> a = Edges(motion, t0, t1);
  if (multiplier <= 1) return a;
  std::vector<double> toggles;
  toggles.reserve(4 * a.size());
  for (const EncoderEdge& e : a) toggles.push_back(e.t);
  if (multiplier >= 4) {
    for (const EncoderEdge& e : ChannelB().Edges(motion, t0, t1)) toggles.push_back(e.t);
  }
  // Each channel's edges come in time order (Edges), so the toggles are a merge of sorted runs,
  // not a sort: A (and B), then the same shifted by the pulse. The same sequence as sorting.
  if (multiplier >= 4) std::inplace_merge(toggles.begin(), toggles.begin() + static_cast<long>(a.size()), toggles.end());
  const size_t n = toggles.size();
  for (size_t i = 0; i < n; ++i) toggles.push_back(toggles[i] + pulse_s);
  std::inplace_merge(toggles.begin(), toggles.begin() + static_cast<long>(n), toggles.end());
  std::vector<EncoderEdge> sig;
  sig.reserve(toggles.size());
  bool high = false;
  for (size_t i = 0; i < toggles.size(); ++i) {
    // Two toggles at the same instant leave the output where it was.
    if (i + 1 < toggles.size() && toggles[i + 1] == toggles[i]) {
      ++i;
      continue;
    }
    high = !high;
    if (toggles[i] >= t0.value() && toggles[i] < t1.value()) sig.push_back({toggles[i], high});
  }
  return sig;
}

}  // namespace tachopll
