#pragma once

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
/// (Experiment::AveragedPays); `runs` (optional) counts the runs of each model.
struct CostRuns {
  int averaged{0};
  int exact{0};
};
double DesignCost(const DesignContext& c, const CircuitDesign& d, std::vector<ProfileScore>* scores_out,
                  RunFidelity fidelity = RunFidelity::kExact, CostRuns* runs = nullptr);

}  // namespace tachopll
