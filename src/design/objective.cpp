#include "design/objective.hpp"

#include "design/calibration.hpp"
#include "design/constraints.hpp"

namespace tachopll {

double DesignCost(const DesignContext& c, const CircuitDesign& d, std::vector<ProfileScore>* scores_out,
                  RunFidelity fidelity, CostRuns* runs) {
  const PllCircuit circuit = BuildCircuit(c.spec, d);
  const std::vector<ProfileScore> scores = c.evaluator.Score(circuit, fidelity);
  std::vector<ProfileScore> scored = scores;
  const auto hold = c.evaluator.experiment().Find(ProfileId::kHoldMinSpeed);
  if (d.comparator == PhaseComparator::kPc2 && hold) {
    // Robustness to the 3-state leakage (the datasheet maximum, either sign), where it hurts
    // most: the hold at the lowest speed, whose edges are furthest apart.
    const double leak = c.chip.Comparator(PhaseComparator::kPc2).tristate_leakage.value();
    for (double sign : {-1.0, 1.0}) {
      PllCircuit corner = circuit;
      corner.pc2_leakage = Ampere(sign * leak);
      scored.push_back(c.evaluator.ScoreProfile(corner, *hold, fidelity));
    }
  }
  const auto kick = c.evaluator.experiment().Find(ProfileId::kPhaseKickMinSpeed);
  if (kick) {
    // The damping at the lowest speed moves with the follower's threshold (it sets the loop gain
    // and the drive down there): the kick is rerun at both ends of the knee's uncertainty.
    for (double shift : {c.chip.threshold_shift_min_v, c.chip.threshold_shift_max_v}) {
      if (shift == 0.0) continue;
      CircuitDesign corner = d;
      corner.chip_instance.threshold_shift_v += shift;
      // A board with this chip is calibrated on its own curve.
      corner.calibration = CalibrateAt(c.spec, corner, CalibrationSpeeds(c.spec, CalibrationPointCount(d.calibration)));
      scored.push_back(c.evaluator.ScoreProfile(BuildCircuit(c.spec, corner), *kick, fidelity));
    }
  }
  if (runs) {
    for (const ProfileScore& s : scored) ++(s.averaged ? runs->averaged : runs->exact);
  }
  double cost = c.evaluator.Cost(scored);
  for (const Violation& v : ConstraintViolations(c, d)) cost += c.spec.motion.max_speed.value() * v.excess;
  if (scores_out) *scores_out = scores;
  return cost;
}

}  // namespace tachopll
