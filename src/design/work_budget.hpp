#pragma once

#include <string>
#include <vector>

#include "design/designer.hpp"
#include "design/spec_check.hpp"
#include "sim/profile.hpp"
#include "spec/spec.hpp"

namespace tachopll {

/// The simulator's work for a command, estimated before it starts, so that no accepted input
/// runs much longer than a minute on 2 cores: events = encoder edges + VCO edges + ADC samples +
/// the small-signal model's grid points (each in exact events; the event-driven simulator's cost
/// is linear in them, `scripts/bench`).
struct WorkEstimate {
  double runs{0.0};           ///< simulated runs of one profile
  double edges{0.0};          ///< encoder and VCO edges over all runs
  double samples{0.0};        ///< ADC samples over all runs
  double model{0.0};          ///< the small-signal model's grid points, in exact events
  double Events() const { return edges + samples + model; }
  /// Wall time on `threads` cores (s): kSecondsPerRun per run (set-up, calibration, scoring) plus
  /// (edges + model + kSampleEvents·samples) at kEventsPerSecond.
  double Seconds(int threads) const;
};

/// The cost model, fitted to `design` on the samples and the benchmark's sweep (bench/design_bench):
/// events per second and seconds per run on one core, and a sample's weight in events. Stop 29
/// counts what the search runs (EstimateDesignWork): the global stage on the small-signal model
/// where it pays, the corner runs as the runs they are (the lowest-speed hold and the kick, not
/// average profiles), the kick's two densely read runs, and BOBYQA's and the E-series screen's
/// typical evaluations, not their caps. Its fit (stop 29's benchmark run): 1.0 ... 1.7x the
/// measured command on the samples and the sweep's points that meet their spec, 2.2x at 4.9 and
/// 16.8 kHz (their PC1 and 2x searches are cut short, which the estimate counts in full), 0.96x
/// on the sample-heavy hang case (the hobby kit read at 10 kHz with a 1000 s lag allowance: 96 s
/// estimated, 100 s measured, refused). A global stage that falls back to the exact search is not
/// counted (stop 28's 16.8 kHz design fell back and took 51 s). A design at the edge of its spec
/// re-runs more of its Monte Carlo: the sweep's 4- and 13-hole points, whose designs fail their
/// RMSE, take 1.1 ... 1.4x their estimate. Stop 26's model, which counted every evaluation at the
/// caps and every run as exact, was 1.3 ... 2.2x on the samples and refused the 16.8 kHz point
/// (114 s) that designs in 18 s.
inline constexpr double kEventsPerSecond = 2.8e7;
inline constexpr double kSecondsPerRun = 1.6e-4;
/// An ADC sample's work in events: the run's state at the instant, its reading and calibration,
/// the truth's, and the metrics' lag search (linear in the samples, metrics.cpp).
inline constexpr double kSampleEvents = 3.0;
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
