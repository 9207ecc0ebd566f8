#pragma once

#include <vector>

#include "sim/encoder.hpp"
#include "sim/pll_circuit.hpp"
#include "test_support.hpp"

namespace tachopll::test {

/// The known-answer circuit of issue #4, measured with ngspice at a converged step: 38 holes,
/// Ø 0.185 m, linear VCO 4.904 Hz + 16.346 Hz/V on 5 V, PC1, R3 100 kΩ, C2 795.8 nF (f_c 2 Hz).
inline PllCircuit KnownAnswerCircuit(double sample_rate_hz = 1000.0) {
  PllCircuit c;
  c.vdd = Volt(5.0);
  c.vco = VcoCurve::Linear(4.904, 16.346, c.vdd);
  c.comparator = PhaseComparator::kPc1;
  c.filter.kind = LoopFilterKind::kRc;
  c.filter.r3 = Ohm(100e3);
  c.filter.c2 = Farad(795.8e-9);
  c.adc = {24, Volt(5.0), Hertz(sample_rate_hz)};
  const double cycles_per_metre = 38 / (kPi * 0.185);
  c.calibration.speed_m_s_per_v = 16.346 / cycles_per_metre;
  c.calibration.offset_v = -4.904 / 16.346;
  return c;
}

/// KnownAnswerCircuit with PC2 and a lag-lead filter (R3 68 kΩ, R4 27 kΩ, C2 2.7 µF).
inline PllCircuit KnownAnswerPc2Circuit() {
  PllCircuit c = KnownAnswerCircuit();
  c.comparator = PhaseComparator::kPc2;
  c.filter.kind = LoopFilterKind::kLagLead;
  c.filter.r3 = Ohm(68e3);
  c.filter.r4 = Ohm(27e3);
  c.filter.c2 = Farad(2.7e-6);
  return c;
}

/// A square wave at `f_hz` with high fraction `duty`: cycles k in [first, last), each rising at
/// k/f and falling at (k + duty)/f.
inline std::vector<EncoderEdge> SquareWave(double f_hz, double duty, int first, int last) {
  std::vector<EncoderEdge> edges;
  for (int k = first; k < last; ++k) {
    edges.push_back({k / f_hz, true});
    edges.push_back({(k + duty) / f_hz, false});
  }
  return edges;
}

/// A centred moving average over `width` samples (a cycle average of the comparator ripple).
inline std::vector<double> MovingAverage(const std::vector<double>& x, int width) {
  std::vector<double> out(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    double s = 0;
    int n = 0;
    for (int k = -width / 2; k <= width / 2; ++k) {
      const long j = static_cast<long>(i) + k;
      if (j >= 0 && j < static_cast<long>(x.size())) {
        s += x[static_cast<size_t>(j)];
        ++n;
      }
    }
    out[i] = s / n;
  }
  return out;
}

}  // namespace tachopll::test
