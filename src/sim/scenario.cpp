#include "sim/scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "sim/estimators/estimators.hpp"
#include "sim/motor_response.hpp"
#include "spec/input_error.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {

double WarmupSeconds(const PllSimulator& sim, double f0) {
  const double periods = 30.0 / std::max(f0, 1e-3);
  return std::clamp(std::max(periods, 15.0 * sim.filter().SlowestTimeConstant()), 1.0, 60.0);
}

double DefaultTrackingBandwidth(const Spec& spec) {
  const FrequencyWindow w = ComputeFrequencyWindow(spec);
  const double centre = std::sqrt(w.f_vmax.value() * w.f_emin.value());
  const double b = 2 * kPi * centre / 0.644;
  return std::min(b, 0.4 * spec.adc.sample_rate.value());
}

void CheckRunSize(const Spec& spec, const Profile& profile, int holes) {
  const double duration = profile.duration().value();
  double top = 0.0;
  for (int k = 0; k <= 2000; ++k) top = std::max(top, profile.Speed(Second(duration * k / 2000.0)).value());
  top = std::max(top * 1.3, spec.motion.max_speed.value());  // the motor's overshoot
  EncoderModel e = EncoderModel::FromSpec(spec, 1);
  e.holes = holes;
  const double edges = 2.0 * e.CyclesPerMetre() * top * (duration + 60.0);
  const double samples = duration * spec.adc.sample_rate.value();
  constexpr double kMaxEdges = 50e6, kMaxSamples = 20e6;
  if (edges > kMaxEdges || samples > kMaxSamples) {
    throw UsageError(fmt::format(
        "the {} s {} run would need about {:.3g} million encoder edges with {} holes and {:.3g} "
        "million ADC samples (limits: 50 and 20 million); shorten it with --duration",
        duration, profile.name(), edges / 1e6, holes, samples / 1e6));
  }
}

ScenarioResult RunScenario(const Spec& spec, const PllCircuit& circuit, const Profile& profile,
                           const ScenarioOptions& options) {
  CheckRunSize(spec, profile, spec.encoder.holes);
  for (int holes : options.baseline_holes) CheckRunSize(spec, profile, holes);
  ScenarioResult r;
  r.profile = profile.name();
  r.description = profile.description();
  if (profile.kind() == Profile::Kind::kStep && !profile.breakpoints().empty()) {
    r.step_time_s = profile.breakpoints().front();
  }
  const double duration = profile.duration().value();
  const double fs = spec.adc.sample_rate.value();
  const double ts = 1.0 / fs;
  const PllSimulator sim(circuit);
  const EncoderModel encoder = EncoderModel::FromSpec(spec, options.seed);
  const double r0 = profile.Speed(Second(0.0)).value();
  const double f0 = r0 * encoder.CyclesPerMetre();
  r.warmup_s = WarmupSeconds(sim, f0);
  const double t_begin = -r.warmup_s;
  const double step = std::min(options.motor_step_s,
                               0.01 / std::max(spec.motor.natural_frequency.value(), 1e-3));
  const MotorTrajectory motion = MotorTrajectory::Simulate(spec.motor, profile, Second(t_begin),
                                                           Second(duration), Second(step));
  const long n = static_cast<long>(std::floor(duration * fs + 1e-9)) + 1;
  for (long k = 0; k < n; ++k) {
    const double t = k * ts;
    r.t.push_back(t);
    r.reference.push_back(profile.Speed(Second(t)).value());
    r.truth.push_back(motion.Speed(Second(t)).value());
  }
  const double threshold = spec.motion.min_speed.value();
  const double max_lag = std::min(1.0, duration / 4);

  if (options.pll) {
    const std::vector<EncoderEdge> edges = encoder.Edges(motion, Second(t_begin), Second(duration));
    PllRunOptions run;
    run.t_begin = Second(t_begin);
    run.t_end = Second(duration);
    run.initial_frequency_hz = f0;
    r.pll = sim.Run(edges, run);
    r.pll_method.method = "PLL";
    r.pll_method.holes = spec.encoder.holes;
    for (const PllSample& s : r.pll.samples) r.pll_method.speed.push_back(s.speed);
    r.pll_method.metrics = ComputeMetrics(r.truth, r.pll_method.speed, ts, threshold, max_lag);
    r.pll_method.locked = r.pll.locked();
    if (spec.robot.wheelbase) {
      r.drift = ComputePoseDrift(r.truth, r.pll_method.speed, ts, spec.robot.wheelbase->value());
    }
  }

  const double window = options.m_window_s > 0 ? options.m_window_s : ts;
  const double bw = options.tracking_bandwidth_rad_s > 0 ? options.tracking_bandwidth_rad_s
                                                         : DefaultTrackingBandwidth(spec);
  for (int holes : options.baseline_holes) {
    EncoderModel e = encoder;
    e.holes = holes;
    const std::vector<EncoderEdge> edges = e.Edges(motion, Second(t_begin), Second(duration));
    const double cpm = e.CyclesPerMetre();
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
    add("MT", MtMethod(edges, r.t, cpm, options.timer_clock_hz));
    add("tracking-PLL", TrackingPll(edges, r.t, cpm, bw, r0));
  }
  return r;
}

}  // namespace tachopll
