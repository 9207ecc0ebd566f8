#include "design/vco_range.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "sim/pll_circuit.hpp"

namespace tachopll {
namespace {

// The R1/C1 tempco magnitude tachopll assumes for the timing pair before the passive table is
// consulted: metal-film R1 (±100 ppm/°C) and a C0G/PP C1 (up to ±200 ppm/°C).
constexpr double kTimingPairTempcoPerC = 300e-6;
// A multi-turn cermet trimmer is set to ±1 % at bring-up (its resolution is far finer; the
// margin covers the reading of the DVM and the trimmer's settling).
constexpr double kTrimResidual = 0.01;

}  // namespace

VcoConditions ConditionsFor(const Spec& spec, const ChipModel& chip, bool trimmed) {
  VcoConditions c;
  const Volt vdd = spec.pll.supply;
  c.spread_slow = trimmed ? 0.0 : chip.spread_slow;
  c.spread_fast = trimmed ? 0.0 : chip.spread_fast;
  c.r_tolerance = trimmed ? 0.0 : spec.parts.resistor_tolerance;
  c.c_tolerance = trimmed ? 0.0 : spec.parts.capacitor_tolerance;
  c.trim_residual = trimmed ? kTrimResidual : 0.0;
  const EnvironmentSpec& e = spec.environment;
  const double tc_lo = chip.tempco_min(vdd.value()), tc_hi = chip.tempco_max(vdd.value());
  const double d_cold = e.temperature_min_c - e.calibration_c, d_hot = e.temperature_max_c - e.calibration_c;
  c.tempco_low = std::min({tc_lo * d_cold, tc_hi * d_cold, tc_lo * d_hot, tc_hi * d_hot, 0.0});
  c.tempco_high = std::max({tc_lo * d_cold, tc_hi * d_cold, tc_lo * d_hot, tc_hi * d_hot, 0.0});
  c.passive_drift = kTimingPairTempcoPerC * std::max(std::abs(d_cold), std::abs(d_hot));
  c.threshold_shift_min_v = chip.threshold_shift_min_v;
  c.threshold_shift_max_v = chip.threshold_shift_max_v;
  c.bow = chip.linearity(vdd.value());
  c.vdd_low = vdd * (1.0 - spec.pll.supply_tolerance);
  c.vdd_high = vdd * (1.0 + spec.pll.supply_tolerance);
  return c;
}

std::pair<double, double> UsableSpan(const ChipModel& chip, const VcoConditions& c) {
  return {chip.UsableLow(c.vdd_low).value(), chip.UsableHigh(c.vdd_low).value()};
}

VcoOperatingRange OperatingRange(const ChipModel& chip, const VcoConditions& c,
                                 const FrequencyWindow& w, const VcoParts& parts) {
  // The frequency factor at a fixed VCO_IN: spread, R1 and C1 tolerance and tempco, the chip's
  // drift. A faster VCO needs less VCO_IN for f_emin; a slower one more for f_emax.
  const double fast = (1 + c.spread_fast) * (1 + c.tempco_high) * (1 + c.trim_residual) *
                      (1 + c.passive_drift) / ((1 - c.r_tolerance) * (1 - c.c_tolerance));
  const double slow = (1 - c.spread_slow) * (1 + c.tempco_low) * (1 - c.trim_residual) *
                      (1 - c.passive_drift) / ((1 + c.r_tolerance) * (1 + c.c_tolerance));
  VcoOperatingRange r;
  r.v_min = 1e300;
  r.v_max = -1e300;
  r.top_slow_hz = 1e300;
  // The corners' descriptions are formatted once, for the two that bind: the bisections of
  // TopSpan and the feasibility map's cells call this thousands of times.
  struct Corner {
    double vdd{0.0}, shift{0.0}, bow{0.0};
  } lo_at, hi_at;
  for (double shift : {c.threshold_shift_min_v, c.threshold_shift_max_v}) {
    for (double bow : {-c.bow, c.bow}) {
      for (Volt vdd : {c.vdd_low, c.vdd_high}) {
        const VcoCurve f_fast = VcoCurve::Chip(chip.vco, parts, vdd, {fast, shift, bow});
        const VcoCurve f_slow = VcoCurve::Chip(chip.vco, parts, vdd, {slow, shift, bow});
        const double v_lo = f_fast.InputFor(w.f_emin.value());
        const double v_hi = f_slow.InputFor(w.f_emax.value());
        if (v_lo < r.v_min) {
          r.v_min = v_lo;
          lo_at = {vdd.value(), shift, bow};
        }
        if (v_hi > r.v_max) {
          r.v_max = v_hi;
          hi_at = {vdd.value(), shift, bow};
        }
        r.top_slow_hz = std::min(r.top_slow_hz, f_slow.FrequencyHz(vdd.value()));
      }
    }
  }
  // The threshold in absolute volts (its nominal plus the shift), for a bench reader.
  const auto where = [&](const Corner& k) {
    return fmt::format("VDD {:.3g} V, threshold {:.2f} V, bow {:+.1f} %", k.vdd,
                       chip.vco.CoefficientsAt(Volt(k.vdd)).threshold.value() + k.shift, 100 * k.bow);
  };
  r.v_min_corner = std::string(c.trim_residual > 0 ? "trimmed, fast corner, " : "fast chip, ") + where(lo_at);
  r.v_max_corner = std::string(c.trim_residual > 0 ? "trimmed, slow corner, " : "slow chip, ") + where(hi_at);
  return r;
}

}  // namespace tachopll
