#pragma once

#include <cstdint>
#include <vector>

#include "design/candidate.hpp"
#include "design/design_context.hpp"
#include "sim/scenario.hpp"

namespace tachopll {

/// The chosen design checked by transient simulation.
struct Validation {
  /// The paper's profiles (square, triangle, chirp) with their time series and the M and T
  /// baselines at the spec's encoder and at the fine encoder: what the report plots.
  std::vector<ScenarioResult> runs;
  /// Every validation profile scored, in order: the design experiment's (the optimiser's own
  /// scores of the winner), the checks outside the optimisation (the ramp at the spec's
  /// acceleration limits, a mid-range step, the unlocked start), then the temperature corners
  /// (the paper's profiles and the highest speed at the hot and cold ends, "square@50C").
  std::vector<ProfileScore> scores;
};

/// The hole count of the fine encoder the report compares with: 4096 edges per wheel turn
/// (the paper's best M-method encoder) at the spec's gearing.
int FineEncoderHoles(const Spec& spec);

/// The paper's profiles (square, triangle, chirp): the validation runs them with the baselines.
bool IsPaperProfile(ProfileId id);

/// The checks run on the winner beside the design experiment: the ramp at the acceleration
/// limits, the mid-range step (for its settling time) and the unlocked start.
std::vector<Profile> CheckProfiles(const Spec& spec, const FrequencyWindow& window);

/// Validates the chosen design: its scores on the design experiment (as the optimiser scored
/// it), the check profiles, and the paper's profiles with the baselines for the report.
/// Its runs go side by side on `threads` threads; the result is the same on any thread count.
Validation ValidateDesign(const DesignContext& c, const Candidate& chosen, std::uint64_t seed, int threads = 1);

/// The score of profile `id` in a set of scores, or nullptr.
const ProfileScore* FindScore(const std::vector<ProfileScore>& scores, ProfileId id);

}  // namespace tachopll
