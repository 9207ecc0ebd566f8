#pragma once

#include <limits>
#include <optional>
#include <string>

#include "chips/table_1d.hpp"
#include "units/quantity.hpp"

namespace tachopll {

/// The VCO timing parts. An open resistor is Ohm(infinity).
struct VcoParts {
  Ohm r1{std::numeric_limits<double>::infinity()};  ///< R1, pin 11: sets the VCO_IN-controlled current.
  Ohm r2{std::numeric_limits<double>::infinity()};  ///< R2, pin 12: sets the offset current.
  Farad c1{0.0};                                     ///< C1, pins 6–7: timing capacitor.
};

/// How the R1 current depends on VCO_IN.
enum class VcoLawKind {
  k4000B,  ///< proportional to VCO_IN/VDD (CD4046B/HEF4046B: f0 = f_max/2 at VDD/2, R2 open).
  k74HC,   ///< proportional to VCO_IN − v0, independent of VCC (74HC4046A Figs 16–21).
};

/// The fitted coefficients of the law at one supply (interpolated between the fitted supplies).
struct VcoCoefficients {
  double alpha_per_v{0.0};  ///< slope of the R1 term: 2·k1/VDD (4000B) or a (74HC), 1/V.
  double beta{0.0};         ///< offset of the R1 term: 0 (4000B) or a·v0 (74HC).
  Ohm ron1{0.0};            ///< on-resistance in series with R1.
  Farad cp1{0.0};           ///< parasitic capacitance added to C1 in the R1 term.
  double k2{0.0};           ///< f_min·(R2 + Ron2)·(C1 + Cp2) with R1 open.
  Ohm ron2{0.0};
  Farad cp2{0.0};
  Second td{0.0};           ///< delay per half period (comparator + flip-flop).
};

/// The VCO law of a 4046-family chip, with its coefficients from datasheets/*.json:
///   f_lin(V) = max(α·V − β, 0)/((R1 + Ron1)(C1 + Cp1)) + k2/((R2 + Ron2)(C1 + Cp2))
///   f(V)     = f_lin/(1 + 2·td·f_lin)
/// VCO_IN is clamped to [0, VDD] (the input cannot leave the rails: the VCO saturates there).
class VcoLaw {
 public:
  VcoLaw() = default;
  VcoLaw(VcoLawKind kind, Table1D k1_or_a, Table1D zero_v, Table1D ron1, Table1D cp1, Table1D k2,
         Table1D ron2, Table1D cp2, Table1D td);

  VcoLawKind kind() const { return kind_; }

  /// The coefficients at supply `vdd` (linear interpolation between the fitted supplies).
  VcoCoefficients CoefficientsAt(Volt vdd) const;

  /// The VCO frequency f(V) in Hz for control voltage `vco_in` (V), parts and supply `vdd` (V).
  Hertz Frequency(Volt vco_in, const VcoParts& parts, Volt vdd) const;

  /// The local gain df/dV in Hz/V (central difference of Frequency, 1 mV step).
  HertzPerVolt Gain(Volt vco_in, const VcoParts& parts, Volt vdd) const;

  /// The control voltage that gives `f`, or nullopt when f is outside f(0)…f(VDD).
  std::optional<Volt> InputFor(Hertz f, const VcoParts& parts, Volt vdd) const;

 private:
  VcoLawKind kind_{VcoLawKind::k4000B};
  Table1D k1_or_a_, zero_v_, ron1_, cp1_, k2_, ron2_, cp2_, td_;
};

}  // namespace tachopll
