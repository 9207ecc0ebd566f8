#pragma once

#include <cstdint>
#include <vector>

#include "design/circuit_design.hpp"
#include "sim/experiment.hpp"
#include "spec/spec.hpp"

namespace tachopll {

/// Scores circuits on an Experiment: the motion and the encoder edges do not depend on the
/// circuit, so they are computed once and every candidate reuses them.
class Evaluator {
 public:
  explicit Evaluator(Experiment experiment) : experiment_(std::move(experiment)) {}

  /// The score of a circuit on every profile of the experiment, in order.
  std::vector<ProfileScore> Score(const PllCircuit& circuit) const;
  /// The same on another disc (Experiment::RunProfile with a disc seed).
  std::vector<ProfileScore> Score(const PllCircuit& circuit, std::uint64_t disc_seed) const;
  /// The score of a circuit on profile `index` alone.
  ProfileScore ScoreProfile(const PllCircuit& circuit, size_t index) const {
    return experiment_.RunAndScore(circuit, index);
  }
  /// The same at `fidelity` (averaged where the model holds, exact elsewhere).
  std::vector<ProfileScore> Score(const PllCircuit& circuit, RunFidelity fidelity) const;
  ProfileScore ScoreProfile(const PllCircuit& circuit, size_t index, RunFidelity fidelity) const {
    return experiment_.RunAndScore(circuit, index, fidelity);
  }

  /// One number to minimise over a set of scores: their mean of (RMSE (m/s) plus max_speed per
  /// cycle slip (at most 20) and per run out of lock, plus max_speed times the relative shortfall
  /// of the PC1 phase margin below 0.3 rad, plus max_speed per second of lag over
  /// requirements.max_lag_s where the speed changes, plus max_speed times the relative shortfall
  /// of a phase kick's effective damping below kMinKickDamping and its settling beyond
  /// kMaxKickSettleCycles, sim/metrics.hpp, plus max_speed times the relative excess of the
  /// phase error over half a cycle, the margin against slipping in other builds).
  double Cost(const std::vector<ProfileScore>& scores) const;

  const Experiment& experiment() const { return experiment_; }
  const Spec& spec() const { return experiment_.spec(); }

 private:
  Experiment experiment_;
};

}  // namespace tachopll
