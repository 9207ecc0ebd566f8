#include "sim/small_signal_pll_model.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <unsupported/Eigen/FFT>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "sim/averaged_pll_simulator.hpp"

namespace tachopll {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
// φ, V_C2, w and up to this many post-filter sections (the designs use at most two).
constexpr int kMaxPost = 5;
constexpr int kMaxStates = 3 + kMaxPost;
// A deviation this many cycles from the locked phase: the linear loop has run away (an unstable
// design); the reading freezes and the run counts the most slips the cost counts.
constexpr double kRunawayCycles = 50.0;
constexpr int kRunawaySlips = 20;

using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates + 3, kMaxStates + 3>;
using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates + 3, 1>;
using Row = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxStates>;

// x(t + h) = Φx + Γ_u·u + Γ_Δ·(u' − u) + Γ_e for x' = Ax + Bu + e with u linear over the step.
struct Step {
  Mat phi;
  Vec gu, gd, ge;
};

Step Discretise(const Mat& a, const Vec& b, const Vec& e, double h) {
  const int n = static_cast<int>(a.rows());
  Mat m = Mat::Zero(n + 3, n + 3);
  m.topLeftCorner(n, n) = a;
  m.block(0, n, n, 1) = b;
  m(n, n + 1) = 1.0 / h;
  m.block(0, n + 2, n, 1) = e;
  const Mat x = (m * h).exp();
  return {x.topLeftCorner(n, n), x.block(0, n, n, 1), x.block(0, n + 1, n, 1), x.block(0, n + 2, n, 1)};
}

// One affine model of the loop: x' = Ax + Bf_in + e, V̄ and the reading (before its offset) as
// rows over the state.
struct Side {
  Mat a;
  Vec b, e;
  Row vbar, y;
  double vbar0{0.0}, y0{0.0};
  bool has_sparse{false}, has_dense{false};
  Step sparse, dense;
};

// The loop linearised at one SIG frequency (the class comment).
struct GridPoint {
  double f{0.0};
  Side lin;
  double ripple{0.0};    // PC1: the ripple's RMS (V); PC2: per cycle of pulse (V)
  double disc_v2{0.0};   // the disc's phase noise at the reading, mean square (V²)
  double disc_peak{0.0}; // its peak at the comparator (cycles)
};

// Bands of the disc's spectrum and the edges it is estimated from.
constexpr int kDiscBands = 32;
constexpr size_t kDiscEdges = 4096;
constexpr size_t kDiscMinEdges = 32;

}  // namespace

DiscPhaseNoise DiscPhaseNoise::FromEdges(const std::vector<EncoderEdge>& edges, const MotorTrajectory& motion,
                                         double sig_cycles_per_metre, double t_from, double t_reference) {
  DiscPhaseNoise out;
  std::vector<double> d;
  d.reserve(kDiscEdges);
  // The window starts at the reference edge (the first rising edge at or after t_reference), so
  // that its deviation is read on the window's own line, not extrapolated from it.
  const double start = std::max(t_from, t_reference);
  for (const EncoderEdge& e : edges) {
    if (!e.rising || e.t < start) continue;
    d.push_back(motion.Position(Second(e.t)).value() * sig_cycles_per_metre);
    if (d.size() == kDiscEdges) break;
  }
  const size_t n = d.size();
  if (n < kDiscMinEdges) return out;
  // d_k = k − θ(t_k), less its line: a constant phase and a speed offset are not noise.
  double sk = 0, sd = 0, skk = 0, skd = 0;
  for (size_t k = 0; k < n; ++k) {
    d[k] = static_cast<double>(k) - d[k];
    const double kk = static_cast<double>(k);
    sk += kk;
    sd += d[k];
    skk += kk * kk;
    skd += kk * d[k];
  }
  const double nn = static_cast<double>(n);
  const double slope = (nn * skd - sk * sd) / (nn * skk - sk * sk), icpt = (sd - slope * sk) / nn;
  double var = 0.0, peak = 0.0;
  for (size_t k = 0; k < n; ++k) {
    d[k] -= icpt + slope * static_cast<double>(k);
    var += d[k] * d[k];
    peak = std::max(peak, std::abs(d[k]));
  }
  var /= nn;
  if (!(std::sqrt(var) > 1e-9)) return out;
  out.peak_factor = peak / std::sqrt(var);
  out.reference_factor = std::abs(d[0]) / std::sqrt(var);
  // The periodogram: |D_m|²/n² at ν = m/n, doubled for m < n/2 (the negative frequencies), so
  // that Σ over m = 1 … n/2 is the variance (Parseval).
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, d);
  const double lo = std::log(1.0 / nn), hi = std::log(0.5);
  std::vector<double> power(kDiscBands, 0.0), moment(kDiscBands, 0.0);
  for (size_t m = 1; m <= n / 2; ++m) {
    const double nu = static_cast<double>(m) / nn;
    const double p = std::norm(spectrum[m]) / (nn * nn) * (2 * m == n ? 1.0 : 2.0);
    const int b = std::clamp(static_cast<int>((std::log(nu) - lo) / (hi - lo) * kDiscBands), 0, kDiscBands - 1);
    power[static_cast<size_t>(b)] += p;
    moment[static_cast<size_t>(b)] += p * nu;
  }
  for (int b = 0; b < kDiscBands; ++b) {
    if (!(power[static_cast<size_t>(b)] > 0)) continue;
    out.nu.push_back(moment[static_cast<size_t>(b)] / power[static_cast<size_t>(b)]);
    out.power.push_back(power[static_cast<size_t>(b)]);
  }
  return out;
}

SmallSignalPllModel::SmallSignalPllModel(const PllCircuit& circuit, double sig_duty)
    : c_(circuit), duty_(std::clamp(sig_duty, 0.01, 0.99)) {}

SmallSignalRun SmallSignalPllModel::Run(const MotorTrajectory& motion, double sig_cycles_per_metre,
                                        const PllRunOptions& o, double kick_s, double kick_cycles,
                                        double score_from_s, const DiscPhaseNoise* disc) const {
  SmallSignalRun out;
  PllRunResult& r = out.pll;
  const double fs = c_.adc.sample_rate.value(), t_end = o.t_end.value();
  const long last = static_cast<long>(std::floor(t_end * fs + 1e-9));
  const int m = static_cast<int>(c_.filter.post.size());
  if (!std::isnan(o.unlocked_vco_in) || last < 0 || m > kMaxPost || !(sig_cycles_per_metre > 0)) {
    r.status = SimulationStatus::kFailed;
    r.message = "small-signal model: an unlocked start, no sample instant or more post-filter sections than it takes";
    return out;
  }
  // The sampled instants, as PllSimulator's: every stride-th outside the dense stretch
  // [dense_index, dense_end_index), all inside it.
  const long stride = std::max(o.sparse_stride, 1);
  const DenseStretch stretch = DenseStretchOf(o, fs, last);
  const long dense_index = stretch.begin, dense_end_index = stretch.end;
  r.dense_begin_instant = dense_index;
  std::vector<long> instants;
  for (long k = 0; k <= last; k += k < dense_index || k >= dense_end_index ? stride : 1) instants.push_back(k);
  std::vector<double> sig(instants.size());
  double f_lo = std::max(o.initial_frequency_hz, 1e-6), f_hi = f_lo;
  for (size_t j = 0; j < instants.size(); ++j) {
    const double t = static_cast<double>(instants[j]) / fs;
    sig[j] = std::max(motion.Speed(Second(t)).value() * sig_cycles_per_metre, 1e-6);
    f_lo = std::min(f_lo, sig[j]);
    f_hi = std::max(f_hi, sig[j]);
  }

  const bool pc1 = c_.comparator == PhaseComparator::kPc1;
  const double r4 = c_.filter.kind == LoopFilterKind::kLagLead ? c_.filter.r4.value() : 0.0;
  const double rr = c_.filter.r3.value() + c_.filter.drive_resistance.value() + r4;
  const double c2 = c_.filter.c2.value(), vdd = c_.vdd.value();
  const double lsb = c_.adc.vref.value() / std::ldexp(1.0, c_.adc.bits);
  const std::int64_t max_code = static_cast<std::int64_t>(std::ldexp(1.0, c_.adc.bits)) - 1;
  double out_gain = 1.0;
  for (const PostFilterStage& s : c_.filter.post) out_gain *= s.Gain();
  const double out_offset = out_gain * c_.demod_offset.value();
  const int n = 3 + m;

  // The grid: kGridPerE points per factor e over [f_lo, f_hi].
  const double span = std::log(f_hi / f_lo);
  const int points = 1 + static_cast<int>(std::ceil(kGridPerE * span));
  const double pitch = points > 1 ? span / (points - 1) : 1.0;
  std::vector<GridPoint> grid(static_cast<size_t>(points));
  std::vector<bool> built(grid.size(), false);
  const auto point = [&](double f) -> GridPoint& {
    const int j = points > 1 ? std::clamp(static_cast<int>(std::lround(std::log(f / f_lo) / pitch)), 0, points - 1) : 0;
    GridPoint& g = grid[static_cast<size_t>(j)];
    if (built[static_cast<size_t>(j)]) return g;
    built[static_cast<size_t>(j)] = true;
    g.f = f_lo * std::exp(pitch * j);
    const double vg = c_.vco.InputFor(g.f), kf = c_.vco.GainHzPerV(vg);
    // i = cφ·φ + cV·V_C2 + cw·w + i0 (the class comment).
    const double delay = pc1 ? 1.0 / (4 * g.f) : 1.0 / (2 * g.f);
    const auto fill = [&](Side& d, double cphi, double cv, double cw, double i0) {
      d.a = Mat::Zero(n, n);
      d.b = Vec::Zero(n);
      d.e = Vec::Zero(n);
      d.vbar = Row::Zero(n);
      d.vbar(0) = r4 * cphi;
      d.vbar(1) = 1.0 + r4 * cv;
      d.vbar(2) = r4 * cw;
      d.vbar0 = r4 * i0;
      d.a.row(0) = -kf * d.vbar;
      d.b(0) = 1.0;
      d.e(0) = -g.f + kf * vg - kf * d.vbar0;
      d.a(1, 0) = cphi / c2;
      d.a(1, 1) = cv / c2;
      d.a(1, 2) = cw / c2;
      d.e(1) = i0 / c2;
      d.a(2, 0) = 2.0 / delay;
      d.a(2, 2) = -2.0 / delay;
      Row u = Row::Zero(n);
      double u0 = 0.0;
      if (c_.filter.read_c2_node) {
        u(1) = 1.0;
      } else {
        u = d.vbar;
        u0 = d.vbar0;
      }
      for (int k = 0; k < m; ++k) {
        const PostFilterStage& st = c_.filter.post[static_cast<size_t>(k)];
        const double tau = st.TimeConstant(), gk = st.Gain();
        d.a.row(3 + k) = (gk / tau) * u;
        d.a(3 + k, 3 + k) -= 1.0 / tau;
        d.e(3 + k) = gk / tau * u0;
        u = Row::Zero(n);
        u(3 + k) = 1.0;
        u0 = 0.0;
      }
      d.y = u;
      d.y0 = u0 - out_offset;
    };
    double lag = 0.0;
    if (pc1) {
      double lo = 0.02, hi = 0.48;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (XorMeanDrive(mid, duty_) * vdd < vg ? lo : hi) = mid;
      }
      lag = 0.5 * (lo + hi);
      const double d = 1e-4, slope = (XorMeanDrive(lag + d, duty_) - XorMeanDrive(lag - d, duty_)) / (2 * d);
      const double a = vdd * slope / rr;
      fill(g.lin, -a, -1.0 / rr, 2 * a, vdd * (XorMeanDrive(lag, duty_) - slope * lag) / rr);
    } else {
      // The geometric mean of the up and down pulses' current per cycle of width, (VDD − V)/R and
      // V/R: on a noisy disc the lock shifts until the weaker side's pulses balance the stronger
      // side's, and the mean slope there lies near √(up·down) (a Gaussian phase noise with up/down
      // = 4 gives 1.87× the down slope; √4 = 2). The arithmetic mean left the holds at the lowest
      // speed 60–110 % above the exact runs, this one 25–50 % (bench/fidelity_bench section 2).
      // Switching between the two slopes at the sample instants was tried: where the loop is
      // faster than the samples the side changes within a step, and it disagreed with the exact
      // runs by up to 3×.
      const double gain = std::sqrt(std::max(vdd - vg, 1e-3) * std::max(vg, 1e-3)) / rr;
      fill(g.lin, -gain, 0.0, 2 * gain, c_.pc2_leakage.value());
    }
    // The ripple at the locked state: PC1's XOR at its lag; PC2's pulse per cycle of width.
    constexpr double kPulse = 1e-3;
    g.ripple = pc1 ? ComparatorRippleRms(c_, duty_, vg, vg, lag, g.f)
                   : ComparatorRippleRms(c_, duty_, vg, vg, kPulse, g.f) / kPulse;
    if (disc && !disc->empty()) {
      // The disc's phase d enters as SIG's frequency does, as d': its response X = jω(jωI − A)⁻¹B
      // per cycle of d, the reading y·X and the comparator's phase X_0.
      using CMat = Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kMaxStates>;
      using CVec = Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 1, 0, kMaxStates, 1>;
      double phase2 = 0.0;
      for (size_t b = 0; b < disc->nu.size(); ++b) {
        const double w = kTwoPi * disc->nu[b] * g.f;
        const std::complex<double> jw(0.0, w);
        CMat mj = -g.lin.a.cast<std::complex<double>>();
        mj.diagonal().array() += jw;
        const CVec x = jw * mj.partialPivLu().solve(g.lin.b.cast<std::complex<double>>());
        const std::complex<double> y = (g.lin.y.cast<std::complex<double>>() * x)(0, 0);
        g.disc_v2 += disc->power[b] * std::norm(y);
        phase2 += disc->power[b] * std::norm(x(0));
      }
      // The exact run measures the phase error from its first counted edge's phase, offset by
      // that edge's own deviation (DiscPhaseNoise::reference_factor).
      g.disc_peak = (disc->peak_factor + disc->reference_factor) * std::sqrt(phase2);
    }
    return g;
  };
  const auto step = [&](Side& g, bool dense) -> const Step& {
    if (dense) {
      if (!g.has_dense) g.dense = Discretise(g.a, g.b, g.e, 1.0 / fs);
      g.has_dense = true;
      return g.dense;
    }
    if (!g.has_sparse) g.sparse = Discretise(g.a, g.b, g.e, static_cast<double>(stride) / fs);
    g.has_sparse = true;
    return g.sparse;
  };

  // The locked state at the run's start: Ax + Bf + e = 0.
  const double f0 = std::max(o.initial_frequency_hz, 1e-6);
  GridPoint& g0 = point(f0);
  const Side& s0 = g0.lin;
  Vec x = s0.a.partialPivLu().solve(-(s0.b * f0 + s0.e));
  r.samples.reserve(instants.size());
  r.min_phase_margin_rad = std::numeric_limits<double>::infinity();
  bool kicked = !(kick_s >= 0), counting = false, runaway = false;
  double phi_ref = 0.0, ripple_sum = 0.0;
  long ripple_count = 0;
  PllSample held{};
  for (size_t j = 0; j < instants.size(); ++j) {
    const double t = static_cast<double>(instants[j]) / fs;
    GridPoint* g = &g0;
    if (j > 0) {
      const double u = sig[j - 1], du = sig[j] - sig[j - 1];
      g = &point(0.5 * (sig[j - 1] + sig[j]));
      if (!runaway) {
        const Step& s = step(g->lin, stride == 1 || instants[j] - instants[j - 1] == 1);
        x = s.phi * x + s.gu * u + s.gd * du + s.ge;
      }
    }
    if (!kicked && t >= kick_s) {
      // SIG's phase jumps; the comparator's delayed phase φ_d = 2w − φ does not (the comparator
      // meets the jump at its next edge), so w moves by half of it.
      x(0) += kick_cycles;
      x(2) += 0.5 * kick_cycles;
      kicked = true;
    }
    if (instants[j] == dense_index) r.dense_begin = r.samples.size();
    if (instants[j] == dense_end_index) r.dense_end = r.samples.size();
    const double phi = x(0);
    if (t >= o.count_slips_from_s && !runaway) {
      if (!counting) {
        counting = true;
        phi_ref = phi;
      }
      const double dev = std::abs(phi - phi_ref);
      if (!std::isfinite(dev) || dev > kRunawayCycles) {
        runaway = true;
        r.cycle_slips = kRunawaySlips;
        r.max_phase_error_cycles = 1.0;
        if (r.first_slip_s < 0) r.first_slip_s = t;
      } else {
        const double worst = dev + (g ? g->disc_peak : 0.0);
        r.max_phase_error_cycles = std::max(r.max_phase_error_cycles, std::min(worst, 1.0));
        const int slips = std::min(static_cast<int>(std::floor(worst)), kRunawaySlips);
        if (slips > r.cycle_slips) {
          r.cycle_slips = slips;
          if (r.first_slip_s < 0) r.first_slip_s = t;
        }
      }
      if (pc1 && !runaway) {
        // The disc's peak phase noise moves the XOR's phase towards its limits too.
        const double peak = g ? g->disc_peak : 0.0;
        r.min_phase_margin_rad = std::min(r.min_phase_margin_rad, kTwoPi * std::min(phi - peak, 0.5 - phi - peak));
        if ((phi - peak <= 0.0 || phi + peak >= 0.5) && r.first_phase_limit_s < 0) r.first_phase_limit_s = t;
      }
    }
    PllSample s = held;
    s.t = t;
    if (!runaway) {
      const Side& d = g->lin;
      s.vco_in = std::clamp(d.vbar.dot(x) + d.vbar0, 0.0, vdd);
      s.pin10 = std::max(s.vco_in - c_.demod_offset.value(), 0.0);
      s.adc_in = std::clamp(d.y.dot(x) + d.y0, 0.0, c_.adc_clamp.value());
      const double ratio = std::floor(s.adc_in / lsb);
      s.code = ratio >= static_cast<double>(max_code) ? max_code : static_cast<std::int64_t>(std::max(ratio, 0.0));
      s.speed = c_.calibration.Speed((static_cast<double>(s.code) + 0.5) * lsb);
      held = s;
    }
    r.adc_in_max = std::max(r.adc_in_max, s.adc_in);
    if (t >= score_from_s && instants[j] % stride == 0 && !runaway) {
      // The ripple in speed: its RMS in volts times the calibration's slope at the reading.
      // PC2's pulses: their width |φ|, at most a cycle. (Adding the disc's own pulses, the mean
      // square of φ_d it causes, was tried: the holds at the lowest speed, already above the
      // exact runs, went to 2-3x them, bench/fidelity_bench section 2.)
      const double width = std::min(std::abs(phi), 1.0);
      const double volts2 = pc1 ? g->ripple * g->ripple : width * width * g->ripple * g->ripple;
      const double slope = (c_.calibration.Speed(s.adc_in + lsb) - c_.calibration.Speed(s.adc_in - lsb)) / (2 * lsb);
      ripple_sum += (volts2 + g->disc_v2) * slope * slope;
      ++ripple_count;
    }
    r.samples.push_back(s);
  }
  if (dense_index > last) r.dense_begin = r.samples.size();
  if (!std::isfinite(r.min_phase_margin_rad)) r.min_phase_margin_rad = 0.0;
  out.ripple_mean_square = ripple_count > 0 ? ripple_sum / static_cast<double>(ripple_count) : 0.0;
  const long used = static_cast<long>(std::count(built.begin(), built.end(), true));
  r.events = static_cast<long>(r.samples.size()) + used;
  r.status = SimulationStatus::kReachedEnd;
  r.message = fmt::format("small-signal model reached t = {:.6g} s: {} samples on {} grid points, {} cycle slips{}",
                          t_end, r.samples.size(), used, r.cycle_slips, runaway ? " (the loop ran away)" : "");
  return out;
}

}  // namespace tachopll
