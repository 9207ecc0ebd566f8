#include "design/topology_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "design/constraints.hpp"
#include "design/eseries_snap.hpp"
#include "design/objective.hpp"
#include "design/parallel_for.hpp"
#include "design/search_space.hpp"

namespace tachopll {
namespace {

std::vector<Finding> Findings(const std::vector<Violation>& v) {
  std::vector<Finding> out;
  for (const Violation& x : v) out.push_back(x.finding);
  return out;
}

// The snapped sets a topology must score fully: its winner and the three alternatives Selection
// may take (each of other parts than the others).
constexpr size_t kKeepSets = 4;
// Sets scored between two updates of the pruning bound. A constant, not the thread count, so
// that which sets are pruned (and the runs counted) is the same on any number of threads; 8 keeps
// up to 8 threads busy and the bound fresh on a 64-set neighbourhood.
constexpr size_t kScreenBatch = 8;

// Two sets the objective cannot tell apart: the same parts (and comparator), the same effective
// R1 (a trimmer's setting) and the same readout; the calibration follows from these.
bool SameDesign(const Spec& spec, const CircuitDesign& a, const CircuitDesign& b) {
  return a.SameParts(b, spec) && a.vco.r1.value() == b.vco.r1.value() && a.readout == b.readout &&
         a.rs.value() == b.rs.value() && a.vdd.value() == b.vdd.value();
}

// The cost a set has to come below to be kept: the kKeepSets-th lowest of the fully scored sets
// of distinct parts (infinite while there are fewer).
double KeepBound(const Spec& spec, const std::vector<CircuitDesign>& sets, const std::vector<double>& exact,
                 std::vector<size_t> scored) {
  std::stable_sort(scored.begin(), scored.end(), [&](size_t a, size_t b) { return exact[a] < exact[b]; });
  std::vector<size_t> distinct;
  for (size_t i : scored) {
    if (!std::isfinite(exact[i])) continue;
    const bool seen = std::any_of(distinct.begin(), distinct.end(),
                                  [&](size_t j) { return sets[i].SameParts(sets[j], spec); });
    if (seen) continue;
    distinct.push_back(i);
    if (distinct.size() == kKeepSets) return exact[i];
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace

double LogDistance(const Spec& spec, const CircuitDesign& set, const CircuitDesign& ideal) {
  const std::vector<Component> ideal_parts = ideal.Components(spec);
  double d = 0.0;
  for (const Component& p : set.Components(spec)) {
    for (const Component& q : ideal_parts) {
      if (q.ref == p.ref && p.value > 0 && q.value > 0) d += std::abs(std::log(p.value / q.value));
    }
  }
  return d;
}

size_t WinnerOf(const std::vector<double>& cost, const std::vector<double>& distance) {
  const size_t n = cost.size();
  double lowest = std::numeric_limits<double>::infinity();
  for (double x : cost) {
    if (std::isfinite(x)) lowest = std::min(lowest, x);
  }
  size_t winner = n;
  if (!std::isfinite(lowest)) return winner;
  // A tie is decided by the parts, not by the last bits of the costs (kCostTie).
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(cost[i]) || !CostsTie(cost[i], lowest)) continue;
    if (winner == n || distance[i] < distance[winner]) winner = i;
  }
  return winner;
}

NeighbourhoodScores ScreenNeighbourhood(const DesignContext& c, const std::vector<CircuitDesign>& sets,
                                        const CircuitDesign& ideal, int threads) {
  const size_t n = sets.size();
  NeighbourhoodScores out;
  out.cost.assign(n, NAN);
  out.scores.resize(n);
  out.runs.resize(n);
  out.pruned.assign(n, false);
  std::vector<double>& exact = out.cost;
  std::vector<std::vector<ProfileScore>>& scores = out.scores;
  std::vector<CostRuns>& runs = out.runs;
  std::vector<bool>& pruned = out.pruned;
  std::vector<double> distance(n);
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) {
    distance[i] = LogDistance(c.spec, sets[i], ideal);
    order[i] = i;
  }
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return distance[a] < distance[b]; });
  // Rounding a value that is already a series value down and up gives the same set twice (16 to
  // 32 of the 64 PC2 sets on the samples): a twin takes its first copy's score.
  std::vector<size_t> twin(n), unique;
  for (size_t k : order) {
    twin[k] = k;
    for (size_t j : unique) {
      if (SameDesign(c.spec, sets[k], sets[j])) {
        twin[k] = j;
        break;
      }
    }
    if (twin[k] == k) unique.push_back(k);
  }
  order = unique;
  const size_t u = order.size();
  // The runs are scored in the order that passes the bound soonest: the largest term per unit of
  // work on the best set scored so far first (its terms are what a near neighbour's resemble).
  std::vector<size_t> scored;
  std::vector<std::vector<double>> terms(n);
  std::vector<double> priority;
  size_t best = n;
  for (size_t b = 0; b < u; b += kScreenBatch) {
    const double bound = KeepBound(c.spec, sets, exact, scored);
    const size_t m = std::min(kScreenBatch, u - b);
    // Each thread writes only its own elements; the flags (a vector<bool> packs them into shared
    // words) are set after the join.
    std::vector<std::optional<double>> got(m);
    ParallelFor(static_cast<int>(m), threads, [&](int i) {
      const size_t j = static_cast<size_t>(i);
      const size_t k = order[b + j];
      got[j] = BoundedDesignCost(c, sets[k], bound, priority, &scores[k], &runs[k], &terms[k]);
    });
    for (size_t j = 0; j < m; ++j) {
      const size_t k = order[b + j];
      if (!got[j]) {
        pruned[k] = true;
        continue;
      }
      exact[k] = *got[j];
      // A non-finite cost (a run that produced no number) neither sets the bound nor the order.
      if (!std::isfinite(exact[k])) continue;
      scored.push_back(k);
      if (best == n || exact[k] < exact[best]) best = k;
    }
    if (best < n) {
      const std::vector<double> work = RunWork(c, sets[best]);
      priority.assign(terms[best].size(), 0.0);
      for (size_t j = 0; j < priority.size() && j < work.size(); ++j) priority[j] = terms[best][j] / work[j];
    }
  }
  for (size_t k = 0; k < n; ++k) {
    if (twin[k] == k) continue;
    exact[k] = exact[twin[k]];
    scores[k] = scores[twin[k]];
    pruned[k] = pruned[twin[k]];
  }
  return out;
}

Candidate OptimiseTopology(const DesignContext& c, Topology t, const SearchBudget& budget,
                           std::vector<Alternative>& pool, int threads, double best_so_far) {
  const SearchBox box = SearchSpace(c, t);
  Candidate cand;
  cand.topology = t;
  SearchFidelity& fid = cand.fidelity;
  fid.averaged = budget.fidelity == RunFidelity::kAveraged;
  CostRuns search_runs;
  const Objective objective = [&](const std::vector<double>& x) {
    return DesignCost(c, FromParameters(c, t, x), nullptr, budget.fidelity, &search_runs, threads);
  };
  // DIRECT-L (global) and BOBYQA (local) draw no random numbers and ask for one candidate at a
  // time; its runs go on the threads (DesignCost), so the answer stays the same for the same spec
  // on any thread count.
  MinimizerOptions mo;
  mo.global_algorithm = "GN_DIRECT_L";
  mo.seed_each_stage = false;
  mo.seed = static_cast<unsigned>(budget.seed);
  mo.global_max_evaluations = budget.global_evaluations;
  mo.local_max_evaluations = budget.local_evaluations;
  mo.relative_tolerance = 1e-4;
  if (budget.fidelity == RunFidelity::kSmallSignal) {
    // The global stage on the small-signal model, then BOBYQA exactly from its optimum. Where the
    // two models disagree at that optimum by more than kSmallSignalGlobalBound, the model did not
    // hold for this design and the whole search is rerun exactly.
    fid.small_signal = true;
    fid.small_signal_asked = true;
    CostRuns surrogate_runs;
    const Objective surrogate = [&](const std::vector<double>& x) {
      return DesignCost(c, FromParameters(c, t, x), nullptr, RunFidelity::kSmallSignal, &surrogate_runs, threads);
    };
    MinimizerOptions global = mo, local = mo;
    global.local_algorithm.clear();
    local.global_algorithm.clear();
    if (std::isfinite(best_so_far)) {
      global.give_up_after = kHopelessProbe;
      global.give_up_above = kHopelessProbeFactor * kSmallSignalHopeless * best_so_far;
    }
    const MinimizationSummary g = Minimize(surrogate, box.x0, box.lower, box.upper, global);
    fid.small_signal_runs = surrogate_runs.small_signal;
    // Where the model paid on no run (a slow encoder: every run was exact) the search was the
    // exact one, restarted at the global optimum; it is reported as exact.
    fid.small_signal = surrogate_runs.small_signal > 0;
    const Objective exact_objective = [&](const std::vector<double>& x) {
      return DesignCost(c, FromParameters(c, t, x), nullptr, RunFidelity::kExact, &search_runs, threads);
    };
    // The exact cost at the global optimum first: where the models disagree there beyond the bound
    // the exact search runs from the start, as without the model (the same result, bit for bit).
    const double exact_at_optimum = exact_objective(g.x);
    fid.global_rel_difference = std::abs(exact_at_optimum - g.final_cost) / std::max(exact_at_optimum, 1e-12);
    search_runs.exact += surrogate_runs.exact;
    // A cost that is not a number (a run that failed) on either model falls back too; a topology
    // far behind an earlier one on both models does not.
    const bool disagree = !std::isfinite(exact_at_optimum) || !std::isfinite(g.final_cost) ||
                          !(fid.global_rel_difference <= kSmallSignalGlobalBound);
    // Both over the bar (a cost that is not a number is over no bar: it falls back instead).
    fid.hopeless = exact_at_optimum > kSmallSignalHopeless * best_so_far &&
                   g.final_cost > kSmallSignalHopeless * best_so_far;
    // Where the model paid on no run (a slow encoder) the global stage was the exact one.
    const char* where = fid.small_signal ? "on the small-signal model" : "on the exact simulator (the small-signal "
                                                                          "model paid on no run)";
    if (fid.hopeless) {
      // Far behind on both models: it cannot plausibly win, so it is not searched further; its
      // candidate is the global optimum (scored exactly) and the E-series set nearest it.
      cand.summary = g;
      cand.summary.initial_cost = exact_at_optimum;
      cand.summary.final_cost = exact_at_optimum;
      cand.summary.evaluations = 1;  // exact: the optimum's (the global stage's are in the message)
      cand.summary.message = fmt::format(
          "{} {} ({} evaluations); not searched past the global stage: {:.3g} exactly at its optimum, over {:g}x "
          "the best feasible design found before it ({:.3g})",
          g.message, where, g.evaluations, exact_at_optimum, kSmallSignalHopeless, best_so_far);
    } else if (disagree) {
      fid.global_fallback = true;
      cand.summary = Minimize(exact_objective, box.x0, box.lower, box.upper, mo);
      cand.summary.evaluations += 1;
      cand.summary.message = fmt::format(
          "the small-signal global stage disagreed with the exact cost by {:.0f} % at its optimum (bound {:.0f} %): "
          "exact search, {}",
          100 * fid.global_rel_difference, 100 * kSmallSignalGlobalBound, cand.summary.message);
    } else {
      local.x0_cost = exact_at_optimum;  // already scored: BOBYQA starts there
      cand.summary = Minimize(exact_objective, g.x, box.lower, box.upper, local);
      cand.summary.message =
          fmt::format("{} {} ({} evaluations); then exactly: {}", g.message, where, g.evaluations, cand.summary.message);
    }
  } else {
    cand.summary = Minimize(objective, box.x0, box.lower, box.upper, mo);
  }
  cand.ideal = FromParameters(c, t, cand.summary.x);
  cand.ideal_cost = cand.summary.final_cost;
  fid.averaged_runs = search_runs.averaged;
  fid.exact_runs = search_runs.exact;

  // The E-series neighbourhood, screened at the search's fidelity.
  std::vector<CircuitDesign> sets = SnappedNeighbourhood(c, cand.ideal);
  if (fid.hopeless && !sets.empty()) {
    // Not searched further: the set nearest the global optimum stands for the topology.
    const auto nearest = std::min_element(sets.begin(), sets.end(), [&](const CircuitDesign& a, const CircuitDesign& b) {
      return LogDistance(c.spec, a, cand.ideal) < LogDistance(c.spec, b, cand.ideal);
    });
    sets = {*nearest};
  }
  const size_t n = sets.size();
  std::vector<double> screened(n), exact(n, NAN);
  std::vector<std::vector<ProfileScore>> scores(n);
  std::vector<CostRuns> runs(n);
  std::vector<bool> pruned(n, false);
  if (budget.fidelity != RunFidelity::kAveraged) {
    NeighbourhoodScores screen = ScreenNeighbourhood(c, sets, cand.ideal, threads);
    exact = std::move(screen.cost);
    scores = std::move(screen.scores);
    runs = std::move(screen.runs);
    pruned = std::move(screen.pruned);
    for (size_t k = 0; k < n; ++k) screened[k] = pruned[k] ? std::numeric_limits<double>::infinity() : exact[k];
  } else {
    ParallelFor(static_cast<int>(n), threads, [&](int i) {
      const size_t k = static_cast<size_t>(i);
      screened[k] = DesignCost(c, sets[k], &scores[k], budget.fidelity, &runs[k]);
      if (runs[k].averaged == 0) exact[k] = screened[k];  // every run was exact already
    });
  }
  for (size_t k = 0; k < n; ++k) fid.pruned_sets += pruned[k] ? 1 : 0;
  for (const CostRuns& r : runs) {
    fid.averaged_runs += r.averaged;
    fid.exact_runs += r.exact;
  }
  // The finalists, the best screened sets that ran partly averaged, are re-scored exactly; where
  // the models disagree beyond the bound, every set is.
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return screened[a] < screened[b]; });
  const auto rescore = [&](const std::vector<size_t>& which) {
    std::vector<CostRuns> more(which.size());
    ParallelFor(static_cast<int>(which.size()), threads, [&](int i) {
      const size_t k = which[static_cast<size_t>(i)];
      exact[k] = DesignCost(c, sets[k], &scores[k], RunFidelity::kExact, &more[static_cast<size_t>(i)]);
    });
    for (const CostRuns& r : more) fid.exact_runs += r.exact;
  };
  std::vector<size_t> finalists;
  for (size_t i = 0; i < n && static_cast<int>(finalists.size()) < kSearchFinalists; ++i) {
    if (std::isnan(exact[order[i]]) && !pruned[order[i]]) finalists.push_back(order[i]);
  }
  rescore(finalists);
  fid.finalists = static_cast<int>(finalists.size());
  for (size_t k : finalists) {
    fid.max_rel_difference = std::max(fid.max_rel_difference, std::abs(exact[k] - screened[k]) / std::max(exact[k], 1e-12));
  }
  if (fid.max_rel_difference > kSearchFidelityBound) {
    fid.fallback = true;
    std::vector<size_t> rest;
    for (size_t i = 0; i < n; ++i) {
      if (std::isnan(exact[i]) && !pruned[i]) rest.push_back(i);
    }
    rescore(rest);
  }
  // The winner and the pool: sets whose cost is exact (the screened-only ones are not offered as
  // alternatives, their cost being the averaged model's).
  std::vector<double> distance(n);
  for (size_t i = 0; i < n; ++i) {
    if (std::isnan(exact[i])) continue;
    pool.push_back({sets[i], exact[i]});
    distance[i] = LogDistance(c.spec, sets[i], cand.ideal);
  }
  double best = std::numeric_limits<double>::infinity();
  if (const size_t w = WinnerOf(exact, distance); w < n) {
    best = exact[w];
    cand.snapped = sets[w];
    cand.scores = scores[w];
    fid.winner_rel_difference = std::abs(exact[w] - screened[w]) / std::max(exact[w], 1e-12);
  }
  cand.cost = best;
  if (fid.small_signal && std::isfinite(best)) {
    // How far the two models disagree on the set chosen (design.json fidelity).
    CostRuns r;
    const double small = DesignCost(c, cand.snapped, nullptr, RunFidelity::kSmallSignal, &r, threads);
    fid.small_signal_runs += r.small_signal;
    fid.winner_rel_difference = std::abs(best - small) / std::max(best, 1e-12);
  }
  cand.loop = AnalyseLoop(c.spec, cand.snapped);
  cand.violations = Findings(ConstraintViolations(c, cand.snapped));
  return cand;
}

Candidate ScoreDesign(const DesignContext& c, const CircuitDesign& d, Topology t) {
  Candidate cand;
  cand.topology = t;
  cand.ideal = d;
  cand.snapped = d;
  cand.cost = DesignCost(c, d, &cand.scores);
  cand.ideal_cost = cand.cost;
  cand.loop = AnalyseLoop(c.spec, d);
  cand.violations = Findings(ConstraintViolations(c, d));
  return cand;
}

}  // namespace tachopll
