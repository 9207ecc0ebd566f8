#include "sim/experiment.hpp"

#include <algorithm>
#include <cmath>

#include "sim/averaged_pll_simulator.hpp"
#include "sim/loop_settling.hpp"
#include "sim/run_size.hpp"
#include "sim/small_signal_pll_model.hpp"

namespace tachopll {
namespace {

// An averaged sample's cost in averaged steps (its ripple series), for the choice of model.
constexpr double kAveragedSampleCost = 5.0;
// Input periods before a phase kick from which its runs are sampled densely.
constexpr double kDenseLeadPeriods = 4.0;

}  // namespace

DenseSpan KickDenseSpan(double kick_s, double kick_cycles, double f0_hz, double max_lag_s) {
  const double period = 1.0 / std::max(f0_hz, 1e-9);
  // Past twice the settle limit a settling time counts as none (KickShortfall, KickMargin), so
  // the ringing read to here scores as the whole record did, except for a response that settles
  // and leaves its band again later, or whose swing back (the damping's second lobe) or peak comes
  // after it: a ringing period over ~2 limits, a loop that misses the settle limit either way. A
  // kick response at a held speed decays, and the dense samples after it were most of the kick's
  // runs at a fast encoder (fast AMR: 1.50 s of 2 s at 13× the ADC rate).
  return {std::max(0.0, kick_s - kDenseLeadPeriods * period),
          kick_s + kKickReadLimits * KickSettleLimitS(f0_hz, max_lag_s) + kick_cycles * period + 2.0 * period};
}

double WarmupPolicy::Seconds(double initial_frequency_hz) const {
  return std::clamp(periods / std::max(initial_frequency_hz, 1e-3), min_s, max_s);
}

double WarmupPolicy::CircuitSeconds(const PllCircuit& c, double initial_frequency_hz) const {
  const double f = std::max(initial_frequency_hz, 1e-3);
  return std::max(periods / f, kTimeConstants * SlowestSettlingTimeS(c, f));
}

namespace {

// The edges after t_kick come `cycles` early (the disc jumped ahead); an edge the jump skips over
// is dropped, and the level the jump lands on is set by one edge at t_kick, so the wave stays a
// valid alternation. `edges` run to t_end + shift_s; the result ends at t_end.
std::vector<EncoderEdge> Kicked(const std::vector<EncoderEdge>& edges, double t_kick, double shift_s, double t_end) {
  std::vector<EncoderEdge> out;
  bool level_before = false, level_after = false;
  for (const EncoderEdge& e : edges) {
    if (e.t < t_kick) {
      out.push_back(e);
      level_before = e.rising;
    }
    if (e.t < t_kick + shift_s) level_after = e.rising;
  }
  if (level_after != level_before) out.push_back({t_kick, level_after});
  for (const EncoderEdge& e : edges) {
    const double t = e.t - shift_s;
    if (t >= t_kick && e.t >= t_kick + shift_s && t <= t_end) out.push_back({t, e.rising});
  }
  return out;
}

std::vector<EncoderEdge> Until(std::vector<EncoderEdge> edges, double t_end) {
  edges.erase(std::remove_if(edges.begin(), edges.end(), [&](const EncoderEdge& e) { return e.t > t_end; }),
              edges.end());
  return edges;
}

PreparedProfile Prepare(const Spec& spec, const Profile& p, const EncoderModel& encoder,
                        const WarmupPolicy& warmup) {
  CheckRunSize(spec, p, spec.encoder.holes);
  PreparedProfile q;
  q.profile = p;
  q.t_end = p.duration().value();
  q.initial_frequency_hz = p.Speed(Second(0.0)).value() * encoder.SigCyclesPerMetre();
  q.t_begin = -warmup.Seconds(q.initial_frequency_hz);
  if (p.id() == ProfileId::kPhaseKickMinSpeed) {
    q.kick_s = kKickAtFraction * q.t_end;
    q.kick_cycles = kKickCycles;
  }
  // The motor grid: 1 ms, finer for fast motors (100 steps per motor period).
  const double step = std::min(1e-3, 0.01 / std::max(spec.motor.natural_frequency.value(), 1e-3));
  const Second motion_end(q.t_end + q.KickShiftS());
  q.motion = MotorTrajectory::Simulate(spec.motor, p, Second(q.t_begin), motion_end, Second(step));
  q.edges = encoder.SigEdges(q.motion, Second(q.t_begin), motion_end);
  const double ts = 1.0 / spec.adc.sample_rate.value();
  const long n = static_cast<long>(std::floor(q.t_end / ts + 1e-9)) + 1;
  for (long k = 0; k < n; ++k) {
    const double t = k * ts;
    q.t.push_back(t);
    q.reference.push_back(p.Speed(Second(t)).value());
    q.truth.push_back(q.motion.Speed(Second(t)).value());
  }
  const auto [lo, hi] = std::minmax_element(q.truth.begin(), q.truth.end());
  q.steady = *hi - *lo < 1e-6 * spec.motion.max_speed.value();
  const double v0 = p.Speed(Second(0.0)).value();
  q.sig_min_hz = std::max(0.0, std::min(*lo, v0)) * encoder.SigCyclesPerMetre();
  q.sig_max_hz = std::max(*hi, v0) * encoder.SigCyclesPerMetre();
  if (q.kick_s >= 0) {
    // ≥ 8 samples per encoder period, at most ~400 k samples in the run.
    const double fs = spec.adc.sample_rate.value();
    const int cap = std::max(1, static_cast<int>(4e5 / (fs * std::max(q.t_end, 1e-3))));
    q.dense = std::clamp(static_cast<int>(std::ceil(8 * q.initial_frequency_hz / fs)), 1, cap);
    const DenseSpan span =
        KickDenseSpan(q.kick_s, q.kick_cycles, q.initial_frequency_hz, spec.requirements.max_lag.value());
    q.dense_from_s = span.from_s;
    q.dense_until_s = span.until_s;
    // The runs' own instants (RunOptions: `dense` × the ADC's rate, stride `dense`).
    PllRunOptions o;
    o.sparse_stride = q.dense;
    o.dense_from_s = span.from_s;
    o.dense_until_s = span.until_s;
    const double rate = fs * q.dense;
    const DenseStretch in = DenseStretchOf(o, rate, static_cast<long>(std::floor(q.t_end * rate + 1e-9)));
    q.dense_instants = static_cast<double>(in.end - in.begin) / q.dense;
    q.unkicked_edges = Until(q.edges, q.t_end);
    q.edges = Kicked(q.edges, q.kick_s, q.KickShiftS(), q.t_end);
  }
  if (p.id() == ProfileId::kUnlockedStart) {
    q.unlocked_vco_in = kUnlockedAtVdd;
    q.score_from_s = q.t_end / 2;
  }
  q.disc_noise = DiscPhaseNoise::FromEdges(q.kick_s >= 0 ? q.unkicked_edges : q.edges, q.motion,
                                           encoder.SigCyclesPerMetre(), q.t_begin, q.score_from_s);
  return q;
}

}  // namespace

Experiment::Experiment(const Spec& spec, const std::vector<Profile>& profiles, std::uint64_t seed,
                       WarmupPolicy warmup)
    : spec_(spec), seed_(seed), warmup_(warmup) {
  const EncoderModel encoder = EncoderModel::FromSpec(spec, seed);
  // SIG's duty: channel A's for 1×; a doubler's SIG feeds PC2 only, which ignores it.
  sig_duty_ = encoder.multiplier == 1 ? encoder.duty_cycle : 0.5;
  sig_cycles_per_metre_ = encoder.SigCyclesPerMetre();
  for (const Profile& p : profiles) prepared_.push_back(Prepare(spec, p, encoder, warmup));
}

std::optional<size_t> Experiment::Find(ProfileId id) const {
  for (size_t i = 0; i < prepared_.size(); ++i) {
    if (prepared_[i].profile.id() == id) return i;
  }
  return std::nullopt;
}

bool Experiment::ImperfectDisc() const {
  return spec_.encoder.hole_position_error_rad > 0.0 || spec_.encoder.edge_jitter.value() > 0.0;
}

double Experiment::RunStartS(const PllCircuit& circuit, size_t i) const {
  const PreparedProfile& q = prepared_.at(i);
  // A run that starts locked starts as late as the circuit allows, on the same edges; an unlocked
  // start keeps the whole warm-up (its acquisition is what it measures).
  if (!std::isnan(q.unlocked_vco_in)) return q.t_begin;
  return std::max(q.t_begin, -warmup_.CircuitSeconds(circuit, q.initial_frequency_hz));
}

PllRunOptions Experiment::RunOptions(const PllCircuit& circuit, size_t i) const {
  const PreparedProfile& q = prepared_.at(i);
  PllRunOptions o;
  o.t_begin = Second(RunStartS(circuit, i));
  o.t_end = Second(q.t_end);
  o.initial_frequency_hz = q.initial_frequency_hz;
  o.max_events = 50'000'000;
  o.count_slips_from_s = q.score_from_s;
  if (q.kick_s >= 0 && q.dense > 1) {
    // The kick's runs are read densely from a few input periods before the kick (KickRinging's
    // smoothing reaches one period back); before that only the ADC's instants matter (the
    // profile's score). Both runs of a kick stride the same instants.
    o.sparse_stride = q.dense;
    o.dense_from_s = q.dense_from_s;
    o.dense_until_s = q.dense_until_s;
  }
  if (!std::isnan(q.unlocked_vco_in)) {
    o.unlocked_vco_in = q.unlocked_vco_in >= kUnlockedAtVdd ? circuit.vdd.value() : q.unlocked_vco_in;
  }
  return o;
}

const std::vector<EncoderEdge>& Experiment::EdgesOn(size_t i, std::uint64_t disc_seed, bool kicked,
                                                    std::vector<EncoderEdge>& storage,
                                                    std::vector<EncoderEdge>& drawn) const {
  const PreparedProfile& q = prepared_.at(i);
  // The nominal disc's edges are shared, not copied (a copy per run, megabytes at a motor-shaft
  // encoder's rate).
  if (!ImperfectDisc() || disc_seed == seed_) return kicked || q.kick_s < 0 ? q.edges : q.unkicked_edges;
  // Another disc's edges are drawn once per profile: a kick's two runs (kicked and plain) share
  // them, which halves the edges the Monte Carlo's kick-only builds draw.
  if (drawn.empty()) drawn = EncoderModel::FromSpec(spec_, disc_seed).SigEdges(q.motion, Second(q.t_begin), q.motion.end());
  storage = kicked && q.kick_s >= 0 ? Kicked(drawn, q.kick_s, q.KickShiftS(), q.t_end) : Until(drawn, q.t_end);
  return storage;
}

namespace {

// The ADC's instants k/f_s of a dense run: every sample before and after its dense stretch (those
// are the ADC's already), within it every `factor`-th (the stretch begins at a multiple of factor).
PllRunResult Decimated(PllRunResult run, int factor) {
  if (factor <= 1) return run;
  std::vector<PllSample> kept;
  const size_t n = run.samples.size(), begin = std::min(run.dense_begin, n),
               end = std::max(begin, std::min(run.dense_end, n));
  kept.reserve(begin + (end - begin) / static_cast<size_t>(factor) + (n - end) + 1);
  kept.insert(kept.end(), run.samples.begin(), run.samples.begin() + static_cast<std::ptrdiff_t>(begin));
  for (size_t k = begin; k < end; k += static_cast<size_t>(factor)) kept.push_back(run.samples[k]);
  kept.insert(kept.end(), run.samples.begin() + static_cast<std::ptrdiff_t>(end), run.samples.end());
  run.samples = std::move(kept);
  run.dense_begin = 0;
  run.dense_begin_instant = 0;
  run.dense_end = std::numeric_limits<size_t>::max();
  return run;
}

}  // namespace

Experiment::Run Experiment::RunProfile(const PllCircuit& circuit, size_t i, std::uint64_t disc_seed) const {
  const PreparedProfile& q = prepared_.at(i);
  PllCircuit dense = circuit;
  dense.adc.sample_rate = Hertz(circuit.adc.sample_rate.value() * q.dense);
  std::vector<EncoderEdge> storage, drawn;
  const PllRunResult raw = PllSimulator(dense).Run(EdgesOn(i, disc_seed, true, storage, drawn), RunOptions(circuit, i));
  Run out{Decimated(raw, q.dense), {}, {}, {}};
  out.score = Score(out.pll, i);
  if (q.kick_s >= 0) {
    out.plain_dense = PllSimulator(dense).Run(EdgesOn(i, disc_seed, false, storage, drawn), RunOptions(circuit, i));
    // Without its reference run the kick's response is not measured: the run does not count as
    // locked (the bound on work stopped it).
    if (out.plain_dense.status != SimulationStatus::kReachedEnd) out.score.locked = false;
    out.score.ringing = KickRinging(raw, out.plain_dense, i);
    out.kicked_dense = raw;
  }
  return out;
}

std::optional<Experiment::Run> Experiment::RunProfileAveraged(const PllCircuit& circuit, size_t i) const {
  const PreparedProfile& q = prepared_.at(i);
  const AveragedValidity v = AveragedPllSimulator(circuit, sig_duty_).Validity(q.sig_min_hz, q.sig_max_hz);
  if (!v.valid) return std::nullopt;
  PllCircuit dense = circuit;
  dense.adc.sample_rate = Hertz(circuit.adc.sample_rate.value() * q.dense);
  const AveragedPllSimulator sim(dense, sig_duty_);
  const PllRunResult raw = sim.Run(q.edges, RunOptions(circuit, i), v.step_s);
  if (raw.status != SimulationStatus::kReachedEnd) return std::nullopt;
  Run out{Decimated(raw, q.dense), {}, {}, {}};
  out.score = Score(out.pll, i);
  out.score.averaged = true;
  if (q.kick_s >= 0) {
    out.plain_dense = sim.Run(q.unkicked_edges, RunOptions(circuit, i), v.step_s);
    if (out.plain_dense.status != SimulationStatus::kReachedEnd) return std::nullopt;
    out.score.ringing = KickRinging(raw, out.plain_dense, i);
    out.kicked_dense = raw;
  }
  return out;
}

bool Experiment::AveragedPays(const PllCircuit& circuit, size_t i) const {
  const PreparedProfile& q = prepared_.at(i);
  const AveragedValidity v = AveragedPllSimulator(circuit, sig_duty_).Validity(q.sig_min_hz, q.sig_max_hz);
  if (!v.valid) return false;
  // A step costs about what two exact events do (an encoder edge and a VCO edge, one SIG edge's
  // worth), a sample with its ripple series about kAveragedSampleCost steps (bench/fidelity_bench).
  const double steps = (q.t_end - RunStartS(circuit, i)) / v.step_s;
  const double samples = (q.t_end * spec_.adc.sample_rate.value() + 1.0) * q.dense;
  return steps + kAveragedSampleCost * samples < static_cast<double>(q.edges.size());
}

std::optional<Experiment::Run> Experiment::RunProfileSmallSignal(const PllCircuit& circuit, size_t i) const {
  const PreparedProfile& q = prepared_.at(i);
  if (!std::isnan(q.unlocked_vco_in)) return std::nullopt;
  PllCircuit dense = circuit;
  dense.adc.sample_rate = Hertz(circuit.adc.sample_rate.value() * q.dense);
  const SmallSignalPllModel model(dense, sig_duty_);
  const PllRunOptions o = RunOptions(circuit, i);
  SmallSignalRun kicked =
      model.Run(q.motion, sig_cycles_per_metre_, o, q.kick_s, q.kick_cycles, q.score_from_s, &q.disc_noise);
  if (kicked.pll.status != SimulationStatus::kReachedEnd) return std::nullopt;
  Run out{Decimated(kicked.pll, q.dense), {}, {}, {}};
  out.score = Score(out.pll, i);
  Metrics& m = out.score.metrics;
  m.rmse_m_s = std::sqrt(m.rmse_m_s * m.rmse_m_s + kicked.ripple_mean_square);
  out.score.small_signal = true;
  if (q.kick_s >= 0) {
    SmallSignalRun plain = model.Run(q.motion, sig_cycles_per_metre_, o, -1.0, 0.0, q.score_from_s, &q.disc_noise);
    if (plain.pll.status != SimulationStatus::kReachedEnd) return std::nullopt;
    out.plain_dense = std::move(plain.pll);
    out.score.ringing = KickRinging(kicked.pll, out.plain_dense, i);
    out.kicked_dense = std::move(kicked.pll);
  }
  return out;
}

bool Experiment::SmallSignalPays(const PllCircuit& circuit, size_t i) const {
  const PreparedProfile& q = prepared_.at(i);
  if (!std::isnan(q.unlocked_vco_in)) return false;
  // A phase kick is a large-signal event at the lowest speed, where PC2 acts least often: the
  // model's ringing is not the exact run's (bench/fidelity_bench section 2, damping exact/model:
  // Pioneer 1.00/0.43, hobby kit 0.40/0.22, fast AMR 0.49/0.36), and a global stage that read it
  // there chose worse parts (the Pioneer +7.5 %) or fell back (the two-channel kit: 18x apart at
  // its optimum; a one-off fidelity_bench run with the kick let onto the model, README "Stop
  // 30"). The kick stays exact, as the work budget counts it.
  if (q.kick_s >= 0) return false;
  // A sample costs about an exact event, a grid point about kSmallSignalGridPointWork.
  const double span = std::log(std::max(q.sig_max_hz, 1e-6) / std::max(q.sig_min_hz, 1e-6));
  const double points = 1.0 + std::ceil(SmallSignalPllModel::kGridPerE * span);
  const double samples = q.t_end * spec_.adc.sample_rate.value() + 1.0;
  const double cost = samples + kSmallSignalGridPointWork * points;
  // Every prepared edge bounds the run's (and spares its start, a settling-time solve, on a slow
  // encoder's runs, where the model never pays).
  const double most = static_cast<double>(q.edges.size() + q.t.size());
  if (cost >= most) return false;
  return cost < ExpectedRunWork(q, RunStartS(circuit, i));
}

ProfileScore Experiment::RunAndScore(const PllCircuit& circuit, size_t i, RunFidelity fidelity) const {
  if (fidelity == RunFidelity::kAveraged && AveragedPays(circuit, i)) {
    if (std::optional<Run> run = RunProfileAveraged(circuit, i)) return run->score;
  }
  if (fidelity == RunFidelity::kSmallSignal && SmallSignalPays(circuit, i)) {
    if (std::optional<Run> run = RunProfileSmallSignal(circuit, i)) return run->score;
  }
  return RunAndScore(circuit, i);
}

Ringing Experiment::KickRinging(const PllRunResult& kicked, const PllRunResult& unkicked, size_t i) const {
  // After the kick the disc's pattern runs `shift` ahead: the kicked reading at t compares with
  // the unkicked one at t + shift (before the kick, at t). Samples whose reference would lie past
  // the unkicked record's end are left out.
  // Both runs are dense from the same instant (RunOptions): sample k of the stretch is at instant
  // dense_begin_instant + k. Before the kick the two runs are the same run.
  const PreparedProfile& q = prepared_.at(i);
  const double ts = 1.0 / (spec_.adc.sample_rate.value() * q.dense), shift = q.KickShiftS();
  const std::vector<double> all_reading = Speeds(kicked), all_plain = Speeds(unkicked);
  // The dense stretch alone (PreparedProfile::dense_until_s ends it; a run sampled densely
  // throughout, the averaged model's, is cut there below).
  const auto stretch = [](const std::vector<double>& all, const PllRunResult& r) {
    const size_t begin = std::min(r.dense_begin, all.size()), end = std::max(begin, std::min(r.dense_end, all.size()));
    return std::vector<double>(all.begin() + static_cast<std::ptrdiff_t>(begin),
                               all.begin() + static_cast<std::ptrdiff_t>(end));
  };
  const std::vector<double> reading = stretch(all_reading, kicked), plain = stretch(all_plain, unkicked);
  const double first = static_cast<double>(kicked.dense_begin_instant);
  const double plain_first = static_cast<double>(unkicked.dense_begin_instant);
  std::vector<double> times, measured, reference;
  for (size_t k = 0; k < reading.size(); ++k) {
    const double t = (first + static_cast<double>(k)) * ts;
    if (t >= q.dense_until_s) break;
    const double at = (t >= q.kick_s ? t + shift : t) / ts - plain_first;
    if (at < 0) continue;
    const size_t j = static_cast<size_t>(at);
    if (j + 1 >= plain.size()) break;
    times.push_back(t);
    measured.push_back(reading[k]);
    reference.push_back(plain[j] + (at - static_cast<double>(j)) * (plain[j + 1] - plain[j]));
  }
  Ringing out = ComputeRinging(times, measured, reference, q.kick_s, std::max(q.initial_frequency_hz, 1e-9),
                                0.25 * spec_.requirements.max_error.value());
  if (!times.empty()) out.read_s = std::max(0.0, times.back() - q.kick_s);
  return out;
}

ProfileScore Experiment::Score(const PllRunResult& r, size_t i) const {
  const PreparedProfile& q = prepared_.at(i);
  ProfileScore score;
  score.profile = q.profile.name();
  score.id = q.profile.id();
  const double ts = 1.0 / spec_.adc.sample_rate.value();
  std::vector<double> measured = Speeds(r), truth = q.truth;
  if (q.score_from_s > 0) {
    // Metrics from score_from on (after an unlocked start's acquisition).
    const size_t first = std::min(truth.size(), static_cast<size_t>(std::ceil(q.score_from_s / ts - 1e-9)));
    truth.erase(truth.begin(), truth.begin() + static_cast<long>(first));
    measured.erase(measured.begin(), measured.begin() + static_cast<long>(std::min(first, measured.size())));
  }
  score.metrics = ComputeMetrics(truth, measured, ts, spec_.motion.min_speed.value(),
                                 std::min(1.0, (q.t_end - q.score_from_s) / 4));
  score.adc_in_max_v = r.adc_in_max;
  score.max_phase_error_cycles = r.max_phase_error_cycles;
  score.locked = r.locked() && r.status == SimulationStatus::kReachedEnd;
  score.cycle_slips = r.cycle_slips;
  score.min_phase_margin_rad = r.min_phase_margin_rad;
  score.steady = q.steady;
  return score;
}

std::vector<double> Speeds(const PllRunResult& run) {
  std::vector<double> out;
  out.reserve(run.samples.size());
  for (const PllSample& s : run.samples) out.push_back(s.speed);
  return out;
}

double ExpectedRunWork(const PreparedProfile& p, double start_s) {
  const auto first = std::lower_bound(p.edges.begin(), p.edges.end(), start_s,
                                      [](const EncoderEdge& e, double t) { return e.t < t; });
  const double one = static_cast<double>(p.edges.end() - first) + static_cast<double>(p.t.size());
  // A kick: two runs, each with (dense − 1) more samples per ADC instant of its dense stretch.
  return p.kick_s >= 0 ? 2.0 * (one + static_cast<double>(p.dense - 1) * p.dense_instants) : one;
}

}  // namespace tachopll
