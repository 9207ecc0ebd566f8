#pragma once

#include <limits>

#include <functional>
#include <string>
#include <vector>

namespace tachopll {

/// Options of a bounded, derivative-free minimisation: an optional global stage then a local one.
struct MinimizerOptions {
  std::string global_algorithm{"GN_CRS2_LM"};  ///< NLopt name, or "" to skip the global stage.
  std::string local_algorithm{"LN_BOBYQA"};    ///< NLopt name, or "" to skip the local stage.
  int global_max_evaluations{1500};
  int local_max_evaluations{1500};
  double relative_tolerance{1e-9};  ///< on x and on f, for the local stage.
  unsigned seed{42};                ///< nlopt::srand before each stage: same inputs, same answer.
  /// Seed NLopt's (process-wide) generator before each stage. Turn off when several
  /// minimisations run in parallel threads with deterministic algorithms (DIRECT, BOBYQA), which
  /// draw no random numbers: the shared generator must not be touched from two threads.
  bool seed_each_stage{true};
  /// The objective at x0 when the caller has it already (NaN: evaluate it). It counts as one of
  /// the evaluations either way.
  double x0_cost{std::numeric_limits<double>::quiet_NaN()};
  /// Stop a stage once it has made `give_up_after` evaluations (x0's included) with no cost at or
  /// below `give_up_above` (0: never): a search that cannot reach what another has found already.
  int give_up_after{0};
  double give_up_above{std::numeric_limits<double>::infinity()};
};

enum class TerminationType {
  kConverged,         ///< f or x tolerance reached.
  kStopValue,         ///< the objective reached its stop value.
  kMaxEvaluations,    ///< the evaluation budget ran out (the best point is kept).
  kRoundoffLimited,   ///< NLopt could not improve further within round-off (point kept).
  kGaveUp,            ///< MinimizerOptions::give_up_after reached (the best point is kept).
  kFailure,           ///< NLopt reported an error.
};

/// The outcome of a minimisation, Ceres Summary style.
struct MinimizationSummary {
  TerminationType termination{TerminationType::kFailure};
  std::string message;        ///< NLopt's reason, readable.
  double initial_cost{0.0};
  double final_cost{0.0};
  int evaluations{0};
  std::vector<double> x;      ///< the best point found.

  /// One line: "<termination>: cost a -> b in n evaluations (message)".
  std::string BriefReport() const;
};

using Objective = std::function<double(const std::vector<double>&)>;

/// Seeds NLopt's process-wide random generator (for stochastic algorithms such as CRS2).
void SeedMinimizer(unsigned seed);

/// Minimises `objective` over the box [lower, upper] starting at `x0`. NLopt lives only in this
/// function's .cpp; an exception thrown by the objective stops the run and is rethrown.
MinimizationSummary Minimize(const Objective& objective, std::vector<double> x0,
                             const std::vector<double>& lower, const std::vector<double>& upper,
                             const MinimizerOptions& options);

}  // namespace tachopll
