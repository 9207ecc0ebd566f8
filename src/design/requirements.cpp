#include "design/requirements.hpp"

#include <algorithm>

namespace tachopll {

namespace {

bool Harmless(const Spec& spec, const Ringing& r) { return r.peak_m_s <= 0.25 * spec.requirements.max_error.value(); }

double SettleLimitS(const Spec& spec, const Ringing& r) {
  return KickSettleLimitS(r.input_hz, spec.requirements.max_lag.value());
}

}  // namespace

bool KickOk(const Spec& spec, const Ringing& r) {
  if (!r.kicked || Harmless(spec, r)) return true;
  return r.damping >= kMinKickDamping && r.settle_s >= 0 && r.settle_s <= SettleLimitS(spec, r);
}

double KickShortfall(const Spec& spec, const Ringing& r) {
  if (KickOk(spec, r)) return 0.0;
  double miss = std::max(0.0, (kMinKickDamping - r.damping) / kMinKickDamping);
  const double settle = r.settle_s >= 0 ? r.settle_s / SettleLimitS(spec, r) - 1.0 : 1.0;
  return std::min(miss + std::clamp(settle, 0.0, 1.0), 2.0);
}

std::string FirstFailure(const Spec& spec, const std::vector<ProfileScore>& scores) {
  for (const ProfileScore& s : scores) {
    const char* code = !s.locked                                                       ? "loses-lock"
                       : s.metrics.rmse_m_s > spec.requirements.max_error.value()      ? "rmse-exceeds-requirement"
                       : !s.steady && s.metrics.lag_s > spec.requirements.max_lag.value() ? "lag-exceeds-requirement"
                       : !KickOk(spec, s.ringing)                                      ? "rings"
                       : s.adc_in_max_v > spec.adc.vref.value() + 0.3                  ? "adc-overvoltage"
                                                                                       : nullptr;
    if (code != nullptr) return std::string(code) + " on " + s.profile;
  }
  return "";
}

double KickMargin(const Spec& spec, const Ringing& r) {
  if (!r.kicked) return 1.0;
  const double harmless = 1.0 - r.peak_m_s / (0.25 * spec.requirements.max_error.value());
  // Settling past twice the limit counts as never (as in KickShortfall): the kick's response is
  // read only that far (PreparedProfile::dense_until_s), so the margin does not depend on it.
  const double settles = r.settle_s >= 0 ? std::max(-1.0, 1.0 - r.settle_s / SettleLimitS(spec, r)) : -1.0;
  return std::max(harmless, std::min(r.damping / kMinKickDamping - 1.0, settles));
}

double SmoothRequirementMargin(const Spec& spec, const std::vector<ProfileScore>& scores) {
  double m = 1.0;
  for (const ProfileScore& s : scores) {
    if (!s.locked) return -1.0;
    m = std::min(m, 1.0 - s.metrics.rmse_m_s / spec.requirements.max_error.value());
    if (!s.steady) m = std::min(m, 1.0 - s.metrics.lag_s / spec.requirements.max_lag.value());
    m = std::min(m, 1.0 - s.adc_in_max_v / (spec.adc.vref.value() + 0.3));
  }
  return m;
}

double RequirementMargin(const Spec& spec, const std::vector<ProfileScore>& scores) {
  for (const ProfileScore& s : scores) {
    if (!s.locked) return -1.0;
  }
  double m = SmoothRequirementMargin(spec, scores);
  for (const ProfileScore& s : scores) m = std::min(m, KickMargin(spec, s.ringing));
  return m;
}

bool MeetsRequirements(const Spec& spec, const std::vector<ProfileScore>& scores) {
  return FirstFailure(spec, scores).empty();
}

}  // namespace tachopll
