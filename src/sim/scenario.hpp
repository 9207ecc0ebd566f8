#pragma once

#include <string>
#include <vector>

#include "sim/experiment.hpp"
#include "sim/metrics.hpp"
#include "sim/pll_simulator.hpp"
#include "spec/spec.hpp"

namespace tachopll {

/// The digital baselines run beside the PLL on the same motion.
struct ScenarioOptions {
  double m_window_s{0.0};          ///< M-method window; 0: 1/adc.sample_rate_hz
  double timer_clock_hz{1e6};      ///< T and M/T timestamp clock (a typical µC timer)
  double tracking_bandwidth_rad_s{0.0};  ///< tracking PLL b; 0: from the spec's window
  std::vector<int> baseline_holes;  ///< hole counts for the baselines (empty: none)
  bool pll{true};                   ///< run the analog PLL
};

/// One estimator's result on one profile.
struct MethodResult {
  std::string method;  ///< "PLL", "M", "T" (full cycle), "T-last" (last interval), "MT", "tracking-PLL"
  int holes{0};
  std::string front_end;  ///< PLL rows: "1x", "2x", "4x" (the SIG front end)
  bool chosen{false};     ///< PLL rows: the front end the design picked
  Metrics metrics;
  bool locked{true};
  std::vector<double> speed;
};

/// Everything a profile run produces, time series included (for plots, CSV and the report).
struct ScenarioResult {
  std::string profile;
  ProfileId id{ProfileId::kSquare};
  std::string description;
  std::vector<double> t, reference, truth;  ///< at the ADC instants in [0, duration]
  PllRunResult pll;
  ProfileScore score;        ///< the PLL's run scored exactly as the optimiser scores it
  MethodResult pll_method;
  PoseDrift drift;
  std::vector<MethodResult> baselines;
  /// The PLL behind the other front ends the designer compared (compare), each its own design.
  std::vector<MethodResult> other_plls;
  double warmup_s{0.0};
  double step_time_s{-1.0};  ///< the step instant of a step profile (−1 otherwise)
};

/// Runs `circuit` on profile i of the experiment (and the baselines on encoders of the listed
/// hole counts, same motion and seed), scoring each estimate against the true speed.
/// @throws RunTooLarge when a baseline encoder would exceed the bounds on work.
ScenarioResult RunScenario(const Experiment& experiment, size_t i, const PllCircuit& circuit,
                           const ScenarioOptions& options);

/// RunScenario for every profile of the experiment, in order.
std::vector<ScenarioResult> RunScenarios(const Experiment& experiment, const PllCircuit& circuit,
                                         const ScenarioOptions& options);

/// The default tracking-PLL bandwidth for a spec: −3 dB (0.644·b) at the geometric centre of the
/// cutoff window, capped by T_s·kp < 0.8.
double DefaultTrackingBandwidth(const Spec& spec);

}  // namespace tachopll
