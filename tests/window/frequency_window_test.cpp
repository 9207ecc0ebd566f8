#include "window/frequency_window.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "test_support.hpp"

namespace tachopll {

TEST_CASE("Encoder frequency f_e = n·g·u/(π·d), by hand for the Pioneer 2-DX") {
  const Spec s = test::PaperPioneerSpec();
  // 38·1·0.1/(π·0.185) = 3.8/0.581195 = 6.5382 Hz; at 1.6 m/s: 104.61 Hz (velocity.md §6).
  CHECK(EncoderFrequency(s, MetresPerSecond(0.1)).value() == Approx(6.5382).epsilon(1e-4));
  CHECK(EncoderFrequency(s, MetresPerSecond(1.0)).value() == Approx(65.382).epsilon(1e-4));
  CHECK(EncoderFrequency(s, MetresPerSecond(1.6)).value() == Approx(104.61).epsilon(1e-4));
}

TEST_CASE("Gear ratio g multiplies the encoder frequency") {
  Spec s = test::PaperPioneerSpec();
  s.encoder.turns_per_wheel_turn = 30.0;
  s.encoder.holes = 12;
  // 12·30·1/(π·0.185) = 360/0.581195 = 619.41 Hz per m/s.
  CHECK(EncoderFrequency(s, MetresPerSecond(1.0)).value() == Approx(619.41).epsilon(1e-4));
}

TEST_CASE("Second-order -3 dB bandwidth, by hand") {
  // ζ = 1/√2: 1 − 2ζ² = 0, so f_3dB = f_n exactly (Butterworth).
  CHECK(SecondOrderBandwidth(Hertz(1.0), 1.0 / std::sqrt(2.0)).value() == Approx(1.0));
  // ζ = 0.7: a = 1 − 0.98 = 0.02; √(0.02 + √(0.0004 + 1)) = √1.0202 = 1.01005.
  CHECK(SecondOrderBandwidth(Hertz(1.0), 0.7).value() == Approx(1.01005).epsilon(1e-5));
  // ζ = 1 (critically damped): a = −1; √(−1 + √2) = 0.64359 (the b²/(s+b)² figure of
  // velocity.md §3.5).
  CHECK(SecondOrderBandwidth(Hertz(2.0), 1.0).value() == Approx(2 * 0.643594).epsilon(1e-5));
}

TEST_CASE("The Pioneer window: f_vmax 1.01 Hz < f_c < f_emin 6.54 Hz") {
  const FrequencyWindow w = ComputeFrequencyWindow(test::PaperPioneerSpec());
  CHECK(w.f_emin.value() == Approx(6.5382).epsilon(1e-4));
  CHECK(w.f_emax.value() == Approx(104.61).epsilon(1e-4));
  CHECK(w.f_vmax.value() == Approx(1.01005).epsilon(1e-5));
  CHECK_FALSE(w.f_vmax_overridden);
  CHECK(w.ripple_pc1_min.value() == Approx(2 * 6.5382).epsilon(1e-4));
  CHECK(w.ripple_pc2_min.value() == Approx(6.5382).epsilon(1e-4));
  CHECK(w.f_c_min == w.f_vmax);
  CHECK(w.f_c_max == w.f_emin);
  // log10(6.5382/1.01005) = log10(6.4731) = 0.81111 decades.
  CHECK(w.width_decades == Approx(0.81111).epsilon(1e-4));
  // Deceleration 0.6 m/s² binds: 65.382 Hz per m/s · 0.6 = 39.229 Hz/s.
  CHECK(w.decel_binds);
  CHECK(w.max_df_dt.value() == Approx(39.229).epsilon(1e-4));
  CHECK_FALSE(w.empty());
}

TEST_CASE("motion.bandwidth_hz overrides f_vmax") {
  Spec s = test::PaperPioneerSpec();
  s.motion.bandwidth = Hertz(0.5);
  const FrequencyWindow w = ComputeFrequencyWindow(s);
  CHECK(w.f_vmax_overridden);
  CHECK(w.f_vmax.value() == 0.5);
}

}  // namespace tachopll

namespace tachopll {

TEST_CASE("A 2x or 4x front end multiplies SIG, the window and PC2's sample rate, the ripple stays at the disc's") {
  Spec s;
  s.wheel.diameter = Metre(0.185);
  s.encoder.holes = 38;
  s.motion.max_speed = MetresPerSecond(1.6);
  s.motion.min_speed = MetresPerSecond(0.1);
  s.motor.natural_frequency = Hertz(1.0);
  s.motor.damping_ratio = 0.7;
  const FrequencyWindow one = ComputeFrequencyWindow(s);
  // 38 · 0.1/(π · 0.185) = 6.5386 Hz at the lowest speed.
  CHECK(one.f_emin.value() == Approx(6.5386).epsilon(1e-4));
  s.pll.front_end = FrontEnd::k2x;
  const FrequencyWindow two = ComputeFrequencyWindow(s);
  CHECK(two.f_emin.value() == Approx(2 * one.f_emin.value()));
  CHECK(two.f_emax.value() == Approx(2 * one.f_emax.value()));
  CHECK(two.f_c_max.value() == Approx(2 * one.f_c_max.value()));
  CHECK(two.ripple_pc2_min.value() == Approx(one.f_emin.value()));
  s.pll.front_end = FrontEnd::k4x;
  CHECK(ComputeFrequencyWindow(s).f_emin.value() == Approx(4 * one.f_emin.value()));
  CHECK(DiscFrequency(s, MetresPerSecond(0.1)).value() == Approx(one.f_emin.value()));
}

}  // namespace tachopll
