#include "design/topology_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

}  // namespace

Candidate OptimiseTopology(const DesignContext& c, Topology t, const SearchBudget& budget,
                           std::vector<Alternative>& pool, int threads) {
  const SearchBox box = SearchSpace(c, t);
  Candidate cand;
  cand.topology = t;
  SearchFidelity& fid = cand.fidelity;
  fid.averaged = budget.fidelity == RunFidelity::kAveraged;
  CostRuns search_runs;
  const Objective objective = [&](const std::vector<double>& x) {
    return DesignCost(c, FromParameters(c, t, x), nullptr, budget.fidelity, &search_runs);
  };
  // DIRECT-L (global) and BOBYQA (local) draw no random numbers, so topologies can be optimised
  // in parallel and the answer stays the same for the same spec.
  MinimizerOptions mo;
  mo.global_algorithm = "GN_DIRECT_L";
  mo.seed_each_stage = false;
  mo.seed = static_cast<unsigned>(budget.seed);
  mo.global_max_evaluations = budget.global_evaluations;
  mo.local_max_evaluations = budget.local_evaluations;
  mo.relative_tolerance = 1e-4;
  cand.summary = Minimize(objective, box.x0, box.lower, box.upper, mo);
  cand.ideal = FromParameters(c, t, cand.summary.x);
  cand.ideal_cost = cand.summary.final_cost;
  fid.averaged_runs = search_runs.averaged;
  fid.exact_runs = search_runs.exact;

  // The E-series neighbourhood, screened at the search's fidelity.
  const std::vector<CircuitDesign> sets = SnappedNeighbourhood(c, cand.ideal);
  const size_t n = sets.size();
  std::vector<double> screened(n), exact(n, NAN);
  std::vector<std::vector<ProfileScore>> scores(n);
  std::vector<CostRuns> runs(n);
  ParallelFor(static_cast<int>(n), threads, [&](int i) {
    const size_t k = static_cast<size_t>(i);
    screened[k] = DesignCost(c, sets[k], &scores[k], budget.fidelity, &runs[k]);
    if (runs[k].averaged == 0) exact[k] = screened[k];  // every run was exact already
  });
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
    if (std::isnan(exact[order[i]])) finalists.push_back(order[i]);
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
      if (std::isnan(exact[i])) rest.push_back(i);
    }
    rescore(rest);
  }
  // The winner and the pool: sets whose cost is exact (the screened-only ones are not offered as
  // alternatives, their cost being the averaged model's).
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    if (std::isnan(exact[i])) continue;
    pool.push_back({sets[i], exact[i]});
    if (exact[i] < best) {
      best = exact[i];
      cand.snapped = sets[i];
      cand.scores = scores[i];
      fid.winner_rel_difference = std::abs(exact[i] - screened[i]) / std::max(exact[i], 1e-12);
    }
  }
  cand.cost = best;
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
