#include "design/objective.hpp"

#include <algorithm>

#include "design/calibration.hpp"
#include "design/constraints.hpp"
#include "design/parallel_for.hpp"

namespace tachopll {
namespace {

// One run of the objective: a circuit on one profile of the design experiment.
struct CostRun {
  PllCircuit circuit;
  size_t profile{0};
};

// The objective's runs in their canonical order (the order Evaluator::Cost sums them in): every
// profile of the experiment, then (PC2) the hold at the lowest speed with the 3-state leakage at
// its datasheet maximum of either sign, then the phase kick at both ends of the knee's
// threshold uncertainty.
std::vector<CostRun> CostRunsOf(const DesignContext& c, const CircuitDesign& d) {
  const PllCircuit circuit = BuildCircuit(c.spec, d);
  const Experiment& ex = c.evaluator.experiment();
  std::vector<CostRun> out;
  for (size_t i = 0; i < ex.size(); ++i) out.push_back({circuit, i});
  const auto hold = ex.Find(ProfileId::kHoldMinSpeed);
  if (d.comparator == PhaseComparator::kPc2 && hold) {
    // Robustness to the 3-state leakage (the datasheet maximum, either sign), where it hurts
    // most: the hold at the lowest speed, whose edges are furthest apart.
    const double leak = c.chip.Comparator(PhaseComparator::kPc2).tristate_leakage.value();
    for (double sign : {-1.0, 1.0}) {
      PllCircuit corner = circuit;
      corner.pc2_leakage = Ampere(sign * leak);
      out.push_back({corner, *hold});
    }
  }
  const auto kick = ex.Find(ProfileId::kPhaseKickMinSpeed);
  if (kick) {
    // The damping at the lowest speed moves with the follower's threshold (it sets the loop gain
    // and the drive down there): the kick is rerun at both ends of the knee's uncertainty.
    for (double shift : {c.chip.threshold_shift_min_v, c.chip.threshold_shift_max_v}) {
      if (shift == 0.0) continue;
      CircuitDesign corner = d;
      corner.chip_instance.threshold_shift_v += shift;
      // A board with this chip is calibrated on its own curve.
      corner.calibration = CalibrateAt(c.spec, corner, CalibrationSpeeds(c.spec, CalibrationPointCount(d.calibration)));
      out.push_back({BuildCircuit(c.spec, corner), *kick});
    }
  }
  return out;
}

// max_speed × the relative excess of every constraint violation, summed in constraints' order.
double AddConstraintCost(const DesignContext& c, const CircuitDesign& d, double cost) {
  for (const Violation& v : ConstraintViolations(c, d)) cost += c.spec.motion.max_speed.value() * v.excess;
  return cost;
}

// The nominal scores: the experiment's profiles, the first of the canonical runs.
std::vector<ProfileScore> NominalScores(const DesignContext& c, const std::vector<ProfileScore>& scored) {
  const size_t n = c.evaluator.experiment().size();
  return {scored.begin(), scored.begin() + static_cast<std::ptrdiff_t>(std::min(n, scored.size()))};
}

// What the scheduler expects a run to take, to hand the longest out first: from the run's own
// start (WarmupPolicy::CircuitSeconds).
double ExpectedRunTime(const DesignContext& c, const CostRun& r) {
  const Experiment& ex = c.evaluator.experiment();
  return ExpectedRunWork(ex.at(r.profile), ex.RunStartS(r.circuit, r.profile));
}

}  // namespace

double DesignCost(const DesignContext& c, const CircuitDesign& d, std::vector<ProfileScore>* scores_out,
                  RunFidelity fidelity, CostRuns* runs, int threads) {
  const std::vector<CostRun> todo = CostRunsOf(c, d);
  std::vector<ProfileScore> scored(todo.size());
  // One candidate's runs side by side: the optimiser asks for one candidate at a time, and the
  // runs differ in size by up to 20× (the paper's 20 s profiles against the holds), so they are
  // handed out largest first to whichever thread is free.
  std::vector<int> order(todo.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  if (threads > 1) {
    std::vector<double> expected(todo.size());
    for (size_t i = 0; i < todo.size(); ++i) expected[i] = ExpectedRunTime(c, todo[i]);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return expected[static_cast<size_t>(a)] > expected[static_cast<size_t>(b)]; });
  }
  ParallelForInOrder(order, threads, [&](int i) {
    const CostRun& r = todo[static_cast<size_t>(i)];
    scored[static_cast<size_t>(i)] = c.evaluator.ScoreProfile(r.circuit, r.profile, fidelity);
  });
  if (runs) {
    for (const ProfileScore& s : scored) ++(s.averaged ? runs->averaged : s.small_signal ? runs->small_signal : runs->exact);
  }
  const double cost = AddConstraintCost(c, d, c.evaluator.Cost(scored));
  if (scores_out) *scores_out = NominalScores(c, scored);
  return cost;
}

std::optional<double> BoundedDesignCost(const DesignContext& c, const CircuitDesign& d, double prune_above,
                                        const std::vector<double>& priority, std::vector<ProfileScore>* scores_out,
                                        CostRuns* runs, std::vector<double>* terms_out) {
  const std::vector<CostRun> todo = CostRunsOf(c, d);
  std::vector<size_t> order(todo.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (priority.size() == todo.size()) {
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return priority[a] > priority[b]; });
  }
  // Every term of Evaluator::Cost is ≥ 0 and so is every constraint's, so the constraints' cost
  // plus the runs scored so far, over the number of runs, never exceeds the full cost: once it
  // passes prune_above the set cannot come below it. The margin covers the different order of
  // summation.
  const double n = static_cast<double>(todo.size());
  double lower = AddConstraintCost(c, d, 0.0);
  const double limit = prune_above * (1.0 + kCostTie);
  std::vector<ProfileScore> scored(todo.size());
  std::vector<double> terms(todo.size(), 0.0);
  for (size_t k : order) {
    if (lower > limit) return std::nullopt;
    scored[k] = c.evaluator.ScoreProfile(todo[k].circuit, todo[k].profile, RunFidelity::kExact);
    if (runs) ++runs->exact;
    terms[k] = c.evaluator.Cost({scored[k]});
    lower += terms[k] / n;
  }
  if (lower > limit) return std::nullopt;
  // The cost exactly as DesignCost sums it (the canonical order), so a set that is not pruned
  // gets the same bits either way.
  const double cost = AddConstraintCost(c, d, c.evaluator.Cost(scored));
  if (scores_out) *scores_out = NominalScores(c, scored);
  if (terms_out) *terms_out = std::move(terms);
  return cost;
}

std::vector<double> RunWork(const DesignContext& c, const CircuitDesign& d) {
  std::vector<double> out;
  // The screen's measure (its run order divides by it): the prepared edges and samples. It is not
  // ExpectedRunWork, the scheduler's, so that which sets the screen prunes stays as it was.
  for (const CostRun& r : CostRunsOf(c, d)) {
    const PreparedProfile& p = c.evaluator.experiment().at(r.profile);
    out.push_back(static_cast<double>(p.edges.size() + p.t.size()) + 1.0);
  }
  return out;
}

}  // namespace tachopll
