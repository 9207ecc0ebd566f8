#pragma once

#include <string>
#include <vector>

#include "sim/experiment.hpp"
#include "spec/spec.hpp"

namespace tachopll {

/// The phase kick at the lowest speed must settle and not ring, unless its response is small:
/// harmless when its peak stays within a quarter of requirements.max_error_m_s; otherwise an
/// effective damping (log decrement) of at least 0.2 (each swing at most 28 % of the one before)
/// and settling (within 10 % of the peak, or a quarter of the requirement) in at most 10 input
/// periods or twice requirements.max_lag_s, whichever is longer.
inline constexpr double kMinKickDamping = 0.2;
bool KickOk(const Spec& spec, const Ringing& ringing);
/// How far a kick misses KickOk, relative (0 when it passes), for the optimiser's cost.
double KickShortfall(const Spec& spec, const Ringing& ringing);

/// True when a score set meets the spec: locked everywhere, RMSE ≤ max_error, lag ≤ max_lag
/// where the speed changes, no ringing after the phase kick, the ADC input within its maximum.
bool MeetsRequirements(const Spec& spec, const std::vector<ProfileScore>& scores);

/// How far a score set is inside the requirements, relative: the smallest of 1 − RMSE/max_error,
/// 1 − lag/max_lag (where the speed changes), the kick's (the larger of its harmless margin
/// 1 − peak/(¼ max_error) and the least of damping/0.2 − 1 and 1 − settling/limit), and
/// 1 − ADC maximum/(vref + 0.3 V), over the profiles; −1 for a run out of lock. > 0 exactly when
/// MeetsRequirements (up to the boundaries' equality).
double RequirementMargin(const Spec& spec, const std::vector<ProfileScore>& scores);
/// RequirementMargin's kick term: max(1 − peak/(¼ max_error), min(damping/0.2 − 1,
/// max(−1, 1 − settling/limit))) (−1 for a kick that never settles); 1 for a run without a kick.
/// Not smooth in the parts: the damping and the settling time jump where a swing crosses the
/// measure's thresholds.
double KickMargin(const Spec& spec, const Ringing& ringing);
/// RequirementMargin without the kick terms: every RMSE, lag and ADC term (the kick profile's
/// too); −1 for a run out of lock. RequirementMargin = min(this, every profile's KickMargin).
double SmoothRequirementMargin(const Spec& spec, const std::vector<ProfileScore>& scores);

/// The first requirement a score set misses, as "<code> on <profile>" ("" when it meets them all);
/// the codes are verdict.hpp's (loses-lock, rmse-exceeds-requirement, ...).
std::string FirstFailure(const Spec& spec, const std::vector<ProfileScore>& scores);

}  // namespace tachopll
