#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "chips/chip_model.hpp"
#include "design/circuit_design.hpp"
#include "spec/spec.hpp"

namespace tachopll {

/// One part of one build: its value off nominal (tolerance) and its temperature coefficient.
struct PartDraw {
  double factor{1.0};        ///< value / nominal at the calibration temperature
  double tempco_per_c{0.0};  ///< relative change per °C
};

/// How one build of a design differs from its nominal, and where it runs: the one definition of
/// a Monte Carlo build and of a temperature corner.
struct BuildVariation {
  std::map<std::string, PartDraw> parts;  ///< by reference designator; absent: nominal
  double chip_spread{1.0};        ///< the chip's VCO frequency factor at the calibration temperature
  double chip_tempco_per_c{0.0};  ///< the chip's VCO drift
  double threshold_shift_v{0.0};  ///< the knee's offset from its nominal
  double bow{0.0};                ///< the VCO curve's bow (VcoInstance::bow)
  double supply{1.0};             ///< VDD / nominal
  double temperature_c{25.0};     ///< where the board runs
  double leakage_fraction{0.0};   ///< PC2 3-state leakage / its maximum at temperature_c, −1 … 1
  double c2_insulation_fraction{0.0};  ///< C2's insulation leakage / its datasheet maximum, 0 … 1
};

/// The board as built and brought up at the calibration temperature: parts at their tolerance,
/// the chip instance, the supply; with a trimmer, RV1 set as the bring-up procedure sets it
/// (VCO_IN = trim.target_v at trim.target_hz), within the trimmer's range. Not yet calibrated.
CircuitDesign AtCalibration(const CircuitDesign& design, const BuildVariation& v);

/// The effective R1 (fixed part + trimmer setting) in [lo, hi] at which `board`'s VCO runs at
/// `target_hz` with VCO_IN = `target_v`, by bisection (f falls as R1 rises); clamped to the end
/// of [lo, hi] when the target lies outside it (a trimmer that cannot reach it stays at its end).
Ohm R1ForTarget(const CircuitDesign& board, double target_v, double target_hz, double lo, double hi);

/// The same board at `v.temperature_c`: every part and the chip's VCO moved by its tempco from the
/// calibration temperature `calibration_c`. The calibration is the board's own (taken at
/// calibration_c).
CircuitDesign AtTemperature(const CircuitDesign& calibrated, const BuildVariation& v,
                            double calibration_c);

/// The nominal board at the hot or cold end of the spec's temperature range, the chip drifting
/// at the datasheet's extreme coefficient (the sign that moves f the most there): the validation's
/// temperature corners.
BuildVariation TemperatureCorner(const Spec& spec, const ChipModel& chip, bool hot);

}  // namespace tachopll
