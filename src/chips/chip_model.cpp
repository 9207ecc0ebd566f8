#include "chips/chip_model.hpp"

#include <algorithm>
#include <cmath>

namespace tachopll {

Volt DemodulatorModel::Offset(Volt vdd, Ohm rs) const {
  const double at10 = offset_10k(vdd.value());
  const double at50 = offset_50k(vdd.value());
  // Interpolate in log(RS) between the two rows the datasheet gives; hold beyond them.
  const double t = std::clamp(std::log(rs.value() / 10e3) / std::log(5.0), 0.0, 1.0);
  return Volt(at10 + t * (at50 - at10));
}

Farad ChipModel::C1Min(Volt vdd) const {
  return Farad(vdd.value() >= 10.0 ? c1_min_at_10v_f : c1.min);
}

std::pair<VcoParts, Volt> ChipModel::PointConditions(const DigitisedCurve& curve,
                                                     double x) const {
  VcoParts parts = curve.parts;
  Volt vin = curve.vco_in_half_supply ? curve.supply / 2.0 : curve.vco_in;
  if (curve.x_is_c1) {
    parts.c1 = Farad(x);
  } else {
    vin = Volt(x);
  }
  return {parts, vin};
}

bool ChipModel::InFitDomain(const DigitisedCurve& curve, double x) const {
  const auto [parts, vin] = PointConditions(curve, x);
  const double r = std::isfinite(parts.r1.value()) ? parts.r1.value() : parts.r2.value();
  if (r < fit_domain.r_min_ohm || r > fit_domain.r_max_ohm) return false;
  if (parts.c1.value() < fit_domain.c1_min_f) return false;
  // Offset curves (R1 open) do not depend on VCO_IN.
  if (std::isfinite(parts.r1.value())) {
    if (vin.value() < fit_domain.vco_in_min_v) return false;
    if (vin.value() > curve.supply.value() - fit_domain.vco_in_max_below_vdd_v + 1e-9) return false;
  }
  return true;
}

}  // namespace tachopll
