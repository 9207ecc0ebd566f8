#include "design/evaluator.hpp"

#include "design/requirements.hpp"

#include <algorithm>

namespace tachopll {
namespace {

// The XOR phase margin the designer keeps at every instant of the validation runs (rad).
constexpr double kMinPhaseMarginRad = 0.3;
// The phase error a nominal run may reach before the cost counts it (a slip is at 1 cycle).
constexpr double kMaxPhaseErrorCycles = 0.5;
// How much more an m/s of RMSE above requirements.max_error_m_s costs than one below it: the
// mean RMSE alone would trade a failing profile for small gains on profiles that already pass.
constexpr double kOverRequirementWeight = 10.0;

}  // namespace

std::vector<ProfileScore> Evaluator::Score(const PllCircuit& circuit) const {
  std::vector<ProfileScore> out;
  for (size_t i = 0; i < experiment_.size(); ++i) out.push_back(ScoreProfile(circuit, i));
  return out;
}

std::vector<ProfileScore> Evaluator::Score(const PllCircuit& circuit, RunFidelity fidelity) const {
  std::vector<ProfileScore> out;
  for (size_t i = 0; i < experiment_.size(); ++i) out.push_back(ScoreProfile(circuit, i, fidelity));
  return out;
}

std::vector<ProfileScore> Evaluator::Score(const PllCircuit& circuit, std::uint64_t disc_seed) const {
  std::vector<ProfileScore> out;
  for (size_t i = 0; i < experiment_.size(); ++i) out.push_back(experiment_.RunAndScore(circuit, i, disc_seed));
  return out;
}

double Evaluator::Cost(const std::vector<ProfileScore>& scores) const {
  const Spec& spec = experiment_.spec();
  const double vmax = spec.motion.max_speed.value();
  double cost = 0.0;
  for (const ProfileScore& s : scores) {
    cost += s.metrics.rmse_m_s;
    cost += kOverRequirementWeight * std::max(0.0, s.metrics.rmse_m_s - spec.requirements.max_error.value());
    cost += vmax * std::min(s.cycle_slips, 20);
    if (!s.locked) cost += vmax;
    // PC1 only: keep the XOR phase away from its limits (0 and π), or tolerances will break lock.
    if (s.min_phase_margin_rad > 0.0 && s.min_phase_margin_rad < kMinPhaseMarginRad) {
      cost += vmax * (kMinPhaseMarginRad - s.min_phase_margin_rad) / kMinPhaseMarginRad;
    }
    if (!s.steady && s.metrics.lag_s > spec.requirements.max_lag.value()) {
      cost += vmax * (s.metrics.lag_s - spec.requirements.max_lag.value());
    }
    // The phase kick at the lowest speed must not ring (the large-signal damping there).
    cost += vmax * KickShortfall(spec, s.ringing);
    // Keep half a cycle of margin against slipping: parts and temperature move the loop's gain.
    if (s.max_phase_error_cycles > kMaxPhaseErrorCycles) {
      cost += vmax * (s.max_phase_error_cycles - kMaxPhaseErrorCycles) / (1.0 - kMaxPhaseErrorCycles);
    }
  }
  return cost / static_cast<double>(std::max<size_t>(scores.size(), 1));
}

}  // namespace tachopll
