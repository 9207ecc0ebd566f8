#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "design/candidate.hpp"
#include "design/design_context.hpp"
#include "design/objective.hpp"

namespace tachopll {

/// How hard the search tries, per topology.
struct SearchBudget {
  int global_evaluations{100};  ///< GN_DIRECT_L
  int local_evaluations{100};   ///< LN_BOBYQA
  std::uint64_t seed{42};
  /// The optimiser's and the E-series screen's model (the finalists always run exactly);
  /// kSmallSignal: the global stage's alone (the local stage and the screen run exactly).
  RunFidelity fidelity{RunFidelity::kExact};
};

/// The largest relative disagreement |exact − small-signal|/exact of the costs at the global
/// stage's optimum (RunFidelity::kSmallSignal) before the global stage is rerun exactly.
inline constexpr double kSmallSignalGlobalBound = 0.25;
/// A topology whose cost at the global optimum is over this many times the best design of no
/// violation found before it (an earlier topology's or front end's) on both models is not
/// searched further: no BOBYQA, and only the E-series set nearest the global optimum is scored
/// (it cannot plausibly win: PC1 at a fast encoder, ~10⁴× the PC2 design on the samples).
inline constexpr double kSmallSignalHopeless = 10.0;
/// The small-signal global stage gives up on a topology (MinimizerOptions::give_up_after) once
/// it has made kHopelessProbe evaluations none of which comes within kHopelessProbeFactor ×
/// kSmallSignalHopeless = 100× the best design found before it: PC1 at a fast encoder, ~10⁴×
/// the PC2 design, is then judged on its best point so far (scored exactly, as any global optimum).
/// 12: DIRECT-L's first iteration on the search boxes of 2 to 4 parameters (search_space.cpp),
/// the box's centre and a third of the box either way along every axis (2n + 1 ≤ 9 evaluations),
/// and the first divisions after it. (40 until stop 30: PC1 at the fast AMR, ~10⁴× behind after
/// its first 12 as after 40, spent 1.8 s on them.)
inline constexpr int kHopelessProbe = 12;
inline constexpr double kHopelessProbeFactor = 10.0;
/// E-series sets re-scored on the exact simulator after the averaged screen, per topology.
inline constexpr int kSearchFinalists = 8;
/// The largest relative disagreement of the two models on a finalist's cost before the whole
/// neighbourhood is scored exactly.
inline constexpr double kSearchFidelityBound = 0.25;

/// How far a snapped set lies from the continuous optimum `ideal`: Σ |ln(value/ideal value)| over
/// the parts both have (dimensionless).
double LogDistance(const Spec& spec, const CircuitDesign& set, const CircuitDesign& ideal);

/// The winner of an E-series neighbourhood: of the sets of finite `cost` (NaN: not scored), those
/// within kCostTie of the lowest tie, and the one of them at the smallest `distance` (LogDistance)
/// wins, the first on equal distance; in two passes, so that the winner never costs more than the
/// lowest by over kCostTie whatever the order. `cost.size()` when no cost is finite.
size_t WinnerOf(const std::vector<double>& cost, const std::vector<double>& distance);

/// The exact scores of an E-series neighbourhood (ScreenNeighbourhood), per set.
struct NeighbourhoodScores {
  std::vector<double> cost;                       ///< DesignCost's value; NaN where pruned
  std::vector<std::vector<ProfileScore>> scores;  ///< the nominal scores (empty where pruned)
  std::vector<CostRuns> runs;                     ///< the runs each set took (0 for a twin)
  std::vector<bool> pruned;                       ///< scoring stopped: it cannot be kept
};

/// Scores `sets` on the exact simulator, nearest `ideal` first (Σ |ln(value/ideal)|), in batches
/// of a fixed size on `threads` threads, and stops scoring a set (BoundedDesignCost) once it
/// cannot be among the four best of distinct parts so far (the winner and the three
/// alternatives Selection may take); each batch's runs go first where the best set so far had the
/// largest cost per unit of work. Twins (the same parts, R1 setting and readout: rounding a
/// series value down and up) are scored once. Every set that can be the winner or an alternative
/// is scored in full, so the choice is that of scoring every set; which sets are pruned does not
/// depend on the thread count.
NeighbourhoodScores ScreenNeighbourhood(const DesignContext& c, const std::vector<CircuitDesign>& sets,
                                        const CircuitDesign& ideal, int threads);

/// Optimises one topology: NLopt over SearchSpace (DIRECT-L then BOBYQA; deterministic), each
/// candidate's runs side by side on `threads` threads (DesignCost), then the joint E-series
/// neighbourhood of the optimum, its sets on `threads` threads; the best snapped set wins. Every scored set is appended to
/// `pool` with its cost (the alternatives come from it).
/// `best_so_far`: the lowest cost of a design of no violation found before this one, on an earlier
/// topology or front end (kSmallSignalHopeless, kHopelessProbe).
Candidate OptimiseTopology(const DesignContext& c, Topology t, const SearchBudget& budget,
                           std::vector<Alternative>& pool, int threads,
                           double best_so_far = std::numeric_limits<double>::infinity());

/// A given design scored as a candidate (the datasheet-procedure design).
Candidate ScoreDesign(const DesignContext& c, const CircuitDesign& d, Topology t);

}  // namespace tachopll
