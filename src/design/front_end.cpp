#include "design/front_end.hpp"

#include "design/designer.hpp"
#include "design/hand_design.hpp"

namespace tachopll {

std::pair<std::string, LoopFilterKind> ResolveTopology(const Spec& spec) {
  const std::string pc = spec.pll.phase_comparator == PhaseComparatorChoice::kPc1 ? "PC1" : "PC2";
  LoopFilterKind filter = pc == "PC1" ? LoopFilterKind::kRc : LoopFilterKind::kLagLead;
  if (spec.pll.loop_filter == LoopFilterChoice::kRc) filter = LoopFilterKind::kRc;
  if (spec.pll.loop_filter == LoopFilterChoice::kLagLead) filter = LoopFilterKind::kLagLead;
  return {pc, filter};
}

CircuitDesign DesignFrontEnd(const Spec& spec, const ChipModel& chip) {
  DesignOptions options;
  options.monte_carlo_builds = 0;
  const DesignResult r = RunDesign(spec, "spec", ChipLibrary::Builtin(), options);
  if (r.feasible) return r.chosen.snapped;
  const auto [pc, filter] = ResolveTopology(spec);
  return HandDesign(spec, chip, pc, filter);
}

}  // namespace tachopll
