#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "design/circuit_design.hpp"
#include "design/design_context.hpp"

namespace tachopll {

/// The optimiser's objective for one design: Evaluator::Cost over the design experiment's
/// profiles, plus (PC2) the hold at the lowest speed rerun with the 3-state leakage at its
/// datasheet maximum of either sign, and the phase kick at both ends of the VCO knee's threshold
/// uncertainty, then max_speed × the relative excess of every constraint violation
/// (constraints.hpp). `scores_out` (optional) receives the nominal scores. At
/// RunFidelity::kAveraged each run uses the averaged model where it holds and pays
/// (Experiment::AveragedPays); `runs` (optional) counts the runs of each model. The runs go on
/// `threads` threads, the largest expected first (its edges from the run's own start and its
/// samples, a kick's two runs and dense samples); the cost is summed in the canonical order
/// afterwards, so it has the same bits on any thread count.
struct CostRuns {
  int averaged{0};
  int exact{0};
  int small_signal{0};
};
double DesignCost(const DesignContext& c, const CircuitDesign& d, std::vector<ProfileScore>* scores_out,
                  RunFidelity fidelity = RunFidelity::kExact, CostRuns* runs = nullptr, int threads = 1);

/// Two costs within this of each other (relative) are a tie: no choice between designs rests on
/// their difference, which rounding alone can make. An R1 trimmer makes such ties (R1 240 k with
/// C1 18 n and R1 200 k with C1 22 n are the same loop once trimmed), and a change of 1e-13 s in
/// the encoder's edge times flipped four samples' choice between such sets (stop 31).
/// BoundedDesignCost's pruning margin is the same, so a set that ties the best is never pruned.
inline constexpr double kCostTie = 1e-9;
/// Whether `cost` ties `reference`: |cost − reference| ≤ kCostTie · |reference|.
inline bool CostsTie(double cost, double reference) {
  return std::abs(cost - reference) <= kCostTie * std::abs(reference);
}

/// DesignCost on the exact simulator, stopped as soon as the cost is certain to exceed
/// `prune_above`: every term is ≥ 0, so constraints' cost + (Σ terms of the runs scored so
/// far)/(number of runs) is a lower bound of the cost. The runs are scored in decreasing
/// `priority` (one entry per run in DesignCost's order; any other size: that order). Returns
/// nullopt once the bound passed `prune_above` × (1 + kCostTie) (a set that cannot win), else exactly
/// DesignCost's value (the same sum in the same order), the nominal scores in `scores_out` and
/// each run's term of Evaluator::Cost in `terms_out` (DesignCost's order). `runs` counts the
/// runs made.
std::optional<double> BoundedDesignCost(const DesignContext& c, const CircuitDesign& d, double prune_above,
                                        const std::vector<double>& priority, std::vector<ProfileScore>* scores_out,
                                        CostRuns* runs, std::vector<double>* terms_out = nullptr);

/// A measure of each of DesignCost's runs' work (edges + samples of its profile), in its order.
std::vector<double> RunWork(const DesignContext& c, const CircuitDesign& d);

}  // namespace tachopll
