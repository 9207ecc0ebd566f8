#include "design/selection.hpp"

#include <algorithm>

#include "design/objective.hpp"

namespace tachopll {

Selection PickWinner(const Spec& spec, std::vector<Candidate>& candidates, const Candidate& hand,
                     std::vector<Alternative> pool) {
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  Selection s;
  s.chosen = candidates.front();
  // The datasheet procedure's design is kept only where it is better by more than a tie
  // (kCostTie): not on the last bits of two equal costs.
  if (hand.cost < s.chosen.cost && !CostsTie(hand.cost, s.chosen.cost)) {
    s.chosen = hand;
    s.hand_kept = true;
  }
  // Stable: sets of equal cost (a trimmed R1 and C1 pair the trim makes equivalent) keep the
  // pool's order (topology, then the neighbourhood's), whichever sets the screen pruned.
  std::stable_sort(pool.begin(), pool.end(),
                   [](const Alternative& a, const Alternative& b) { return a.cost < b.cost; });
  // The runner-up sets, each once (rounding an exact series value down and up gives it twice).
  for (const Alternative& a : pool) {
    if (s.alternatives.size() >= 3) break;
    if (a.design.SameParts(s.chosen.snapped, spec)) continue;
    const bool seen = std::any_of(s.alternatives.begin(), s.alternatives.end(), [&](const Alternative& o) {
      return a.design.SameParts(o.design, spec);
    });
    if (!seen) s.alternatives.push_back(a);
  }
  return s;
}

}  // namespace tachopll
