#pragma once

#include <string>
#include <vector>

#include "chips/chip_model.hpp"
#include "sim/pll_circuit.hpp"
#include "spec/spec.hpp"

namespace tachopll {

/// How the ADC reads the control voltage.
enum class Readout {
  kPin10,         ///< the chip's demodulator output (pin 10) with its load RS
  kBufferedPin9,  ///< a unity-gain CMOS op-amp on VCO_IN (pin 9): no offset, no load rule
};

/// One part of the bill of materials, in SI units.
struct Component {
  std::string ref;      ///< "R1", "C2", ...
  double value{0.0};    ///< Ω or F
  double ideal{0.0};    ///< the continuous optimum before snapping (0 when not optimised)
  std::string unit;     ///< "ohm" or "F"
  std::string series;   ///< "E24", ...
  double tolerance{0.0};
  std::string role;     ///< the constraint it serves
};

/// A designed front-end: the chip, its parts and the calibration.
struct CircuitDesign {
  const ChipModel* chip{nullptr};
  std::string comparator{"PC2"};  ///< "PC1" or "PC2"
  LoopFilterParts filter;
  VcoParts vco;
  Readout readout{Readout::kBufferedPin9};
  Ohm rs{100e3};                  ///< pin-10 load (used with kPin10)
  Volt vdd{5.0};
  Calibration calibration;
  std::string method;             ///< how it was obtained ("datasheet procedure", "optimised")

  /// R1 R2 C1 R3 (R4) C2 (R5 C3) (RS), with roles.
  std::vector<Component> Components(const Spec& spec) const;
};

/// The simulator's view of a design for a spec (ADC, supply, comparator model, offsets).
PllCircuit BuildCircuit(const Spec& spec, const CircuitDesign& design);

/// Two-point calibration as done on the bench: run the wheel at two steady speeds (¼ and ¾ of
/// the range), read the ADC-side voltage of the locked loop, fit speed = (V − offset)·k.
/// Here the readings come from the chip model (VCO law, demodulator offset).
Calibration TwoPointCalibration(const Spec& spec, const CircuitDesign& design);

/// The locked ADC-side voltage at a steady speed (the static transfer of the front-end).
double LockedReadoutVoltage(const Spec& spec, const CircuitDesign& design, MetresPerSecond speed);

}  // namespace tachopll
