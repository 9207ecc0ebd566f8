#include "design/complete_design.hpp"

#include <algorithm>
#include <cmath>

#include "chips/passive_library.hpp"
#include "design/calibration.hpp"
#include "design/variation.hpp"
#include "design/vco_sizing.hpp"

namespace tachopll {

VcoTrim TrimFor(const DesignContext& c, const CircuitDesign& d) {
  VcoTrim t;
  if (!c.trimmed) return t;
  const double rtol = c.spec.parts.resistor_tolerance, ctol = c.spec.parts.capacitor_tolerance;
  const TrimmerModel& pot = PassiveLibrary::Builtin().Trimmer();
  t.target_hz = c.w.f_emax;
  CircuitDesign nominal = d;
  nominal.trim = VcoTrim{};
  t.target_v = Volt(nominal.Vco().InputFor(c.w.f_emax.value()));
  // The span RV1 must cover: the total R1 that puts f_emax at target_v on every board the
  // trim must reach at bring-up: the chip's spread, C1's tolerance, and also the threshold,
  // the bow and the supply (each moves the R1 a given frequency needs at a fixed VCO_IN;
  // scaling by the spread and C1 alone left a slow chip with a low threshold out of reach).
  // f is monotone in the spread and C1, so their two extremes bound it; the other three are
  // tried at both ends. The 2 % margin on either side is the earlier sizing's, kept.
  const VcoConditions& k = c.vco_conditions;
  double low = 1e300, high = 0.0;
  for (const bool slow : {true, false}) {
    for (double shift : {k.threshold_shift_min_v, k.threshold_shift_max_v}) {
      for (double bow : {-k.bow, k.bow}) {
        for (Volt vdd : {k.vdd_low, k.vdd_high}) {
          VcoInstance chip = d.chip_instance;
          chip.scale *= slow ? 1 - c.chip.spread_slow : 1 + c.chip.spread_fast;
          chip.threshold_shift_v += shift;
          chip.bow += bow;
          CircuitDesign corner = nominal;
          corner.vco.c1 = d.vco.c1 * (slow ? 1 + ctol : 1 - ctol);
          corner.chip_instance = chip;
          corner.vdd = vdd;
          const double r = R1ForTarget(corner, t.target_v.value(), t.target_hz.value(), d.vco.r1.value() / 8.0,
                                       d.vco.r1.value() * 8.0)
                               .value();
          low = std::min(low, r);
          high = std::max(high, r);
        }
      }
    }
  }
  low *= 0.98;
  high *= 1.02;
  t.fixed = Ohm(std::max(Neighbours(low / (1 + rtol), c.rseries).below, c.chip.r1.min));
  const double needed = (high - t.fixed.value() * (1 - rtol)) / (1 - pot.tolerance);
  const auto it = std::find_if(pot.values_ohm.begin(), pot.values_ohm.end(), [&](double v) { return v >= needed; });
  t.pot = Ohm(it != pot.values_ohm.end() ? *it : pot.values_ohm.back());
  t.pot_needed = Ohm(needed);
  return t;
}

bool NeedsReadoutDivider(const Spec& spec) { return spec.pll.supply > spec.adc.vref; }

double ReadoutGain(const DesignContext& c, const CircuitDesign& d) {
  if (!NeedsReadoutDivider(c.spec)) return 1.0;
  const double v_max = OperatingRange(c.chip, c.vco_conditions, c.w, d.vco).v_max;
  const double offset = d.readout == Readout::kPin10 ? c.chip.demodulator.Offset(d.vdd, d.rs).value() : 0.0;
  // VCO_IN reaches VDD out of lock (power-up, overspeed, a lost encoder): divided, it must not
  // drive the output buffer's input (on the ADC's supply) past its rail.
  const double vdd_max = c.spec.SupplyMaxV() - offset;
  return std::min({1.0, 0.97 * AdcSpan(c) / std::max(v_max - offset, 1e-3), c.spec.adc.vref.value() / vdd_max});
}

void CompleteDesign(const DesignContext& c, CircuitDesign& d) {
  d.trim = TrimFor(c, d);
  d.readout = ChooseReadout(c, d);
  // The divider of a continuous design: the post section's R becomes R5 + R6 with the same
  // Thevenin resistance (and so the same time constant). A snapped design keeps its own R5/R6.
  if (!d.filter.post.empty() && !std::isfinite(d.filter.post.front().shunt.value())) {
    const double k = ReadoutGain(c, d);
    PostFilterStage& p = d.filter.post.front();
    if (k < 1.0) {
      const double thevenin = p.r.value();
      p.r = Ohm(thevenin / k);
      p.shunt = Ohm(thevenin / (1.0 - k));
    }
  }
  d.calibration = CalibrateAt(c.spec, d, CalibrationSpeeds(c.spec, ChooseCalibration(c.spec, d).points));
}

}  // namespace tachopll
