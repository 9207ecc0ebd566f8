#pragma once

#include <string>
#include <vector>

#include "design/designer.hpp"
#include "design/spec_check.hpp"
#include "sim/profile.hpp"
#include "spec/spec.hpp"

namespace tachopll {

/// The simulator's work for a command, estimated before it starts, so that no accepted input
/// runs much longer than a minute on 2 cores: events = encoder edges + VCO edges + ADC samples
/// (the event-driven simulator's cost is linear in them, `scripts/bench`).
struct WorkEstimate {
  double runs{0.0};           ///< simulated runs of one profile
  double edges{0.0};          ///< encoder and VCO edges over all runs
  double samples{0.0};        ///< ADC samples over all runs
  double Events() const { return edges + samples; }
  /// Wall time on `threads` cores (s): kSecondsPerRun per run (set-up, calibration, scoring) plus
  /// the events at kEventsPerSecond.
  double Seconds(int threads) const;
};

/// The cost model, fitted to `design` on the samples and the benchmark's sweep (bench/design_bench):
/// events per second and seconds per run on one core. Stop 26's fit: 1.3 ... 1.7x the measured
/// command on the samples and the sweep (1.3 ... 2.2x since stop 27 made the work outside the
/// simulated events cheaper), the margin for what the estimate does not know: the
/// Monte Carlo's exact re-runs near a limit (kRerunFraction, work_budget.cpp) and its kick runs
/// where it runs the kick alone (monte_carlo.cpp). A design at the edge of its spec re-runs more:
/// the sweep's 4-hole point, whose design fails its RMSE on most builds, takes about 2x its
/// estimate (3.3 s against 1.6 s; 6.5 s before stop 27 made the encoder's edges cheaper); a spec
/// estimated near the budget that did so would run a few minutes. The fit before it
/// (1.5e7 events/s, 0.3 ms per run) was 2.4 ... 3.1x, kept that high while the Monte Carlo re-ran
/// every build whose kick it could not predict (the Pioneer with 1772 holes: 70 s, 963 builds
/// exact); since the kick runs exactly on its own (monte_carlo.cpp), that spec designs in 22 s,
/// and the old fit refused it at 64 s.
inline constexpr double kEventsPerSecond = 2.8e7;
inline constexpr double kSecondsPerRun = 1.6e-4;
/// The bound on any one command's simulation on 2 cores (s).
inline constexpr double kWorkBudgetS = 60.0;

/// The work of one run of each profile (warm-up included) with the spec's encoder.
WorkEstimate EstimateRuns(const Spec& spec, const std::vector<Profile>& profiles);

/// The work of `tachopll design` with `options`: the optimisation of every topology, the snap,
/// the validation, the disc sweep and the Monte Carlo.
WorkEstimate EstimateDesignWork(const Spec& spec, const DesignOptions& options);

/// The work of `tachopll verify` (no optimisation: one scoring, the validation, the disc sweep
/// and `builds` Monte Carlo builds).
WorkEstimate EstimateVerifyWork(const Spec& spec, int builds);

/// The baselines' extra work in `compare`: the encoder's edges at each hole count.
WorkEstimate EstimateBaselineWork(const Spec& spec, const std::vector<Profile>& profiles,
                                  const std::vector<int>& holes);

WorkEstimate operator+(WorkEstimate a, const WorkEstimate& b);

/// @throws InputError naming `source` and the spec field to change when `work` exceeds the
/// budget on `threads` cores: the ADC's rate when samples dominate, else the encoder's frequency
/// or the profiles' durations.
void CheckWorkBudget(const Spec& spec, const WorkEstimate& work, int threads, const std::string& source,
                     const std::string& command);

/// Adds to a check the warning `design` would refuse with ("work-budget"), when it would.
void AddWorkBudgetWarning(CheckReport& report);

}  // namespace tachopll
