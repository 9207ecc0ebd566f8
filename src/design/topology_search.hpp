#pragma once

#include <cstdint>
#include <vector>

#include "design/candidate.hpp"
#include "design/design_context.hpp"

namespace tachopll {

/// How hard the search tries, per topology.
struct SearchBudget {
  int global_evaluations{100};  ///< GN_DIRECT_L
  int local_evaluations{100};   ///< LN_BOBYQA
  std::uint64_t seed{42};
  /// The optimiser's and the E-series screen's model (the finalists always run exactly).
  RunFidelity fidelity{RunFidelity::kExact};
};

/// E-series sets re-scored on the exact simulator after the averaged screen, per topology.
inline constexpr int kSearchFinalists = 8;
/// The largest relative disagreement of the two models on a finalist's cost before the whole
/// neighbourhood is scored exactly.
inline constexpr double kSearchFidelityBound = 0.25;

/// Optimises one topology: NLopt over SearchSpace (DIRECT-L then BOBYQA; deterministic, so
/// topologies can run in parallel), then the joint E-series neighbourhood of the optimum,
/// scored on `threads` threads; the best snapped set wins. Every scored set is appended to
/// `pool` with its cost (the alternatives come from it).
Candidate OptimiseTopology(const DesignContext& c, Topology t, const SearchBudget& budget,
                           std::vector<Alternative>& pool, int threads);

/// A given design scored as a candidate (the datasheet-procedure design).
Candidate ScoreDesign(const DesignContext& c, const CircuitDesign& d, Topology t);

}  // namespace tachopll
