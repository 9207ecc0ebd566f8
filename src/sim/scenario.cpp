#include "sim/scenario.hpp"

#include <algorithm>
#include <cmath>

#include "sim/estimators/estimators.hpp"
#include "sim/run_size.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {

double DefaultTrackingBandwidth(const Spec& spec) {
  const FrequencyWindow w = ComputeFrequencyWindow(spec);
  const double centre = std::sqrt(w.f_vmax.value() * w.f_emin.value());
  const double b = 2 * kPi * centre / 0.644;
  return std::min(b, 0.4 * spec.adc.sample_rate.value());
}

namespace {

// M, T, M/T and the tracking PLL on an encoder of `holes` holes, same motion and seed, its hole
// error scaled to its pitch.
void AddBaselines(const Experiment& experiment, const PreparedProfile& q, int holes,
                  const ScenarioOptions& options, ScenarioResult& r) {
  const Spec& spec = experiment.spec();
  const double ts = 1.0 / spec.adc.sample_rate.value();
  const double threshold = spec.motion.min_speed.value();
  const double max_lag = std::min(1.0, q.t_end / 4);
  EncoderModel e = EncoderModel::FromSpec(spec, experiment.seed());
  // The same quality of disc: its hole error the same fraction of its own pitch (a 4096-line
  // encoder is not drilled to a 38-hole disc's tolerance).
  e.hole_position_error_rad *= static_cast<double>(spec.encoder.holes) / holes;
  e.holes = holes;
  const std::vector<EncoderEdge> edges = e.Edges(q.motion, Second(q.t_begin), Second(q.t_end));
  const double cpm = e.CyclesPerMetre();
  const double window = options.m_window_s > 0 ? options.m_window_s : ts;
  const double bw = options.tracking_bandwidth_rad_s > 0 ? options.tracking_bandwidth_rad_s
                                                         : DefaultTrackingBandwidth(spec);
  auto add = [&](const char* name, std::vector<double> speed) {
    MethodResult m;
    m.method = name;
    m.holes = holes;
    m.metrics = ComputeMetrics(r.truth, speed, ts, threshold, max_lag);
    m.speed = std::move(speed);
    r.baselines.push_back(std::move(m));
  };
  add("M", MMethod(edges, r.t, cpm, window));
  add("T", TMethod(edges, r.t, cpm, options.timer_clock_hz));
  add("T-last", TMethodLastInterval(edges, r.t, cpm, options.timer_clock_hz));
  add("MT", MtMethod(edges, r.t, cpm, options.timer_clock_hz));
  add("tracking-PLL", TrackingPll(edges, r.t, cpm, bw, q.profile.Speed(Second(0.0)).value()));
}

}  // namespace

ScenarioResult RunScenario(const Experiment& experiment, size_t i, const PllCircuit& circuit,
                           const ScenarioOptions& options) {
  const Spec& spec = experiment.spec();
  const PreparedProfile& q = experiment.at(i);
  for (int holes : options.baseline_holes) CheckRunSize(spec, q.profile, holes);
  ScenarioResult r;
  r.profile = q.profile.name();
  r.id = q.profile.id();
  r.description = q.profile.description();
  if (q.profile.kind() == Profile::Kind::kStep && !q.profile.breakpoints().empty()) {
    r.step_time_s = q.profile.breakpoints().front();
  }
  r.t = q.t;
  r.reference = q.reference;
  r.truth = q.truth;
  r.warmup_s = -q.t_begin;
  if (options.pll) {
    r.warmup_s = -experiment.RunStartS(circuit, i);  // what the PLL's run simulated
    Experiment::Run run = experiment.RunProfile(circuit, i);
    r.pll = std::move(run.pll);
    r.score = std::move(run.score);
    r.pll_method.method = "PLL";
    r.pll_method.holes = spec.encoder.holes;
    r.pll_method.front_end = ToString(spec.pll.front_end == FrontEnd::kAuto ? FrontEnd::k1x : spec.pll.front_end);
    r.pll_method.chosen = true;
    r.pll_method.speed = Speeds(r.pll);
    r.pll_method.metrics = r.score.metrics;
    r.pll_method.locked = r.score.locked;
    if (spec.robot.wheelbase) {
      r.drift = ComputePoseDrift(r.truth, r.pll_method.speed, 1.0 / spec.adc.sample_rate.value(),
                                 spec.robot.wheelbase->value());
    }
  }
  for (int holes : options.baseline_holes) AddBaselines(experiment, q, holes, options, r);
  return r;
}

std::vector<ScenarioResult> RunScenarios(const Experiment& experiment, const PllCircuit& circuit,
                                         const ScenarioOptions& options) {
  std::vector<ScenarioResult> runs;
  for (size_t i = 0; i < experiment.size(); ++i) runs.push_back(RunScenario(experiment, i, circuit, options));
  return runs;
}

}  // namespace tachopll
