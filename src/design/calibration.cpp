#include "design/calibration.hpp"

#include <algorithm>
#include <cmath>

#include "window/frequency_window.hpp"

namespace tachopll {

double LockedReadoutVoltage(const Spec& spec, const CircuitDesign& d, MetresPerSecond speed) {
  return LockedReadoutVoltage(spec, d, BuildCircuit(spec, d), speed);
}

double LockedReadoutVoltage(const Spec& spec, const CircuitDesign& d, const PllCircuit& c, MetresPerSecond speed) {
  const double f = EncoderFrequency(spec, speed).value();
  double gain = 1.0;
  for (const PostFilterStage& p : d.filter.post) gain *= p.Gain();
  return std::clamp(gain * (c.vco.InputFor(f) - c.demod_offset.value()), 0.0, c.adc_clamp.value());
}

std::vector<double> CalibrationSpeeds(const Spec& spec, int points) {
  const double vmin = spec.motion.min_speed.value(), vmax = spec.motion.max_speed.value();
  if (points <= 2) return {vmin + 0.25 * (vmax - vmin), vmin + 0.75 * (vmax - vmin)};
  std::vector<double> out;
  for (int k = 0; k < points; ++k) out.push_back(vmin + (vmax - vmin) * k / (points - 1));
  return out;
}

Calibration CalibrateAt(const Spec& spec, const CircuitDesign& board, const std::vector<double>& speeds) {
  std::vector<std::pair<double, double>> measured;
  const PllCircuit circuit = BuildCircuit(spec, board);  // once, not per speed
  for (double u : speeds) measured.emplace_back(LockedReadoutVoltage(spec, board, circuit, MetresPerSecond(u)), u);
  std::sort(measured.begin(), measured.end());
  Calibration cal;
  // The contract's line (speed = (V − offset)·k) through the end points of the table.
  const auto& [va, ua] = measured.front();
  const auto& [vb, ub] = measured.back();
  cal.speed_m_s_per_v = (ub - ua) / (vb - va);
  cal.offset_v = va - ua / cal.speed_m_s_per_v;
  if (measured.size() > 2) cal.table = measured;
  return cal;
}

Calibration TwoPointCalibration(const Spec& spec, const CircuitDesign& board) {
  return CalibrateAt(spec, board, CalibrationSpeeds(spec, 2));
}

int CalibrationPointCount(const Calibration& c) {
  return c.table.empty() ? 2 : static_cast<int>(c.table.size());
}

namespace {

double Residual(const Spec& spec, const CircuitDesign& board, const Calibration& cal) {
  double worst = 0.0;
  const double vmin = spec.motion.min_speed.value(), vmax = spec.motion.max_speed.value();
  // The board's circuit once for its 101 speeds: building it per speed was most of the
  // calibration check's time, which every search candidate pays (CompleteDesign).
  const PllCircuit circuit = BuildCircuit(spec, board);
  for (int i = 0; i <= 100; ++i) {
    const double u = vmin + (vmax - vmin) * i / 100.0;
    worst = std::max(worst, std::abs(cal.Speed(LockedReadoutVoltage(spec, board, circuit, MetresPerSecond(u))) - u));
  }
  return worst;
}

}  // namespace

CalibrationCheck CheckCalibration(const Spec& spec, const CircuitDesign& design, int points) {
  CalibrationCheck check;
  check.points = points;
  const std::vector<double> speeds = CalibrationSpeeds(spec, points);
  check.nominal_m_s = Residual(spec, design, CalibrateAt(spec, design, speeds));
  check.worst_m_s = check.nominal_m_s;
  const ChipModel& chip = *design.chip;
  const double bow = chip.linearity(design.vdd.value());
  for (double shift : {chip.threshold_shift_min_v, chip.threshold_shift_max_v}) {
    for (double b : {-bow, bow}) {
      CircuitDesign board = design;
      board.chip_instance.threshold_shift_v += shift;
      board.chip_instance.bow += b;
      check.worst_m_s = std::max(check.worst_m_s, Residual(spec, board, CalibrateAt(spec, board, speeds)));
    }
  }
  return check;
}

CalibrationCheck ChooseCalibration(const Spec& spec, const CircuitDesign& design) {
  CalibrationCheck check;
  for (int points : {2, 3, 5, 9, 17}) {
    check = CheckCalibration(spec, design, points);
    if (check.worst_m_s <= 0.1 * spec.requirements.max_error.value()) break;
  }
  return check;
}

}  // namespace tachopll
