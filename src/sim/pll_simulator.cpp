#include "sim/pll_simulator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/phase_crossing.hpp"

namespace tachopll {
namespace {

double Frac(double x) { return x - std::floor(x); }
constexpr double kNever = std::numeric_limits<double>::infinity();

// The state of one run, with one handler per event kind. Between events the loop filter follows
// the closed-form segment `seg_` that began at t_seg_ in mode_; the VCO phase over the segment is
// the exact integral of the VCO law linearised at the segment start (f_seg_ + k_seg_·(V − v_seg_)).
class PllRun {
 public:
  PllRun(const PllCircuit& circuit, const LoopFilterModel& filter,
         const std::vector<EncoderEdge>& edges, const PllRunOptions& options)
      : c_(circuit),
        filter_(filter),
        edges_(edges),
        pc1_(circuit.comparator == PhaseComparator::kPc1),
        t_end_(options.t_end.value()),
        fs_(circuit.adc.sample_rate.value()),
        lsb_(circuit.adc.vref.value() / std::ldexp(1.0, circuit.adc.bits)),
        max_code_(static_cast<std::int64_t>(std::ldexp(1.0, circuit.adc.bits)) - 1),
        out_offset_(filter.OutputGain() * circuit.demod_offset.value()),
        phase_step_(pc1_ ? 0.5 : 1.0),
        max_events_(options.max_events),
        count_from_(std::max(options.count_slips_from_s, 0.0)),
        stride_(std::max(options.sparse_stride, 1)) {
    Start(options);
  }

  PllRunResult Run();

 private:
  void Start(const PllRunOptions& options);
  DriveMode Drive() const {
    if (pc1_) return sig_ != vco_high_ ? DriveMode::kHigh : DriveMode::kLow;
    return pfd_ > 0 ? DriveMode::kHigh : (pfd_ < 0 ? DriveMode::kLow : DriveMode::kFloat);
  }
  // θ(τ) over the current segment, and its rate.
  double ThetaAt(double tau, double& rate) const {
    double v, integral;
    seg_.VcoInAndIntegral(tau, v, integral);
    rate = std::max(f_seg_ + k_seg_ * (v - v_seg_), 0.0);
    return theta_seg_ + f_seg_ * tau + k_seg_ * (integral - v_seg_ * tau);
  }
  // A new segment at t_now (the comparator output changed): the state there, then BeginSegment.
  void Restart(double t_now, double theta_now);
  // The segment from state x_ at t_now in the current drive mode, with the VCO law linearised there.
  void BeginSegment(double t_now, double theta_now);
  void OnVcoEdge(double t_cand, double theta_cand, double rate_cand);
  // theta_now: θ at the edge's instant on the current segment (the event loop has it already).
  void OnEncoderEdge(double theta_now);
  void OnSample(double t_sample);
  // PC2 while not pumping down: SIG's falling edges up to t_end, counted and passed over (.cpp).
  void SkipFallingEdges();
  void MeasureSigRise(double t, double theta);

  const PllCircuit& c_;
  const LoopFilterModel& filter_;
  const std::vector<EncoderEdge>& edges_;
  const bool pc1_;
  const double t_end_, fs_, lsb_;
  const std::int64_t max_code_;
  const double out_offset_;  // the demodulator offset as it reaches the output
  const double phase_step_;
  const long max_events_;
  const double count_from_;  // slips and XOR margins are counted at SIG rises from here
  const long stride_;        // outside [dense_index_, dense_end_index_), only instants that are multiples of it
  long dense_index_{0};      // the first instant sampled densely: a multiple of stride_, or last_sample_ + 1
  long dense_end_index_{0};  // the first instant after the dense stretch: a multiple of stride_, ≥ dense_index_

  LoopFilterModel::Vector x_;
  DriveMode mode_{DriveMode::kLow};
  LoopFilterModel::Segment seg_;
  double t_seg_{0}, theta_seg_{0}, v_seg_{0}, f_seg_{0}, k_seg_{0};
  bool sig_{false}, vco_high_{false};
  int pfd_{0};                // PC2 state: +1 up, 0 floating, −1 down
  double target_{0};          // the phase of the next VCO edge (a multiple of phase_step_)
  size_t next_edge_{0};
  long sample_index_{0}, last_sample_{0};
  // Cycle slips: at the k-th SIG rising edge since t = 0, e_k = k − (θ(t_k) − θ(t_0)) is the
  // phase the VCO has lost, in cycles. Locked, it stays within one cycle of a centre; each time
  // it leaves, a slip is counted and the centre moves by one cycle.
  long sig_rises_{-1};
  double theta_first_{0}, centre_{0};
  PllRunResult result_;
};

void PllRun::Start(const PllRunOptions& options) {
  // Locked initial state: C2 at the VCO_IN that gives the input frequency; the VCO lags SIG by
  // the phase the comparator needs for that voltage (LockedStartTheta).
  const double t_begin = options.t_begin.value();
  const double f0 = std::max(options.initial_frequency_hz, 1e-9);
  const bool unlocked = !std::isnan(options.unlocked_vco_in);
  x_ = filter_.SteadyState(unlocked ? options.unlocked_vco_in : c_.vco.InputFor(f0));
  while (next_edge_ < edges_.size() && edges_[next_edge_].t < t_begin) ++next_edge_;
  sig_ = next_edge_ < edges_.size() ? !edges_[next_edge_].rising : false;
  const double theta = unlocked ? 0.0 : LockedStartTheta(c_, edges_, t_begin, f0);
  vco_high_ = Frac(theta) < 0.5;
  BeginSegment(t_begin, theta);
  target_ = (std::floor(theta / phase_step_) + 1.0) * phase_step_;
  last_sample_ = static_cast<long>(std::floor(t_end_ * fs_ + 1e-9));
  const DenseStretch stretch = DenseStretchOf(options, fs_, last_sample_);
  dense_index_ = stretch.begin;
  dense_end_index_ = stretch.end;
  result_.dense_begin_instant = dense_index_;
  // The sparse instants 0, s, 2s, … before dense_index_, every one up to dense_end_index_, then
  // sparse again up to last_sample_.
  const long dense = dense_end_index_ - dense_index_;
  const long sparse = (std::max(last_sample_ + 1, 0L) - dense + stride_ - 1) / stride_ + 1;
  result_.samples.reserve(static_cast<size_t>(std::max(dense + sparse, 0L)));
  result_.min_phase_margin_rad = kNever;
}

void PllRun::Restart(double t_now, double theta_now) {
  x_ = seg_.State(t_now - t_seg_);
  BeginSegment(t_now, theta_now);
}

void PllRun::BeginSegment(double t_now, double theta_now) {
  mode_ = Drive();
  t_seg_ = t_now;
  theta_seg_ = theta_now;
  seg_ = filter_.Begin(x_, mode_);
  v_seg_ = filter_.VcoIn(x_, mode_);
  f_seg_ = c_.vco.FrequencyHz(v_seg_);
  k_seg_ = c_.vco.GainHzPerV(v_seg_);
}

// The VCO reaches target_ before t_cand: it rises at integer phase, falls at +½. A rising VCO
// edge moves PC2 down; the filter segment restarts only when the comparator output changes.
void PllRun::OnVcoEdge(double t_cand, double theta_cand, double rate_cand) {
  const auto theta = [this](double tau, double& rate) { return ThetaAt(tau, rate); };
  // The first iterate, a linear step: for PC1 back from the candidate (θ and its rate are known
  // there, and the VCO edge lies within the SIG half-period before it), for PC2 forward from the
  // segment's start (in lock it began at the SIG rise just before; its candidate is often the next
  // rise, a period on, as falling edges are passed over). Measured on sim_bench: PC1 +10 %
  // against the forward step, PC2 −4 % with the backward one.
  const double tau_cand = t_cand - t_seg_;
  const double guess = pc1_ && rate_cand > 0 ? tau_cand - (theta_cand - target_) / rate_cand
                       : f_seg_ > 0          ? (target_ - theta_seg_) / f_seg_
                                             : 0.5 * tau_cand;
  const double tau = SolvePhaseCrossing(theta, target_, t_cand - t_seg_, guess);
  ++result_.events;
  ++result_.vco_edges;
  const bool rising = target_ == std::floor(target_);  // targets are exact multiples of ½
  vco_high_ = rising;
  if (rising && !pc1_) pfd_ = std::max(pfd_ - 1, -1);
  if (Drive() != mode_) Restart(t_seg_ + tau, target_);
  target_ += phase_step_;
}

// Slips (both comparators) and, for PC1, the XOR's distance from its phase limits.
void PllRun::MeasureSigRise(double t, double theta) {
  ++sig_rises_;
  if (sig_rises_ == 0) theta_first_ = theta;
  const double e = static_cast<double>(sig_rises_) - (theta - theta_first_);
  result_.max_phase_error_cycles = std::max(result_.max_phase_error_cycles, std::min(std::abs(e - centre_), 1.0));
  while (std::abs(e - centre_) >= 1.0) {
    centre_ += e > centre_ ? 1.0 : -1.0;
    ++result_.cycle_slips;
    if (result_.first_slip_s < 0) result_.first_slip_s = t;
  }
  if (pc1_) {
    const double lag = Frac(-theta);
    const double margin = 2 * kPi * std::min(lag, 0.5 - lag);
    result_.min_phase_margin_rad = std::min(result_.min_phase_margin_rad, margin);
    if ((lag <= 0.0 || lag >= 0.5) && result_.first_phase_limit_s < 0) result_.first_phase_limit_s = t;
  }
}

// An encoder edge sets SIG; a rising one moves PC2 up (and is where slips are counted).
void PllRun::OnEncoderEdge(double theta_now) {
  const EncoderEdge& e = edges_[next_edge_++];
  ++result_.events;
  ++result_.encoder_edges;
  sig_ = e.rising;
  if (e.rising) {
    if (e.t >= count_from_) MeasureSigRise(e.t, theta_now);
    if (!pc1_) pfd_ = std::min(pfd_ + 1, 1);
  }
  if (Drive() != mode_) Restart(e.t, theta_now);
}

// PC2 reads only SIG's rising edges (Drive() ignores sig_ for it), so a falling edge changes
// nothing the run computes: stepping the event loop to it only evaluated θ there, a third of a
// PC2 run's steps. It is counted as an event, as before, and the VCO edges it used to bracket are
// found from the next candidate instead (the same crossing, to SolvePhaseCrossing's 1e-13 s).
// Only while PC2 pumps up or floats (the caller checks pfd_ ≥ 0): VCO_IN then does not fall, so θ
// over the segment never decreases and a crossing cannot be passed and undone before the next
// candidate. Pumping down, the linearised law could turn θ back (an unlocked start) and the
// falling edges stay candidates as before.
void PllRun::SkipFallingEdges() {
  while (next_edge_ < edges_.size() && !edges_[next_edge_].rising && edges_[next_edge_].t <= t_end_) {
    ++next_edge_;
    ++result_.events;
    ++result_.encoder_edges;
    sig_ = false;
  }
}

// An ADC sample: the state at t_sample, the demodulator offset, quantisation, calibration.
void PllRun::OnSample(double t_sample) {
  ++result_.events;
  if (sample_index_ == dense_index_) result_.dense_begin = result_.samples.size();
  // An empty stretch (dense_until_s at or before dense_from_s) ends where it begins.
  if (sample_index_ == dense_end_index_) result_.dense_end = result_.samples.size();
  const LoopFilterModel::Vector xs = seg_.State(t_sample - t_seg_);
  PllSample s;
  s.t = t_sample;
  s.vco_in = filter_.VcoIn(xs, mode_);
  s.pin10 = std::max(s.vco_in - c_.demod_offset.value(), 0.0);
  s.adc_in = std::clamp(filter_.Output(xs, mode_) - out_offset_, 0.0, c_.adc_clamp.value());
  result_.adc_in_max = std::max(result_.adc_in_max, s.adc_in);
  // Codes in 64 bits: a 32-bit ADC has 2^32 − 1 of them. The ratio is clamped before the cast.
  const double ratio = std::floor(s.adc_in / lsb_);
  s.code = ratio >= static_cast<double>(max_code_) ? max_code_ : static_cast<std::int64_t>(std::max(ratio, 0.0));
  const double vq = (static_cast<double>(s.code) + 0.5) * lsb_;
  s.speed = c_.calibration.Speed(vq);
  result_.samples.push_back(s);
  ++sample_index_;
  // Outside the dense stretch only the ADC's instants: the event loop never stops at the others.
  while ((sample_index_ < dense_index_ || sample_index_ >= dense_end_index_) && sample_index_ % stride_ != 0) {
    ++sample_index_;
  }
}

// The event loop: at each step the earliest of the next encoder edge, ADC sample and t_end is
// the candidate; if the VCO reaches its next edge before it, that edge is taken first. Ties go
// to encoder edges, then samples (PllSimulator's event semantics). This loop is the hot path.
PllRunResult PllRun::Run() {
  while (true) {
    if (result_.events > max_events_) {
      if (sample_index_ < dense_index_) result_.dense_begin = result_.samples.size();  // never reached
      result_.status = SimulationStatus::kFailed;
      result_.message = fmt::format("stopped after {} events at t = {:.6g} s (the bound on work)",
                                    result_.events, t_seg_);
      return std::move(result_);
    }
    if (!pc1_ && pfd_ >= 0) SkipFallingEdges();
    const double t_edge = next_edge_ < edges_.size() ? edges_[next_edge_].t : kNever;
    const double t_sample = sample_index_ <= last_sample_ ? sample_index_ / fs_ : kNever;
    const double t_cand = std::min({t_edge, t_sample, t_end_});
    double rate = 0.0;
    const double theta_cand = ThetaAt(t_cand - t_seg_, rate);
    if (theta_cand >= target_ && theta_cand > theta_seg_) {
      OnVcoEdge(t_cand, theta_cand, rate);
    } else if (t_edge <= t_sample && t_edge <= t_end_) {
      // t_cand is this edge's instant and the segment has not moved: θ there is theta_cand
      // (the same evaluation the handler would repeat twice).
      OnEncoderEdge(theta_cand);
    } else if (t_sample <= t_end_) {
      OnSample(t_sample);
    } else {
      break;
    }
  }
  if (!std::isfinite(result_.min_phase_margin_rad)) result_.min_phase_margin_rad = 0.0;
  if (dense_index_ > last_sample_) result_.dense_begin = result_.samples.size();  // never reached
  result_.status = SimulationStatus::kReachedEnd;
  result_.message = fmt::format("reached t = {:.6g} s: {} events ({} encoder edges, {} VCO edges), "
                                "{} cycle slips",
                                t_end_, result_.events, result_.encoder_edges, result_.vco_edges,
                                result_.cycle_slips);
  return std::move(result_);
}

}  // namespace

DenseStretch DenseStretchOf(const PllRunOptions& options, double fs, long last) {
  const long stride = std::max(options.sparse_stride, 1);
  const long n = std::max(last + 1, 0L);
  if (stride == 1) return {0, n};
  // In double until it is known to fit (a NaN or huge dense_from_s: no dense stretch; a NaN or
  // huge dense_until_s: to the end).
  const double end = static_cast<double>(n), step = static_cast<double>(stride);
  const double first = std::ceil(std::max(options.dense_from_s, 0.0) * fs / step - 1e-9) * step;
  const long begin = first >= 0.0 && first < end ? static_cast<long>(first) : n;
  const double until = std::ceil(options.dense_until_s * fs / step - 1e-9) * step;
  const long stop = until < static_cast<double>(begin) ? begin : until < end ? static_cast<long>(until) : n;
  return {begin, stop};
}

double LockedStartTheta(const PllCircuit& circuit, const std::vector<EncoderEdge>& edges,
                        double t_begin, double initial_frequency_hz) {
  const double f0 = std::max(initial_frequency_hz, 1e-9);
  size_t first_rise = 0;
  while (first_rise < edges.size() && (edges[first_rise].t < t_begin || !edges[first_rise].rising)) ++first_rise;
  const double t_rise = first_rise < edges.size() ? edges[first_rise].t : t_begin;
  const double v_lock = circuit.vco.InputFor(f0);
  const double lag = circuit.comparator == PhaseComparator::kPc1
                         ? std::clamp(v_lock / (2 * circuit.vdd.value()), 0.02, 0.48)
                         : 1e-3;
  return -(t_rise - t_begin) * f0 - lag;
}

PllSimulator::PllSimulator(const PllCircuit& circuit)
    : circuit_(circuit), filter_(circuit.filter, circuit.vdd, circuit.pc2_leakage) {}

PllRunResult PllSimulator::Run(const std::vector<EncoderEdge>& edges,
                               const PllRunOptions& options) const {
  return PllRun(circuit_, filter_, edges, options).Run();
}

}  // namespace tachopll
