#include "sim/averaged_pll_simulator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>

namespace tachopll {
namespace {

using Complex = std::complex<double>;
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

double Frac(double x) { return x - std::floor(x); }
// The ripple's Fourier series stops where the rest is bounded below this fraction of an LSB, or
// at this many harmonics (a short PC2 pulse has a flat spectrum: its terms fall only with H).
constexpr double kRippleTolLsb = 0.02;
constexpr int kMaxHarmonics = 32;

// SIG's phase θ_in(t) in cycles (the class comment), read with t non-decreasing: a cursor over
// the rising edges, so a run reads each edge once.
class SigPhase {
 public:
  SigPhase(const std::vector<EncoderEdge>& edges, double t_begin) : e_(edges) {
    cur_ = NextRise(0);
    while (cur_ < e_.size() && e_[cur_].t < t_begin) cur_ = NextRise(cur_ + 1);
    next_ = NextRise(cur_ + 1);
  }
  bool usable() const { return next_ < e_.size(); }
  double At(double t) {
    while (next_ < e_.size() && e_[next_].t <= t) {
      last_len_ = e_[next_].t - e_[cur_].t;
      cur_ = next_;
      next_ = NextRise(next_ + 1);
      ++k_;
    }
    const double len = next_ < e_.size() ? e_[next_].t - e_[cur_].t : last_len_;
    return static_cast<double>(k_) + (t - e_[cur_].t) / std::max(len, 1e-300);
  }

 private:
  size_t NextRise(size_t i) const {
    while (i < e_.size() && !e_[i].rising) ++i;
    return i;
  }
  const std::vector<EncoderEdge>& e_;
  size_t cur_{0}, next_{0};
  long k_{0};
  double last_len_{1.0};
};

// The overlap of [a, b) and [c, d).
double Overlap(double a, double b, double c, double d) { return std::max(0.0, std::min(b, d) - std::max(a, c)); }

// PC1's mean output (fraction of VDD) at lag ℓ ∈ [0, 1) with SIG's duty d: S high on [0, d), the
// VCO on [ℓ, ℓ + ½) of SIG's cycle, D = d + ½ − 2·|S ∩ V|.
double XorMean(double lag, double d) {
  const double both = Overlap(0, d, lag, lag + 0.5) + Overlap(0, d, lag - 1.0, lag - 0.5);
  return d + 0.5 - 2.0 * both;
}

// The intervals of SIG's cycle [0, 1) where the comparator drives (PC1: XOR high; PC2: the pulse).
struct Intervals {
  std::array<double, 8> a{}, b{};
  int n{0};
  void Add(double lo, double hi) {
    if (hi > lo) {
      a[static_cast<size_t>(n)] = lo;
      b[static_cast<size_t>(n)] = hi;
      ++n;
    }
  }
};

Intervals XorHigh(double lag, double d) {
  std::array<double, 6> cuts{0.0, d, lag, Frac(lag + 0.5), 1.0, 1.0};
  std::sort(cuts.begin(), cuts.begin() + 5);
  Intervals out;
  for (int i = 0; i + 1 < 5; ++i) {
    const double lo = cuts[static_cast<size_t>(i)], hi = cuts[static_cast<size_t>(i + 1)];
    if (hi <= lo) continue;
    const double m = 0.5 * (lo + hi);
    const bool s = m < d, v = Frac(m - lag) < 0.5;
    if (s != v) out.Add(lo, hi);
  }
  return out;
}

// The comparator ripple's Fourier series at the reading (AveragedPllSimulator's comment): for
// k = 1, 2, … calls fn(c_k, H_k), c_k the comparator waveform's k-th coefficient (drive units:
// V for PC1, A for PC2) and H_k its transfer to the reading at k·f, through the loop's
// 1/(1 + L), until the rest is bounded below kRippleTolLsb LSB or kMaxHarmonics.
template <typename Fn>
void ForEachRippleHarmonic(const PllCircuit& c, double duty, double lsb, double vc, double vin, double phi, double f,
                           Fn&& fn) {
  if (!(f > 0)) return;
  const bool pc1 = c.comparator == PhaseComparator::kPc1;
  const double r4 = c.filter.kind == LoopFilterKind::kLagLead ? c.filter.r4.value() : 0.0;
  const double r = c.filter.r3.value() + c.filter.drive_resistance.value() + r4;
  const double c2 = c.filter.c2.value(), vdd = c.vdd.value(), leak = c.pc2_leakage.value();
  Intervals iv;
  double amplitude = 0.0, loop_gain = 0.0;
  const double kf = c.vco.GainHzPerV(vin);
  if (pc1) {
    iv = XorHigh(Frac(phi), duty);
    amplitude = vdd;
    loop_gain = 2.0 * vdd * kf;
  } else {
    const double p = std::clamp(phi, -1.0, 1.0);
    const double pulse = p > 0 ? (vdd - vc) / r : -vc / r;
    if (p > 0) iv.Add(0.0, p);
    if (p < 0) iv.Add(1.0 + p, 1.0);
    amplitude = pulse - leak;
    loop_gain = kf * std::abs(pulse);
  }
  if (iv.n == 0 || amplitude == 0.0) return;
  const double tol = kRippleTolLsb * lsb;
  const Complex j(0.0, 1.0);
  // e^{−j2πk·a} and e^{−j2πk·b} by recurrence in k.
  std::array<Complex, 8> za{}, zb{}, wa{}, wb{};
  for (int i = 0; i < iv.n; ++i) {
    za[static_cast<size_t>(i)] = std::polar(1.0, -kTwoPi * iv.a[static_cast<size_t>(i)]);
    zb[static_cast<size_t>(i)] = std::polar(1.0, -kTwoPi * iv.b[static_cast<size_t>(i)]);
    wa[static_cast<size_t>(i)] = za[static_cast<size_t>(i)];
    wb[static_cast<size_t>(i)] = zb[static_cast<size_t>(i)];
  }
  for (int k = 1; k <= kMaxHarmonics; ++k) {
    const double w = kTwoPi * k * f;
    const Complex s = j * w;
    Complex h;
    Complex to_vco_in;
    if (pc1) {
      to_vco_in = (1.0 + s * (r4 * c2)) / (1.0 + s * (r * c2));
      h = c.filter.read_c2_node ? 1.0 / (1.0 + s * (r * c2)) : to_vco_in;
    } else {
      to_vco_in = r4 + 1.0 / (s * c2);
      h = c.filter.read_c2_node ? 1.0 / (s * c2) : to_vco_in;
    }
    for (const PostFilterStage& st : c.filter.post) h *= st.Gain() / (1.0 + s * st.TimeConstant());
    h /= 1.0 + loop_gain * to_vco_in / s;
    // |c_k| ≤ n·amplitude/(πk): once that bound times |H| is below tol the rest is too (|H| falls).
    const double bound = iv.n * std::abs(amplitude) / (kTwoPi * 0.5 * k) * std::abs(h);
    Complex ck(0.0, 0.0);
    for (int i = 0; i < iv.n; ++i) {
      const size_t u = static_cast<size_t>(i);
      ck += wa[u] - wb[u];
      wa[u] *= za[u];
      wb[u] *= zb[u];
    }
    ck *= amplitude / (j * (kTwoPi * k));
    fn(ck, h);
    if (bound < tol) break;
  }
}

}  // namespace

double XorMeanDrive(double lag, double duty) { return XorMean(Frac(lag), duty); }

double ComparatorRippleRms(const PllCircuit& c, double sig_duty, double vc, double vin, double phi, double f_hz) {
  const double lsb = c.adc.vref.value() / std::ldexp(1.0, c.adc.bits);
  double sum = 0.0;
  ForEachRippleHarmonic(c, std::clamp(sig_duty, 0.01, 0.99), lsb, vc, vin, phi, f_hz,
                        [&](const Complex& ck, const Complex& h) { sum += 2.0 * std::norm(ck * h); });
  return std::sqrt(sum);
}

AveragedPllSimulator::AveragedPllSimulator(const PllCircuit& circuit, double sig_duty)
    : c_(circuit), duty_(std::clamp(sig_duty, 0.01, 0.99)) {}

double AveragedPllSimulator::LoopRateHz(double f_lo_hz, double f_hi_hz) const {
  const LoopFilterParts& p = c_.filter;
  const double r4 = p.kind == LoopFilterKind::kLagLead ? p.r4.value() : 0.0;
  const double r = p.r3.value() + p.drive_resistance.value() + r4;
  const double c2 = p.c2.value(), vdd = c_.vdd.value();
  double kf = 0.0;
  constexpr int kPoints = 5;
  for (int i = 0; i < kPoints; ++i) {
    const double f = f_lo_hz + (f_hi_hz - f_lo_hz) * i / (kPoints - 1);
    kf = std::max(kf, c_.vco.GainHzPerV(c_.vco.InputFor(f)));
  }
  double w = 0.0;
  if (c_.comparator == PhaseComparator::kPc1) {
    const double k = 2.0 * vdd * kf, tau = r * c2;
    w = std::max(std::min(k, std::sqrt(k / tau)), k * r4 / r);
  } else {
    const double ip = vdd / r;
    w = std::max(std::sqrt(kf * ip / c2), kf * ip * r4);
  }
  return w / kTwoPi;
}

AveragedValidity AveragedPllSimulator::Validity(double f_lo_hz, double f_hi_hz) const {
  AveragedValidity v;
  v.loop_rate_hz = LoopRateHz(f_lo_hz, std::max(f_hi_hz, f_lo_hz));
  v.valid = v.loop_rate_hz > 0 && f_lo_hz >= kMinEdgeRateRatio * v.loop_rate_hz;
  v.step_s = v.loop_rate_hz > 0 ? 1.0 / (kStepsPerLoopPeriod * v.loop_rate_hz) : 0.0;
  return v;
}

namespace {

// One run of the averaged model (AveragedPllSimulator's comment).
class AveragedRun {
 public:
  AveragedRun(const PllCircuit& c, double duty, const std::vector<EncoderEdge>& edges, const PllRunOptions& o,
              double step)
      : c_(c),
        duty_(duty),
        o_(o),
        h_(step),
        pc1_(c.comparator == PhaseComparator::kPc1),
        r4_(c.filter.kind == LoopFilterKind::kLagLead ? c.filter.r4.value() : 0.0),
        r_(c.filter.r3.value() + c.filter.drive_resistance.value() + r4_),
        c2_(c.filter.c2.value()),
        vdd_(c.vdd.value()),
        leak_(c.pc2_leakage.value()),
        lsb_(c.adc.vref.value() / std::ldexp(1.0, c.adc.bits)),
        max_code_(static_cast<std::int64_t>(std::ldexp(1.0, c.adc.bits)) - 1),
        in_(edges, o.t_begin.value()),
        sample_in_(edges, o.t_begin.value()) {
    double gain = 1.0;
    for (const PostFilterStage& s : c.filter.post) {
      gain *= s.Gain();
      tau_.push_back(s.TimeConstant());
      gain_.push_back(s.Gain());
      decay_.push_back(std::exp(-step / s.TimeConstant()));
    }
    out_offset_ = gain * c.demod_offset.value();
  }

  PllRunResult Run();

 private:
  // The mean drive at phase φ: C2·dV_C2/dt = α − β·V_C2 (per C2), and the mean VCO_IN.
  void Drive(double vc, double phi, double& alpha, double& beta) const {
    if (pc1_) {
      const double d = XorMean(Frac(phi), duty_);
      alpha = d * vdd_ / (r_ * c2_);
      beta = 1.0 / (r_ * c2_);
      return;
    }
    (void)vc;
    const double p = std::clamp(phi, -1.0, 1.0), a = std::abs(p);
    alpha = ((p > 0 ? p * vdd_ / r_ : 0.0) + (1.0 - a) * leak_) / c2_;
    beta = a / (r_ * c2_);
  }
  double MeanCurrent(double vc, double phi) const {
    double alpha, beta;
    Drive(vc, phi, alpha, beta);
    return c2_ * (alpha - beta * vc);
  }
  double MeanVcoIn(double vc, double phi) const { return vc + r4_ * MeanCurrent(vc, phi); }
  static double Evolve(double v, double alpha, double beta, double dt) {
    const double x = beta * dt;
    if (x < 1e-9) return v + (alpha - beta * v) * dt;
    const double target = alpha / beta;
    return target + (v - target) * std::exp(-x);
  }
  // The reading before the offset, quantisation and clamp: the last post section, or the node.
  double Output(double vc, double vin) const {
    if (!post_.empty()) return post_.back();
    return c_.filter.read_c2_node ? vc : vin;
  }
  // The comparator ripple at the output at SIG phase ψ (the class comment).
  double Ripple(double vc, double vin, double phi, double f, double psi) const;
  void Sample(double t, double vc, double vin, double out, double phi, double f, double theta_in);
  void CheckPhase(double t, double theta_in, double theta_v);

  const PllCircuit& c_;
  const double duty_;
  const PllRunOptions& o_;
  const double h_;
  const bool pc1_;
  const double r4_, r_, c2_, vdd_, leak_, lsb_;
  const std::int64_t max_code_;
  SigPhase in_, sample_in_;
  std::vector<double> tau_, gain_, decay_, post_;
  double out_offset_{0.0};
  double pfd_lost_{0.0};  // PC2: the cycles the PFD lost (c in p = θ_in − θ_v − c)
  bool counting_{false};
  double e_in0_{0.0}, e_v0_{0.0}, centre_{0.0};
  PllRunResult result_;
};

double AveragedRun::Ripple(double vc, double vin, double phi, double f, double psi) const {
  const Complex zpsi = std::polar(1.0, kTwoPi * psi);
  Complex wpsi = zpsi;
  double sum = 0.0;
  ForEachRippleHarmonic(c_, duty_, lsb_, vc, vin, phi, f, [&](const Complex& ck, const Complex& h) {
    sum += 2.0 * std::real(ck * h * wpsi);
    wpsi *= zpsi;
  });
  return sum;
}

void AveragedRun::Sample(double t, double vc, double vin, double out, double phi, double f, double theta_in) {
  PllSample s;
  s.t = t;
  s.vco_in = std::clamp(vin, 0.0, vdd_);
  s.pin10 = std::max(s.vco_in - c_.demod_offset.value(), 0.0);
  const double ripple = Ripple(vc, vin, phi, f, Frac(theta_in));
  s.adc_in = std::clamp(out - out_offset_ + ripple, 0.0, c_.adc_clamp.value());
  result_.adc_in_max = std::max(result_.adc_in_max, s.adc_in);
  const double ratio = std::floor(s.adc_in / lsb_);
  s.code = ratio >= static_cast<double>(max_code_) ? max_code_ : static_cast<std::int64_t>(std::max(ratio, 0.0));
  s.speed = c_.calibration.Speed((static_cast<double>(s.code) + 0.5) * lsb_);
  result_.samples.push_back(s);
  ++result_.events;
}

// Slips and the XOR's margin at a step's end (PllSimulator's definitions, every step instead of
// every SIG rising edge).
void AveragedRun::CheckPhase(double t, double theta_in, double theta_v) {
  if (t < o_.count_slips_from_s) return;
  if (!counting_) {
    counting_ = true;
    e_in0_ = theta_in;
    e_v0_ = theta_v;
  }
  const double e = (theta_in - e_in0_) - (theta_v - e_v0_);
  result_.max_phase_error_cycles = std::max(result_.max_phase_error_cycles, std::min(std::abs(e - centre_), 1.0));
  while (std::abs(e - centre_) >= 1.0) {
    centre_ += e > centre_ ? 1.0 : -1.0;
    ++result_.cycle_slips;
    if (result_.first_slip_s < 0) result_.first_slip_s = t;
  }
  if (pc1_) {
    const double lag = Frac(theta_in - theta_v);
    result_.min_phase_margin_rad = std::min(result_.min_phase_margin_rad, kTwoPi * std::min(lag, 0.5 - lag));
    if ((lag <= 0.0 || lag >= 0.5) && result_.first_phase_limit_s < 0) result_.first_phase_limit_s = t;
  }
}

PllRunResult AveragedRun::Run() {
  const double t_begin = o_.t_begin.value(), t_end = o_.t_end.value();
  if (!in_.usable() || !(h_ > 0)) {
    result_.status = SimulationStatus::kFailed;
    result_.message = "averaged model: fewer than two SIG rising edges, or no step";
    return std::move(result_);
  }
  const double f0 = std::max(o_.initial_frequency_hz, 1e-9);
  const bool unlocked = !std::isnan(o_.unlocked_vco_in);
  double vc = unlocked ? o_.unlocked_vco_in : c_.vco.InputFor(f0);
  double theta_in = in_.At(t_begin);
  sample_in_.At(t_begin);
  double theta_v = 0.0;
  if (!unlocked) {
    // Locked: no mean current (V̄ = V_C2) and the VCO lagging by the phase that gives it.
    double lag = 1e-3;
    if (pc1_) {
      double lo = 0.02, hi = 0.48;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (XorMean(mid, duty_) * vdd_ < vc ? lo : hi) = mid;
      }
      lag = 0.5 * (lo + hi);
    }
    theta_v = theta_in - lag;
  }
  double vin = MeanVcoIn(vc, theta_in - theta_v);
  {
    double v = c_.filter.read_c2_node ? vc : vin;
    for (size_t i = 0; i < tau_.size(); ++i) {
      v *= gain_[i];
      post_.push_back(v);
    }
  }
  result_.min_phase_margin_rad = std::numeric_limits<double>::infinity();
  const double fs = c_.adc.sample_rate.value();
  const long last_sample = static_cast<long>(std::floor(t_end * fs + 1e-9));
  result_.samples.reserve(static_cast<size_t>(std::max(last_sample + 1, 0L)));
  long sample = 0;
  double t = t_begin;
  double out = Output(vc, vin);
  std::vector<double> post_old(post_.size());
  long steps = 0;
  while (true) {
    const double t1 = std::min(t + h_, t_end);
    const double dt = t1 - t;
    const double theta_mid = in_.At(t + 0.5 * dt), theta_in1 = in_.At(t1);
    const double lost_before = pfd_lost_;
    const double phi0 = theta_in - theta_v - pfd_lost_;
    const double v0 = MeanVcoIn(vc, phi0);
    const double theta_v_mid = theta_v + 0.5 * dt * c_.vco.FrequencyHz(v0);
    const double phi_mid = theta_mid - theta_v_mid - pfd_lost_;
    double alpha, beta;
    Drive(vc, phi_mid, alpha, beta);
    const double vc_mid = Evolve(vc, alpha, beta, 0.5 * dt), vc1 = Evolve(vc, alpha, beta, dt);
    const double vin_mid = MeanVcoIn(vc_mid, phi_mid);
    const double theta_v1 = theta_v + dt * c_.vco.FrequencyHz(vin_mid);
    // The post sections: each driven by its input's mid-step value, exactly over the step.
    post_old = post_;
    double u = c_.filter.read_c2_node ? vc_mid : vin_mid;
    for (size_t i = 0; i < post_.size(); ++i) {
      const double target = gain_[i] * u, e = dt == h_ ? decay_[i] : std::exp(-dt / tau_[i]);
      post_[i] = target + (post_old[i] - target) * e;
      u = 0.5 * (post_old[i] + post_[i]);
    }
    // PC2 loses a cycle (its state saturates) each time p reaches ±1.
    double phi1 = theta_in1 - theta_v1 - pfd_lost_;
    if (!pc1_) {
      while (phi1 >= 1.0) {
        pfd_lost_ += 1.0;
        phi1 -= 1.0;
      }
      while (phi1 <= -1.0) {
        pfd_lost_ -= 1.0;
        phi1 += 1.0;
      }
    }
    const double vin1 = MeanVcoIn(vc1, phi1);
    const double out1 = Output(vc1, vin1);
    // Samples in [t, t1), and t_end itself at the last step; the state between steps is linear.
    const double f_sig = dt > 0 ? (theta_in1 - theta_in) / dt : 0.0;
    const bool last = t1 >= t_end;
    while (sample <= last_sample) {
      const double ts = static_cast<double>(sample) / fs;
      if (ts < t) {
        ++sample;
        continue;
      }
      if (!(ts < t1 || (last && ts <= t_end + 1e-12))) break;
      const double a = dt > 0 ? std::clamp((ts - t) / dt, 0.0, 1.0) : 0.0;
      const double theta_s = sample_in_.At(ts);
      const double vs = vc + a * (vc1 - vc), vins = vin + a * (vin1 - vin), outs = out + a * (out1 - out);
      double phis = theta_s - (theta_v + a * (theta_v1 - theta_v)) - lost_before;
      if (!pc1_) phis = std::clamp(phis, -1.0, 1.0);
      Sample(ts, vs, vins, outs, phis, f_sig, theta_s);
      ++sample;
    }
    vc = vc1;
    vin = vin1;
    out = out1;
    theta_in = theta_in1;
    theta_v = theta_v1;
    t = t1;
    ++steps;
    CheckPhase(t, theta_in, theta_v);
    if (last) break;
  }
  result_.events += steps;
  if (!std::isfinite(result_.min_phase_margin_rad)) result_.min_phase_margin_rad = 0.0;
  result_.status = SimulationStatus::kReachedEnd;
  result_.message = fmt::format("averaged model reached t = {:.6g} s: {} steps of {:.3g} s, {} samples, {} cycle slips",
                                t_end, steps, h_, result_.samples.size(), result_.cycle_slips);
  return std::move(result_);
}

}  // namespace

PllRunResult AveragedPllSimulator::Run(const std::vector<EncoderEdge>& edges, const PllRunOptions& options,
                                       double step_s) const {
  return AveragedRun(c_, duty_, edges, options, step_s).Run();
}

}  // namespace tachopll
