#include "sim/pll_circuit.hpp"

#include <algorithm>

namespace tachopll {

VcoCurve VcoCurve::Linear(double f0_hz, double gain_hz_per_v, Volt vdd) {
  VcoCurve c;
  c.linear = true;
  c.f0_hz = f0_hz;
  c.gain_hz_per_v = gain_hz_per_v;
  c.vdd = vdd;
  return c;
}

VcoCurve VcoCurve::Chip(const VcoLaw& law, const VcoParts& parts, Volt vdd) {
  VcoCurve c;
  c.law = &law;
  c.parts = parts;
  c.vdd = vdd;
  return c;
}

double VcoCurve::FrequencyHz(double v) const {
  const double x = std::clamp(v, 0.0, vdd.value());
  if (linear) return f0_hz + gain_hz_per_v * x;
  return law->Frequency(Volt(x), parts, vdd).value();
}

double VcoCurve::GainHzPerV(double v) const {
  if (v < 0.0 || v > vdd.value()) return 0.0;
  if (linear) return gain_hz_per_v;
  return law->Gain(Volt(v), parts, vdd).value();
}

double VcoCurve::InputFor(double f_hz) const {
  double lo = 0.0, hi = vdd.value();
  if (f_hz <= FrequencyHz(lo)) return lo;
  if (f_hz >= FrequencyHz(hi)) return hi;
  for (int i = 0; i < 80 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (FrequencyHz(mid) < f_hz ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace tachopll
