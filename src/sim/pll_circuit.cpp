#include "sim/pll_circuit.hpp"

#include <algorithm>
#include <cmath>

namespace tachopll {

double Calibration::Speed(double v) const {
  if (table.size() < 2) return (v - offset_v) * speed_m_s_per_v;
  size_t i = 1;
  while (i + 1 < table.size() && v > table[i].first) ++i;
  const auto& [v0, u0] = table[i - 1];
  const auto& [v1, u1] = table[i];
  return u0 + (u1 - u0) * (v - v0) / (v1 - v0);
}

VcoCurve VcoCurve::Linear(double f0_hz, double gain_hz_per_v, Volt vdd) {
  VcoCurve c;
  c.linear = true;
  c.f0_hz = f0_hz;
  c.gain_hz_per_v = gain_hz_per_v;
  c.vdd = vdd;
  return c;
}

VcoCurve VcoCurve::Chip(const VcoLaw& law, const VcoParts& parts, Volt vdd, const VcoInstance& inst) {
  VcoCurve c;
  c.vdd = vdd;
  const VcoCoefficients k = law.CoefficientsAt(vdd, inst.threshold_shift_v);
  if (std::isfinite(parts.r1.value())) {
    const double rc = (parts.r1 + k.ron1).value() * (parts.c1 + k.cp1).value();
    c.a_ = inst.scale * k.alpha_per_v / rc;
  }
  c.vt_ = k.threshold.value();
  c.soft_ = k.softness.value();
  if (std::isfinite(parts.r2.value())) {
    c.off_ = inst.scale * k.k2 / ((parts.r2 + k.ron2).value() * (parts.c1 + k.cp2).value());
  }
  c.td2_ = 2.0 * k.td.value();
  c.bow_ = inst.bow;
  const double lo = law.UsableLow(vdd).value(), hi = law.UsableHigh(vdd).value();
  c.vc_ = 0.5 * (lo + hi);
  c.half_span_ = std::max(0.5 * (hi - lo), 1e-3);
  return c;
}

double VcoCurve::FrequencyHz(double v) const {
  const double x = std::clamp(v, 0.0, vdd.value());
  if (linear) return f0_hz + gain_hz_per_v * x;
  const double g = a_ * SoftKnee(x - vt_, soft_) + off_;
  const double f = g / (1.0 + td2_ * g);
  if (bow_ == 0.0) return f;
  const double u = std::clamp((x - vc_) / half_span_, -1.0, 1.0);
  return f * (1.0 + bow_ * (1.0 - u * u));
}

double VcoCurve::GainHzPerV(double v) const {
  if (v < 0.0 || v > vdd.value()) return 0.0;
  if (linear) return gain_hz_per_v;
  const double g = a_ * SoftKnee(v - vt_, soft_) + off_;
  const double q = 1.0 + td2_ * g;
  const double df = a_ * SoftKneeSlope(v - vt_, soft_) / (q * q);
  if (bow_ == 0.0) return df;
  const double raw = (v - vc_) / half_span_;
  const double u = std::clamp(raw, -1.0, 1.0);
  const double dq = std::abs(raw) < 1.0 ? -2.0 * u / half_span_ : 0.0;
  return df * (1.0 + bow_ * (1.0 - u * u)) + (g / q) * bow_ * dq;
}

double VcoCurve::InputFor(double f_hz) const {
  double lo = 0.0, hi = vdd.value();
  if (f_hz <= FrequencyHz(lo)) return lo;
  if (f_hz >= FrequencyHz(hi)) return hi;
  // Newton on f(V) − f_hz inside a shrinking bracket, bisecting wherever the Newton step would
  // leave it (below the knee, where the slope vanishes): ~6 law evaluations instead of
  // bisection's ~44 to the same 1e-12 V. The calibration and the E-series screen invert the law
  // thousands of times per candidate, which made this the designer's hottest function.
  double x = 0.5 * (lo + hi);
  for (int i = 0; i < 100; ++i) {
    const double r = FrequencyHz(x) - f_hz;
    if (r == 0.0) return x;
    (r < 0.0 ? lo : hi) = x;
    if (hi - lo <= 1e-12) return 0.5 * (lo + hi);
    const double slope = GainHzPerV(x);
    double next = slope > 0.0 ? x - r / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-13) return next;
    x = next;
  }
  return x;
}

}  // namespace tachopll
