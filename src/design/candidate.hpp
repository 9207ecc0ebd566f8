#pragma once

#include <vector>

#include "design/circuit_design.hpp"
#include "design/loop_analysis.hpp"
#include "design/nlopt_minimizer.hpp"
#include "design/topology.hpp"
#include "sim/experiment.hpp"
#include "spec/finding.hpp"

namespace tachopll {

/// The fidelities one topology's search ran at (design.json fidelity): the optimiser and the
/// E-series screen on the averaged model where it held and paid, the finalists on the exact
/// simulator, and how far the two disagreed on the finalists' costs.
struct SearchFidelity {
  bool averaged{false};      ///< the search used RunFidelity::kAveraged
  int averaged_runs{0};      ///< profile runs on the averaged model
  int exact_runs{0};         ///< profile runs on the exact simulator (finalists included)
  int finalists{0};          ///< E-series sets re-scored exactly
  /// E-series sets whose exact scoring stopped once they could no longer be the winner or an
  /// alternative (BoundedDesignCost; exact search only)
  int pruned_sets{0};
  double max_rel_difference{0.0};     ///< max |exact − screened|/exact cost over the finalists
  double winner_rel_difference{0.0};  ///< the same for the set chosen (kSmallSignal: its small-signal cost)
  /// The finalists disagreed beyond kSearchFidelityBound: the whole neighbourhood was scored
  /// exactly.
  bool fallback{false};
  /// RunFidelity::kSmallSignal: the global stage ran on the small-signal model, the local stage
  /// and the E-series screen exactly.
  bool small_signal{false};
  bool small_signal_asked{false};     ///< the search was asked for kSmallSignal
  int small_signal_runs{0};           ///< profile runs on the small-signal model
  /// |exact − small-signal|/exact cost at the global stage's optimum.
  double global_rel_difference{0.0};
  /// That disagreement passed kSmallSignalGlobalBound: the global stage was rerun exactly.
  bool global_fallback{false};
  /// Its cost at the global optimum on both models was over kSmallSignalHopeless × the best design
  /// found before it: not searched further (OptimiseTopology).
  bool hopeless{false};
};

/// One topology's best design and how it scored.
struct Candidate {
  Topology topology{Topology::kPc1Rc};
  CircuitDesign ideal;     ///< the continuous optimum
  CircuitDesign snapped;   ///< the best E-series set in its neighbourhood
  double ideal_cost{0.0}, cost{0.0};
  std::vector<ProfileScore> scores;  ///< snapped, nominal, on the design experiment
  MinimizationSummary summary;
  LoopFigures loop;
  std::vector<Finding> violations;   ///< constraints the snapped design misses
  SearchFidelity fidelity;
};

/// A runner-up E-series set (for a part out of stock) and its cost.
struct Alternative {
  CircuitDesign design;
  double cost{0.0};
};

}  // namespace tachopll
