#include "design/front_end.hpp"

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
  const auto [pc, filter] = ResolveTopology(spec);
  return HandDesign(spec, chip, pc, filter);
}

}  // namespace tachopll
