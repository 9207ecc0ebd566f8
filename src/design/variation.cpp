#include "design/variation.hpp"

#include <algorithm>
#include <cmath>

namespace tachopll {
namespace {

// The effective R1 of a trimmed board: the setting of RV1 at which the board's VCO runs at
// target_hz with VCO_IN = target_v, within the trimmer's travel.
Ohm TrimmedR1(const CircuitDesign& b, double fixed_factor, double pot_factor) {
  const double lo = b.trim.fixed.value() * fixed_factor;
  return R1ForTarget(b, b.trim.target_v.value(), b.trim.target_hz.value(), lo, lo + b.trim.pot.value() * pot_factor);
}

}  // namespace

Ohm R1ForTarget(const CircuitDesign& board, double target_v, double target_hz, double lo, double hi) {
  CircuitDesign t = board;
  auto f_at = [&](double r1) {
    t.vco.r1 = Ohm(r1);
    return t.Vco().FrequencyHz(target_v);
  };
  if (f_at(lo) <= target_hz) return Ohm(lo);
  if (f_at(hi) >= target_hz) return Ohm(hi);
  double a = lo, z = hi;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (a + z);
    (f_at(mid) > target_hz ? a : z) = mid;
  }
  return Ohm(0.5 * (a + z));
}

CircuitDesign AtCalibration(const CircuitDesign& design, const BuildVariation& v) {
  CircuitDesign b = design;
  b.ForEachPart([&](const std::string& ref, bool, double& value) {
    const auto it = v.parts.find(ref);
    if (it != v.parts.end()) value *= it->second.factor;
  });
  b.vdd = design.vdd * v.supply;
  b.chip_instance.scale = design.chip_instance.scale * v.chip_spread;
  b.chip_instance.threshold_shift_v = design.chip_instance.threshold_shift_v + v.threshold_shift_v;
  b.chip_instance.bow = design.chip_instance.bow + v.bow;
  if (b.trim.present()) {
    const auto factor = [&](const char* ref) {
      const auto it = v.parts.find(ref);
      return it == v.parts.end() ? 1.0 : it->second.factor;
    };
    b.vco.r1 = TrimmedR1(b, factor("R1"), factor("RV1"));
  }
  return b;
}

CircuitDesign AtTemperature(const CircuitDesign& calibrated, const BuildVariation& v,
                            double calibration_c) {
  const double dt = v.temperature_c - calibration_c;
  CircuitDesign b = calibrated;
  b.ForEachPart([&](const std::string& ref, bool, double& value) {
    const auto it = v.parts.find(ref);
    if (it != v.parts.end()) value *= 1.0 + it->second.tempco_per_c * dt;
  });
  if (b.trim.present()) {
    // The trimmed R1 drifts with its fixed part and the trimmer (both counted in "R1").
    const auto it = v.parts.find("R1");
    if (it != v.parts.end()) b.vco.r1 = b.vco.r1 * (1.0 + it->second.tempco_per_c * dt);
  }
  b.chip_instance.scale = calibrated.chip_instance.scale * (1.0 + v.chip_tempco_per_c * dt);
  return b;
}

BuildVariation TemperatureCorner(const Spec& spec, const ChipModel& chip, bool hot) {
  BuildVariation v;
  const EnvironmentSpec& e = spec.environment;
  v.temperature_c = hot ? e.temperature_max_c : e.temperature_min_c;
  const double dt = v.temperature_c - e.calibration_c;
  const double lo = chip.tempco_min(spec.pll.supply.value()), hi = chip.tempco_max(spec.pll.supply.value());
  v.chip_tempco_per_c = std::abs(lo * dt) > std::abs(hi * dt) ? lo : hi;
  return v;
}

}  // namespace tachopll
