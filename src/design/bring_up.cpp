#include "design/bring_up.hpp"

#include <algorithm>

#include "design/calibration.hpp"
#include "design/monte_carlo.hpp"
#include "design/variation.hpp"
#include "design/vco_range.hpp"

namespace tachopll {

BringUpBands ComputeBringUpBands(const Spec& s, const CircuitDesign& d, const FrequencyWindow& window, int builds,
                                 std::uint64_t seed) {
  BringUpBands b;
  b.builds = builds;
  b.f_min_hz = window.f_emin.value();
  b.f_max_hz = window.f_emax.value();
  auto reading = [&](const CircuitDesign& board, BringUpFigure& vin_lo, BringUpFigure& vin_hi, BringUpFigure& adc_lo,
                     BringUpFigure& adc_hi, bool nominal) {
    const VcoCurve vco = board.Vco();
    const double v[4] = {vco.InputFor(b.f_min_hz), vco.InputFor(b.f_max_hz),
                         LockedReadoutVoltage(s, board, s.motion.min_speed),
                         LockedReadoutVoltage(s, board, s.motion.max_speed)};
    BringUpFigure* f[4] = {&vin_lo, &vin_hi, &adc_lo, &adc_hi};
    for (int k = 0; k < 4; ++k) {
      if (nominal) {
        f[k]->nominal = f[k]->lo = f[k]->hi = v[k];
      } else {
        f[k]->lo = std::min(f[k]->lo, v[k]);
        f[k]->hi = std::max(f[k]->hi, v[k]);
      }
    }
  };
  reading(d, b.vco_in_min, b.vco_in_max, b.adc_min, b.adc_max, true);
  // A technician sets RV1 to within the trim's tolerance (the procedure's ± mV at target_v, a
  // frequency error of trim_residual): each build is read at both ends of it, so that the band
  // at the trimmed frequency is that tolerance, not the model's exact setting.
  const double residual = d.trim.present() ? ConditionsFor(s, *d.chip, true).trim_residual : 0.0;
  for (int i = 0; i < builds; ++i) {
    BuildVariation v = DrawBuild(s, d, seed, i);
    // On the bench: the board at the calibration temperature, trimmed as the procedure trims it.
    v.temperature_c = s.environment.calibration_c;
    const CircuitDesign board = AtCalibration(d, v);
    for (const double set : {1.0 - residual, 1.0 + residual}) {
      CircuitDesign t = board;
      t.vco.r1 = board.vco.r1 * set;
      reading(t, b.vco_in_min, b.vco_in_max, b.adc_min, b.adc_max, false);
    }
  }
  return b;
}

}  // namespace tachopll
