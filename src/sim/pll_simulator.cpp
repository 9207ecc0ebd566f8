#include "sim/pll_simulator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tachopll {
namespace {

double Frac(double x) { return x - std::floor(x); }

}  // namespace

double LockedStartTheta(const PllCircuit& circuit, const std::vector<EncoderEdge>& edges,
                        double t_begin, double initial_frequency_hz) {
  const double f0 = std::max(initial_frequency_hz, 1e-9);
  size_t first_rise = 0;
  while (first_rise < edges.size() && (edges[first_rise].t < t_begin || !edges[first_rise].rising)) ++first_rise;
  const double t_rise = first_rise < edges.size() ? edges[first_rise].t : t_begin;
  const double v_lock = circuit.vco.InputFor(f0);
  const double lag = circuit.comparator == PhaseComparatorKind::kXor
                         ? std::clamp(v_lock / (2 * circuit.vdd.value()), 0.02, 0.48)
                         : 1e-3;
  return -(t_rise - t_begin) * f0 - lag;
}

PllSimulator::PllSimulator(const PllCircuit& circuit)
    : circuit_(circuit), filter_(circuit.filter, circuit.vdd, circuit.pc2_leakage) {}

PllRunResult PllSimulator::Run(const std::vector<EncoderEdge>& edges,
                               const PllRunOptions& options) const {
  PllRunResult result;
  const VcoCurve& vco = circuit_.vco;
  const bool xor_pc = circuit_.comparator == PhaseComparatorKind::kXor;
  const double t_begin = options.t_begin.value();
  const double t_end = options.t_end.value();
  const double fs = circuit_.adc.sample_rate.value();
  const double lsb = circuit_.adc.vref.value() / std::ldexp(1.0, circuit_.adc.bits);
  const int max_code = (1 << std::min(circuit_.adc.bits, 30)) - 1;
  const double phase_step = xor_pc ? 0.5 : 1.0;

  // Locked initial state: C2 at the VCO_IN that gives the input frequency; the VCO lags SIG by
  // the phase the comparator needs for that voltage (PC1: duty V/VDD ⇒ lag V/(2·VDD) cycles).
  const double f0 = std::max(options.initial_frequency_hz, 1e-9);
  const double v_lock = vco.InputFor(f0);
  LoopFilterModel::Vector x = filter_.SteadyState(v_lock);
  size_t next_edge = 0;
  while (next_edge < edges.size() && edges[next_edge].t < t_begin) ++next_edge;
  bool sig = next_edge < edges.size() ? !edges[next_edge].rising : false;
  double theta = LockedStartTheta(circuit_, edges, t_begin, f0);
  bool vco_high = Frac(theta) < 0.5;
  int pfd = 0;  // PC2 state: +1 up, 0 floating, −1 down

  auto drive = [&]() {
    if (xor_pc) return sig != vco_high ? DriveMode::kHigh : DriveMode::kLow;
    return pfd > 0 ? DriveMode::kHigh : (pfd < 0 ? DriveMode::kLow : DriveMode::kFloat);
  };

  DriveMode mode = drive();
  double t_seg = t_begin;
  LoopFilterModel::Segment seg = filter_.Begin(x, mode);
  double v_seg = filter_.VcoIn(x, mode);
  double f_seg = vco.FrequencyHz(v_seg);
  double k_seg = vco.GainHzPerV(v_seg);
  double theta_seg = theta;

  // θ(τ) over the current segment, and its rate.
  auto theta_at = [&](double tau, double& rate) {
    double v, integral;
    seg.VcoInAndIntegral(tau, v, integral);
    rate = std::max(f_seg + k_seg * (v - v_seg), 0.0);
    return theta_seg + f_seg * tau + k_seg * (integral - v_seg * tau);
  };
  auto restart = [&](double t_now, double theta_now) {
    x = seg.State(t_now - t_seg);
    mode = drive();
    t_seg = t_now;
    theta_seg = theta_now;
    seg = filter_.Begin(x, mode);
    v_seg = filter_.VcoIn(x, mode);
    f_seg = vco.FrequencyHz(v_seg);
    k_seg = vco.GainHzPerV(v_seg);
  };

  long sample_index = 0;
  const long last_sample = static_cast<long>(std::floor(t_end * fs + 1e-9));
  result.samples.reserve(static_cast<size_t>(std::max(last_sample + 1, 0L)));
  // Cycle slips: at the k-th SIG rising edge since t = 0, e_k = k − (θ(t_k) − θ(t_0)) is the
  // phase the VCO has lost, in cycles. Locked, it stays within one cycle of a centre c; each time
  // it leaves, a slip is counted and c moves by one cycle.
  long sig_rises = -1;
  double theta_first = 0.0, centre = 0.0;
  auto count_slip = [&](double t_now, double theta_now) {
    if (sig_rises == 0) theta_first = theta_now;
    const double e = static_cast<double>(sig_rises) - (theta_now - theta_first);
    while (std::abs(e - centre) >= 1.0) {
      centre += e > centre ? 1.0 : -1.0;
      ++result.cycle_slips;
      if (result.first_slip_s < 0) result.first_slip_s = t_now;
    }
  };
  result.min_phase_margin_rad = std::numeric_limits<double>::infinity();

  double target = (std::floor(theta / phase_step) + 1.0) * phase_step;
  while (true) {
    if (result.events > options.max_events) {
      result.status = SimulationStatus::kFailed;
      result.message = fmt::format("stopped after {} events at t = {:.6g} s (the bound on work)",
                                   result.events, t_seg);
      return result;
    }
    const double t_edge = next_edge < edges.size() ? edges[next_edge].t
                                                   : std::numeric_limits<double>::infinity();
    const double t_sample = sample_index <= last_sample ? sample_index / fs
                                                        : std::numeric_limits<double>::infinity();
    const double t_cand = std::min({t_edge, t_sample, t_end});
    double rate = 0.0;
    const double theta_cand = theta_at(t_cand - t_seg, rate);
    if (theta_cand >= target && theta_cand > theta_seg) {
      // A VCO edge comes first: safeguarded Newton for θ(τ) = target in (0, τ_cand].
      double lo = 0.0, hi = t_cand - t_seg;
      double tau = f_seg > 0 ? std::clamp((target - theta_seg) / f_seg, lo, hi) : 0.5 * hi;
      for (int it = 0; it < 60; ++it) {
        double r = 0.0;
        const double g = theta_at(tau, r) - target;
        (g < 0 ? lo : hi) = tau;
        double next = r > 0 ? tau - g / r : 0.5 * (lo + hi);
        if (!(next >= lo && next <= hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - tau) < 1e-13 || hi - lo < 1e-13) {
          tau = next;
          break;
        }
        tau = next;
      }
      const double t_vco = t_seg + tau;
      ++result.events;
      ++result.vco_edges;
      const bool rising = target == std::floor(target);  // targets are exact multiples of ½
      vco_high = rising;
      if (rising && !xor_pc) pfd = std::max(pfd - 1, -1);
      const DriveMode before = mode;
      if (drive() != before) {
        restart(t_vco, target);
      }
      target += phase_step;
      continue;
    }
    if (t_edge <= t_sample && t_edge <= t_end) {
      const EncoderEdge& e = edges[next_edge++];
      ++result.events;
      ++result.encoder_edges;
      sig = e.rising;
      if (e.rising) {
        if (e.t >= 0.0) {
          double r = 0.0;
          const double theta_now = theta_at(e.t - t_seg, r);
          ++sig_rises;
          count_slip(e.t, theta_now);
          if (xor_pc) {
            const double lag = Frac(-theta_now);
            const double margin = 2 * kPi * std::min(lag, 0.5 - lag);
            result.min_phase_margin_rad = std::min(result.min_phase_margin_rad, margin);
            if ((lag <= 0.0 || lag >= 0.5) && result.first_phase_limit_s < 0) {
              result.first_phase_limit_s = e.t;
            }
          }
        }
        if (!xor_pc) pfd = std::min(pfd + 1, 1);
      }
      if (drive() != mode) {
        double r = 0.0;
        restart(e.t, theta_at(e.t - t_seg, r));
      }
      continue;
    }
    if (t_sample <= t_end) {
      ++result.events;
      const double tau = t_sample - t_seg;
      const LoopFilterModel::Vector xs = seg.State(tau);
      PllSample s;
      s.t = t_sample;
      s.vco_in = filter_.VcoIn(xs, mode);
      s.pin10 = std::max(s.vco_in - circuit_.demod_offset.value(), 0.0);
      s.adc_in = std::max(filter_.Output(xs, mode) - circuit_.demod_offset.value(), 0.0);
      s.code = std::clamp(static_cast<int>(std::floor(s.adc_in / lsb)), 0, max_code);
      const double vq = (s.code + 0.5) * lsb;
      s.speed = (vq - circuit_.calibration.offset_v) * circuit_.calibration.speed_m_s_per_v;
      result.samples.push_back(s);
      ++sample_index;
      continue;
    }
    break;
  }
  if (!std::isfinite(result.min_phase_margin_rad)) result.min_phase_margin_rad = 0.0;
  result.status = SimulationStatus::kReachedEnd;
  result.message = fmt::format("reached t = {:.6g} s: {} events ({} encoder edges, {} VCO edges), "
                               "{} cycle slips",
                               t_end, result.events, result.encoder_edges, result.vco_edges,
                               result.cycle_slips);
  return result;
}

}  // namespace tachopll
