#include "design/circuit_design.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "chips/eseries.hpp"
#include "chips/passive_library.hpp"
#include "units/engineering_notation.hpp"

namespace tachopll {

namespace {

// The series a capacitor's value was snapped to: the spec's, or its dielectric's stock series
// where that is coarser (PassiveLibrary::StockSeries).
std::string CapSeries(const Spec& spec, const char* role, double farad) {
  const ESeries wanted = ParseESeries(spec.parts.capacitor_series).value_or(ESeries::kE12);
  const ESeries stock = PassiveLibrary::Builtin().StockSeries(role, farad, spec.parts.smd, spec.SupplyMaxV(), wanted);
  // A design read back from a file may hold a film value between the stock steps.
  if (stock != wanted && !InSeries(farad, stock)) {
    return fmt::format("{} (on request)", ToString(wanted));
  }
  return ToString(stock);
}

}  // namespace

std::vector<Component> CircuitDesign::Components(const Spec& spec) const {
  const std::string rser = spec.parts.resistor_series;
  const double rtol = spec.parts.resistor_tolerance, ctol = spec.parts.capacitor_tolerance;
  std::vector<Component> c;
  if (trim.present()) {
    c.push_back({"R1", trim.fixed.value(), 0, "ohm", rser, rtol,
                 "VCO gain, fixed part (pin 11): RV1 in series completes R1"});
    // No continuous optimum for a trimmer: the next value sold above the travel the spread needs.
    c.push_back({"RV1", trim.pot.value(), 0, "ohm", "trimmer", 0.1,
                 // A design read back from design.json does not carry the travel its spread needs.
                 fmt::format("VCO gain trimmer{}: with {:.5g} Hz on pin 14, set VCO_IN to {:.3f} V (removes the "
                             "chip's spread)",
                             trim.pot_needed.value() > 0
                                 ? fmt::format(" (needs {} of travel)", FormatSi(trim.pot_needed.value(), "\xCE\xA9"))
                                 : "",
                             trim.target_hz.value(), trim.target_v.value())});
  } else {
    c.push_back({"R1", vco.r1.value(), 0, "ohm", rser, rtol,
                 "VCO gain: sets the VCO_IN-controlled charging current (pin 11)"});
  }
  if (std::isfinite(vco.r2.value())) {
    c.push_back({"R2", vco.r2.value(), 0, "ohm", rser, rtol,
                 "VCO offset: the frequency at VCO_IN = 0 (pin 12)"});
  }
  c.push_back({"C1", vco.c1.value(), 0, "F", CapSeries(spec, "timing", vco.c1.value()), ctol,
               "VCO timing capacitor (pins 6-7): with R1 maps the speed range onto VCO_IN"});
  c.push_back({"R3", filter.r3.value(), 0, "ohm", rser, rtol,
               "loop filter series resistor: with C2 sets the loop bandwidth"});
  if (filter.kind == LoopFilterKind::kLagLead) {
    c.push_back({"R4", filter.r4.value(), 0, "ohm", rser, rtol,
                 "loop filter zero (R4 + C2): sets the loop damping"});
  }
  c.push_back({"C2", filter.c2.value(), 0, "F", CapSeries(spec, "loop", filter.c2.value()), ctol,
               "loop filter capacitor: holds VCO_IN, attenuates the comparator ripple"});
  for (size_t i = 0; i < filter.post.size(); ++i) {
    const PostFilterStage& p = filter.post[i];
    c.push_back({fmt::format("R{}", 5 + 2 * i), p.r.value(), 0, "ohm", rser, rtol,
                 "post-filter resistor (outside the loop): more ripple attenuation"});
    if (std::isfinite(p.shunt.value())) {
      c.push_back({fmt::format("R{}", 6 + 2 * i), p.shunt.value(), 0, "ohm", rser, rtol,
                   fmt::format("readout divider to ground: scales VCO_IN by {:.3f} into the ADC's range",
                               p.Gain())});
    }
    c.push_back({fmt::format("C{}", 3 + i), p.c.value(), 0, "F", CapSeries(spec, "post", p.c.value()), ctol,
                 "post-filter capacitor"});
  }
  if (readout == Readout::kPin10) {
    c.push_back({"RS", rs.value(), 0, "ohm", rser, rtol,
                 "demodulator (pin 10) load to VSS, as the datasheet requires"});
  }
  return c;
}

bool CircuitDesign::SameParts(const CircuitDesign& other, const Spec& spec) const {
  const std::vector<Component> a = Components(spec), b = other.Components(spec);
  if (a.size() != b.size() || comparator != other.comparator) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].ref != b[i].ref || a[i].value != b[i].value) return false;
  }
  return true;
}

VcoCurve CircuitDesign::Vco() const { return VcoCurve::Chip(chip->vco, vco, vdd, chip_instance); }

PllCircuit BuildCircuit(const Spec& spec, const CircuitDesign& d) {
  PllCircuit c;
  c.vdd = d.vdd;
  c.vco = d.Vco();
  c.comparator = d.comparator;
  c.filter = d.filter;
  c.filter.drive_resistance = d.chip->OutputResistance(d.vdd);
  // The datasheets give only a maximum 3-state leakage; the nominal run takes none and the
  // tolerance analysis draws it up to that maximum, either sign.
  c.pc2_leakage = Ampere(0.0);
  c.demod_offset = d.readout == Readout::kPin10 ? d.chip->demodulator.Offset(d.vdd, d.rs) : Volt(0.0);
  c.adc = {spec.adc.bits, spec.adc.vref, spec.adc.sample_rate};
  // The readout's last op-amp runs from the ADC's supply (taken as its reference): the ADC input
  // can reach neither above it nor above VDD.
  c.adc_clamp = std::min(spec.adc.vref, d.vdd);
  c.calibration = d.calibration;
  return c;
}

}  // namespace tachopll
