#pragma once

#include <optional>

#include "design/circuit_design.hpp"
#include "design/design_context.hpp"
#include "design/vco_range.hpp"

namespace tachopll {

/// R1 and C1 for a VCO whose nominal f(VDD) is `f_top` (R2 open): (R1 + Ron)(C1 + Cp) =
/// α·Soft(VDD − V_t)/f_top, with R1 at 330 kΩ (≥ 100 kΩ for < 1 % linearity, NX Fig. 14) unless
/// C1 leaves its range.
VcoParts VcoFor(const ChipModel& chip, Volt vdd, double f_top);
VcoParts VcoFor(const DesignContext& c, double f_top);

/// The span of nominal f(VDD) over which the VCO holds VCO_IN inside the usable range at every
/// corner: f_emax reaches no higher than the top of the range at the slow corner (and the VCO
/// reaches f_emax + 5 % there), f_emin no lower than its bottom at the fast corner.
struct VcoTopSpan {
  double min_hz{0.0};  ///< the slowest VCO that still reads f_emax
  double max_hz{0.0};  ///< the fastest VCO that still reads f_emin
  bool feasible() const { return min_hz <= max_hz; }
};
VcoTopSpan TopSpan(const ChipModel& chip, const VcoConditions& conditions, const FrequencyWindow& w,
                   Volt vdd);
/// TopSpan(...).feasible(), the same answer for every input, from as few steps of its two
/// bisections as tell their results' order (the feasibility maps ask it of every cell).
bool TopSpanFeasible(const ChipModel& chip, const VcoConditions& conditions, const FrequencyWindow& w, Volt vdd);

/// Whether the chip can read the spec's speed range inside its usable VCO_IN range at every
/// corner, without a trimmer and with one.
struct RangeVerdict {
  bool untrimmed{false};
  bool trimmed{false};
};
RangeVerdict AssessRange(const Spec& spec, const ChipModel& chip, const FrequencyWindow& w);

/// Whether this spec's design trims R1: pll.trim "R1" always, "none" never, "auto" when the
/// fixed parts cannot hold the range but a trimmer can.
bool UsesTrim(const Spec& spec, const RangeVerdict& verdict);

/// The highest readout voltage the ADC may see: min(adc.vref, VDD) (V).
double AdcSpan(const DesignContext& c);

/// The readout: pin 10 when the 4000B follower's worst offset leaves the slowest speed visible
/// at the fast corner; the 74HC buffer always; else VCO_IN through an op-amp buffer.
Readout ChooseReadout(const DesignContext& c, const CircuitDesign& d);

}  // namespace tachopll
