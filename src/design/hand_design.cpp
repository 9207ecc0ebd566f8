#include "design/hand_design.hpp"

#include <algorithm>
#include <cmath>

#include "chips/eseries.hpp"
#include "chips/passive_library.hpp"
#include "design/calibration.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {
namespace {

double Snap(double x, const std::string& series, double lo, double hi) {
  const ESeries s = ParseESeries(series).value_or(ESeries::kE24);
  return std::clamp(Nearest(x, s), Neighbours(lo, s).above, Neighbours(hi, s).below);
}

// A capacitor of `role`: the nearest value, in the series its dielectric is stocked in there
// (WIMA film: E6; PassiveLibrary::StockSeries).
ESeries CapSeries(const Spec& spec, const char* role, double x) {
  const ESeries wanted = ParseESeries(spec.parts.capacitor_series).value_or(ESeries::kE12);
  return PassiveLibrary::Builtin().StockSeries(role, Nearest(x, wanted), spec.parts.smd, spec.SupplyMaxV(), wanted);
}
double SnapCap(const Spec& spec, const char* role, double x, double lo, double hi) {
  return Snap(x, ToString(CapSeries(spec, role, x)), lo, hi);
}

// Step 1: R1 at 220 kΩ, C1 from the law so that the top of the usable input range gives
// f_emax·(1 + margin); both snapped.
VcoParts HandVco(const Spec& spec, const ChipModel& chip, const FrequencyWindow& w, double margin) {
  const Volt vdd = spec.pll.supply;
  const VcoCoefficients k = chip.vco.CoefficientsAt(vdd);
  const double f_top = w.f_emax.value() * (1.0 + margin);
  // (R1 + Ron)(C1 + Cp) that puts f_top at the usable range's top, ignoring the tiny delay term.
  const double drive = k.alpha_per_v * SoftKnee(chip.UsableHigh(vdd).value() - k.threshold.value(), k.softness.value());
  const double rc = std::max(drive, 1e-9) / f_top;
  const double c1_min = chip.C1Min(vdd).value();
  const double c1 = SnapCap(spec, "timing", std::clamp(rc / (220e3 + k.ron1.value()) - k.cp1.value(), c1_min, chip.c1.max),
                            c1_min, chip.c1.max);
  VcoParts p;
  p.c1 = Farad(c1);
  p.r1 = Ohm(Snap(rc / (c1 + k.cp1.value()) - k.ron1.value(), spec.parts.resistor_series, chip.r1.min,
                  chip.r1.max));
  return p;
}

// Step 2, PC1: R3 = 100 kΩ, the cutoff at the window's geometric centre (paper, eqs. 9–10).
void HandRc(const Spec& spec, const FrequencyWindow& w, LoopFilterParts& f) {
  const double fc = std::sqrt(w.f_vmax.value() * w.f_emin.value());
  const double tau = 1.0 / (2 * kPi * fc);
  const double c2 = SnapCap(spec, "loop", tau / 100e3, 1e-9, 100e-6);
  f.r3 = Ohm(Snap(tau / c2, spec.parts.resistor_series, 1e3, 10e6));
  f.c2 = Farad(c2);
}

// Step 2, PC2 lag-lead (ON Fig. 3 B, PH97): ω_n = 2π·f_r/10, ζ = 0.707.
void HandLagLead(const Spec& spec, const CircuitDesign& d, const FrequencyWindow& w, LoopFilterParts& f) {
  const double kd = d.chip->Comparator(d.comparator).GainVoltsPerRad(d.vdd);
  const VcoCurve vco = d.Vco();
  const MetresPerSecond mid = 0.5 * (spec.motion.min_speed + spec.motion.max_speed);
  const double kv = 2 * kPi * vco.GainHzPerV(vco.InputFor(EncoderFrequency(spec, mid).value()));
  // ON's rule takes f_r at the reference; a tachometer's input sweeps the speed range, and
  // f_r = f_emin makes the loop too slow to stay locked through the motor's accelerations,
  // so f_r is the encoder frequency at the geometric-mean speed.
  const double f_r = std::sqrt(w.f_emin.value() * w.f_emax.value());
  const double wn = 2 * kPi * f_r / 10.0;
  const double zeta = 0.707;
  const double sum = kd * kv / (wn * wn);
  const double tau2 = std::max((2 * zeta * wn * sum - 1.0) / (kd * kv), 0.01 * sum);
  // R3 + R4 ≤ 100 kΩ: the PC2 3-state leakage (datasheet maximum) then drops < 0.2 V on them.
  // C2 at or above sum/100 kΩ, in the stock series of the value it lands on (100 nF C0G steps
  // to 120 nF in E12, which is PET film, so on to E6's 150 nF).
  const double c2_up = PassiveLibrary::Builtin().SnapCapacitor(
      "loop", sum / 100e3, true, 1e-9, 100e-6, spec.parts.smd, spec.SupplyMaxV(),
      ParseESeries(spec.parts.capacitor_series).value_or(ESeries::kE12));
  const double r4 = Snap(tau2 / c2_up, spec.parts.resistor_series, 100.0, 10e6);
  f.r3 = Ohm(Snap(std::max(sum / c2_up - r4, 1e3), spec.parts.resistor_series, 1e3, 10e6));
  f.r4 = Ohm(r4);
  f.c2 = Farad(c2_up);
  // PC2 into R4 puts the comparator's pulses straight onto VCO_IN (R4/(R3 + R4) of the swing):
  // a buffered RC after the readout, at the centre of the window, takes them out.
  const double fc = std::sqrt(w.f_vmax.value() * w.f_emin.value());
  const double c3 = SnapCap(spec, "post", 1.0 / (2 * kPi * fc * 100e3), 1e-9, 100e-6);
  f.post.push_back({Ohm(Snap(1.0 / (2 * kPi * fc * c3), spec.parts.resistor_series, 1e3, 10e6)), Farad(c3)});
}

}  // namespace

CircuitDesign HandDesign(const Spec& spec, const ChipModel& chip, PhaseComparator comparator,
                         LoopFilterKind filter, double margin) {
  CircuitDesign d;
  d.chip = &chip;
  d.comparator = comparator;
  d.vdd = spec.pll.supply;
  d.method = "datasheet procedure";
  const FrequencyWindow w = ComputeFrequencyWindow(spec);
  d.vco = HandVco(spec, chip, w, margin);
  d.filter.kind = filter;
  if (filter == LoopFilterKind::kRc) {
    HandRc(spec, w, d.filter);
  } else {
    HandLagLead(spec, d, w, d.filter);
  }
  // Step 3: the 4000B source follower sits 1.5–2.2 V below VCO_IN: if that hides the slowest
  // speed, read VCO_IN through a buffer instead.
  const double v_low = d.Vco().InputFor(w.f_emin.value());
  const double offset = chip.demodulator.Offset(d.vdd, d.rs).value();
  d.readout = v_low > offset + 0.3 ? Readout::kPin10 : Readout::kBufferedPin9;
  // Step 4.
  d.calibration = TwoPointCalibration(spec, d);
  return d;
}

}  // namespace tachopll
