#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/encoder.hpp"
#include "sim/metrics.hpp"
#include "sim/pll_simulator.hpp"
#include "sim/profile.hpp"
#include "spec/spec.hpp"

namespace tachopll {

/// How a profile run is set up.
struct ScenarioOptions {
  std::uint64_t seed{1};           ///< encoder hole errors and jitter
  double m_window_s{0.0};          ///< M-method window; 0: 1/adc.sample_rate_hz
  double timer_clock_hz{1e6};      ///< T and M/T timestamp clock (a typical µC timer)
  double tracking_bandwidth_rad_s{0.0};  ///< tracking PLL b; 0: from the spec's window
  std::vector<int> baseline_holes;  ///< hole counts for the baselines (empty: none)
  bool pll{true};                   ///< run the analog PLL
  double motor_step_s{1e-3};        ///< motor grid step (made finer for fast motors)
};

/// One estimator's result on one profile.
struct MethodResult {
  std::string method;  ///< "PLL", "M", "T", "MT", "tracking-PLL"
  int holes{0};
  Metrics metrics;
  bool locked{true};
  std::vector<double> speed;
};

/// Everything a profile run produces.
struct ScenarioResult {
  std::string profile;
  std::string description;
  std::vector<double> t, reference, truth;  ///< at the ADC instants in [0, duration]
  PllRunResult pll;
  MethodResult pll_method;
  PoseDrift drift;
  std::vector<MethodResult> baselines;
  double warmup_s{0.0};
  double step_time_s{-1.0};  ///< the step instant of a step profile (−1 otherwise)
};

/// The warm-up before t = 0 that lets the circuit settle (s): 30 input periods at r(0) and
/// 15 of the filter's slowest time constants, at least 1 s, at most 60 s.
double WarmupSeconds(const PllSimulator& sim, double initial_frequency_hz);

/// Runs the reference `profile` through the motor response, the spec's encoder and `circuit`
/// (and the baselines on encoders of the listed hole counts, same motion), and scores each
/// estimate against the true speed at the ADC instants in [0, duration].
ScenarioResult RunScenario(const Spec& spec, const PllCircuit& circuit, const Profile& profile,
                           const ScenarioOptions& options);

/// Bounds the work and memory of a run before it starts: at most 50 million encoder edges per
/// encoder and 20 million ADC samples (a 3600 s profile on a 16 kHz encoder would need 115
/// million edges, 2 GB). @throws UsageError saying what to shorten.
void CheckRunSize(const Spec& spec, const Profile& profile, int holes);

/// The default tracking-PLL bandwidth for a spec: −3 dB (0.644·b) at the geometric centre of the
/// cutoff window, capped by T_s·kp < 0.8.
double DefaultTrackingBandwidth(const Spec& spec);

}  // namespace tachopll
