#include "chips/vco_law.hpp"

#include <fmt/format.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>
#include <limits>

#include "chips/chip_library.hpp"
#include "sim/pll_circuit.hpp"

namespace tachopll {
namespace {

const ChipModel& Cd4046b() { return *ChipLibrary::Builtin().Find("CD4046B"); }
const ChipModel& Hc4046a() { return *ChipLibrary::Builtin().Find("74HC4046A"); }

struct FitErrors {
  double gain_max = 0.0, offset_max = 0.0, gain_rms = 0.0, offset_rms = 0.0;
  int gain_points = 0, offset_points = 0;
};

FitErrors Errors(const ChipModel& chip) {
  FitErrors e;
  double g2 = 0.0, o2 = 0.0;
  for (const DigitisedCurve& c : chip.digitised) {
    for (const auto& [x, f] : c.points) {
      if (!chip.InFitDomain(c, x)) continue;
      const auto [parts, vin] = chip.PointConditions(c, x);
      const double err = chip.vco.Frequency(vin, parts, c.supply).value() / f - 1.0;
      if (std::isfinite(parts.r1.value())) {
        e.gain_max = std::max(e.gain_max, std::abs(err));
        g2 += err * err;
        ++e.gain_points;
      } else {
        e.offset_max = std::max(e.offset_max, std::abs(err));
        o2 += err * err;
        ++e.offset_points;
      }
    }
  }
  e.gain_rms = std::sqrt(g2 / e.gain_points);
  e.offset_rms = std::sqrt(o2 / e.offset_points);
  return e;
}

}  // namespace

TEST_CASE("The VCO law matches the digitised datasheet curves within the stated bounds") {
  for (const ChipModel* chip : {&Cd4046b(), &Hc4046a()}) {
    const FitErrors e = Errors(*chip);
    std::cout << fmt::format(
        "{} VCO law vs digitised curves: gain (R1) {} points max {:.1f} % RMS {:.1f} % "
        "(bound {:.0f} %); offset (R2) {} points max {:.1f} % RMS {:.1f} % (bound {:.0f} %)\n",
        chip->part, e.gain_points, 100 * e.gain_max, 100 * e.gain_rms,
        100 * chip->fit_stated_bound, e.offset_points, 100 * e.offset_max, 100 * e.offset_rms,
        100 * chip->fit_offset_stated_bound);
    INFO(chip->part);
    CHECK(e.gain_points >= 20);
    CHECK(e.offset_points >= 20);
    CHECK(e.gain_max <= chip->fit_stated_bound);
    CHECK(e.offset_max <= chip->fit_offset_stated_bound);
    // The recorded figures are the measured ones (a stale fit block fails here).
    CHECK(e.gain_max == Approx(chip->fit_max_rel_error).margin(5e-4));
    CHECK(e.offset_max == Approx(chip->fit_offset_max_rel_error).margin(5e-4));
  }
  // The 4000B figures are consistent to ~10 %, within ON's own ±20 % part-to-part spread.
  CHECK(Cd4046b().fit_stated_bound <= 0.12);
}

TEST_CASE("CD4046B: the onsemi closed form at its conditions (5 V), and its missing VDD term") {
  // ON Fig. 2: f_max = 1/(R1·(C1 + 32 pF)) + f_min at VCO_IN = VDD; R2 open gives f_min = 0.
  // The fact sheet (cd4046.md §1.2) finds it matches NX Fig. 7 at 5 V, while at 10 V and 15 V the
  // real f0 is ≈1.8× and ≈2.5× higher. R1 = 100 k, C1 = 1 nF: 1/(1e5·1.032e-9) = 9.690 kHz.
  const ChipModel& chip = Cd4046b();
  VcoParts p;
  p.r1 = Ohm(100e3);
  p.c1 = Farad(1e-9);
  const double on_formula = 1.0 / (100e3 * (1e-9 + 32e-12));
  const double at5 = chip.vco.Frequency(Volt(5.0), p, Volt(5.0)).value();
  CHECK(at5 / on_formula == Approx(1.0).margin(0.15));
  const double at10 = chip.vco.Frequency(Volt(10.0), p, Volt(10.0)).value();
  const double at15 = chip.vco.Frequency(Volt(15.0), p, Volt(15.0)).value();
  CHECK(at10 / on_formula == Approx(1.8).margin(0.2));
  CHECK(at15 / on_formula == Approx(2.5).margin(0.3));
  // "may be in error by as much as a factor of 4" (ON): the law stays within that everywhere.
  for (double v : {5.0, 10.0, 15.0}) {
    for (double r : {10e3, 100e3, 1e6}) {
      for (double c : {100e-12, 1e-9, 100e-9}) {
        VcoParts q;
        q.r1 = Ohm(r);
        q.c1 = Farad(c);
        const double ratio = chip.vco.Frequency(Volt(v), q, Volt(v)).value() *
                             (r * (c + 32e-12));
        CHECK(ratio > 0.25);
        CHECK(ratio < 4.0);
      }
    }
  }
}

TEST_CASE("CD4046B: TI SCHA002A's FM demodulator example") {
  // AN §4.1: R1 = 100 k, C1 = 500 pF, VDD = 5 V give f0 = 10 kHz, and the measured demodulation
  // gain is 250 mV/kHz = VDD/(2·f0), i.e. a VCO gain of 4 kHz/V.
  const ChipModel& chip = Cd4046b();
  VcoParts p;
  p.r1 = Ohm(100e3);
  p.c1 = Farad(500e-12);
  CHECK(chip.vco.Frequency(Volt(2.5), p, Volt(5.0)).value() == Approx(10e3).epsilon(0.05));
  // A gain of f0/(VDD/2) is a line through 0 V: the law's threshold at its low end
  // (V_t = 0.35 − 0.35 V). The nominal V_t = 0.35 V gives f0/(2.5 − 0.35 V) = 4.65 kHz/V; the
  // datasheets' threshold range covers both, and the trimmer takes up the difference.
  const VcoCurve low_vt = VcoCurve::Chip(chip.vco, p, Volt(5.0), {1.0, chip.threshold_shift_min_v, 0.0});
  CHECK(low_vt.GainHzPerV(2.5) == Approx(4e3).epsilon(0.05));
  CHECK(chip.vco.Gain(Volt(2.5), p, Volt(5.0)).value() == Approx(10e3 / (2.5 - 0.35)).epsilon(0.05));
}

TEST_CASE("74HC4046A: the Philips PLL design example (PH97 p.31)") {
  // R1 = 10 k, R2 = 10 k, C1 = 500 pF, VCC = 5 V: f0 = 2.5 MHz, f_L = 500 kHz, and
  // K_v = 2f_L·2π/((VCC − 0.9) − 0.9) = 1 MHz·2π/3.2 V ≈ 1.96e6 rad/s/V (312.5 kHz/V).
  const ChipModel& chip = Hc4046a();
  VcoParts p;
  p.r1 = Ohm(10e3);
  p.r2 = Ohm(10e3);
  p.c1 = Farad(500e-12);
  const Volt vcc(5.0);
  CHECK(chip.vco.Frequency(vcc / 2.0, p, vcc).value() == Approx(2.5e6).epsilon(0.10));
  const double kv_rad = 2 * kPi * chip.vco.Gain(vcc / 2.0, p, vcc).value();
  CHECK(kv_rad == Approx(1.96e6).epsilon(0.20));
}

TEST_CASE("Phase-comparator gains: VDD/π, VDD/4π, VDD/2π (ON definitions, TIHC, PH97)") {
  const ChipModel& hc = Hc4046a();
  const Volt vcc(5.0);
  CHECK(hc.Comparator(PhaseComparator::kPc1).GainVoltsPerRad(vcc) == Approx(5.0 / kPi));
  // PH97: K_p = VCC/(4π) = 0.4 V/rad at 5 V.
  CHECK(hc.Comparator(PhaseComparator::kPc2).GainVoltsPerRad(vcc) == Approx(0.398).epsilon(0.01));
  CHECK(hc.Comparator(PhaseComparator::kPc3).GainVoltsPerRad(vcc) == Approx(5.0 / (2 * kPi)));
  CHECK(Cd4046b().Comparator(PhaseComparator::kPc1).RippleFrequency(Hertz(6.54)).value() ==
        Approx(13.08));
  CHECK(Cd4046b().Comparator(PhaseComparator::kPc2).RippleFrequency(Hertz(6.54)).value() ==
        Approx(6.54));
  CHECK(Cd4046b().Has(PhaseComparator::kPc3) == false);
}

TEST_CASE("The law saturates at the rails and InputFor inverts it") {
  const ChipModel& chip = Cd4046b();
  VcoParts p;
  p.r1 = Ohm(220e3);
  p.r2 = Ohm(1e6);
  p.c1 = Farad(47e-9);
  const Volt vdd(5.0);
  CHECK(chip.vco.Frequency(Volt(7.0), p, vdd) == chip.vco.Frequency(vdd, p, vdd));
  CHECK(chip.vco.Frequency(Volt(-1.0), p, vdd) == chip.vco.Frequency(Volt(0.0), p, vdd));
  // Monotonic, with the offset from R2 at 0 V.
  CHECK(chip.vco.Frequency(Volt(0.0), p, vdd).value() > 0.0);
  CHECK(chip.vco.Frequency(Volt(1.0), p, vdd) < chip.vco.Frequency(Volt(2.0), p, vdd));
  for (double v : {0.5, 1.7, 3.3, 4.9}) {
    const Hertz f = chip.vco.Frequency(Volt(v), p, vdd);
    const auto back = chip.vco.InputFor(f, p, vdd);
    REQUIRE(back.has_value());
    CHECK(back->value() == Approx(v).margin(1e-6));
  }
  CHECK_FALSE(chip.vco.InputFor(Hertz(1e9), p, vdd).has_value());
}

TEST_CASE("VcoCurve::InputFor inverts the curve to 1e-10 V: knee, bow, R2 open, rails") {
  // Round trip V -> f(V) -> V on the chip curves the simulator uses (safeguarded Newton): with and
  // without R2 (R2 open: the VCO stops below the knee, where the slope vanishes), with a bow of
  // either sign, at both threshold corners, and clamped to the rails outside the curve's reach.
  const ChipModel& chip = Cd4046b();
  for (double r2 : {1e6, std::numeric_limits<double>::infinity()}) {
    VcoParts p;
    p.r1 = Ohm(220e3);
    p.r2 = Ohm(r2);
    p.c1 = Farad(47e-9);
    for (double vdd : {5.0, 12.0}) {
      for (const VcoInstance& inst : {VcoInstance{}, VcoInstance{1.0, chip.threshold_shift_max_v, 0.01},
                                      VcoInstance{1.1, chip.threshold_shift_min_v, -0.01},
                                      VcoInstance{1.0, 0.0, 0.05}, VcoInstance{0.9, 0.0, -0.05}}) {
        const VcoCurve c = VcoCurve::Chip(chip.vco, p, Volt(vdd), inst);
        for (int k = 1; k < 40; ++k) {
          const double v = vdd * k / 40.0;
          const double f = c.FrequencyHz(v);
          if (c.GainHzPerV(v) * 1e-10 < 1e-12 * f) continue;  // flat below the knee: any V there fits
          INFO("R2 " << r2 << ", VDD " << vdd << ", V " << v);
          CHECK(std::abs(c.InputFor(f) - v) <= 1e-10);  // absolute: Approx would add a 1.2e-5 relative epsilon
        }
        CHECK(c.InputFor(c.FrequencyHz(vdd) * 1.01) == vdd);
        CHECK(c.InputFor(0.0) == 0.0);
      }
    }
  }
}

TEST_CASE("Coefficients between fitted supplies are interpolated") {
  const ChipModel& chip = Cd4046b();
  const VcoCoefficients at5 = chip.vco.CoefficientsAt(Volt(5.0));
  const VcoCoefficients at10 = chip.vco.CoefficientsAt(Volt(10.0));
  const VcoCoefficients at75 = chip.vco.CoefficientsAt(Volt(7.5));
  CHECK(at75.k2 == Approx(0.5 * (at5.k2 + at10.k2)));
  // The 4000B threshold is stated (fit.vt), the 74HC zero fitted (fit.v0).
  CHECK(at5.threshold.value() == Approx(0.35));
  CHECK(Hc4046a().vco.CoefficientsAt(Volt(4.5)).threshold.value() == Approx(0.1464));
}

TEST_CASE("The knee: the 4000B law keeps the digitised f0 at VDD/2 whatever its threshold") {
  // NX Fig. 7 gives f0 at VCO_IN = VDD/2; the threshold V_t (0 … 0.7 V: SCHA002A's
  // proportional demodulator vs the LTspice model's vto = 0.7 V) pivots the line about it.
  const ChipModel& chip = Cd4046b();
  VcoParts p;
  p.r1 = Ohm(330e3);
  p.c1 = Farad(22e-9);
  const Volt vdd(5.0);
  const double f_mid = VcoCurve::Chip(chip.vco, p, vdd).FrequencyHz(2.5);
  for (double shift : {-0.35, 0.0, 0.35}) {
    INFO("shift " << shift);
    const VcoCurve f = VcoCurve::Chip(chip.vco, p, vdd, {1.0, shift, 0.0});
    CHECK(f.FrequencyHz(2.5) == Approx(f_mid).epsilon(1e-9));
    // Above the knee the law is a line through V_t: f(4)/f(1.5) = (4 − V_t)/(1.5 − V_t), within
    // the small delay term.
    const double vt = 0.35 + shift;
    CHECK(f.FrequencyHz(4.0) / f.FrequencyHz(1.5) == Approx((4.0 - vt) / (1.5 - vt)).epsilon(2e-3));
    // Below it the follower is off: less than 1 % of f at V_t + 0.25 V (where the knee lies
    // 0.25 V above ground or more).
    if (vt >= 0.25) CHECK(f.FrequencyHz(vt - 0.25) < 0.01 * f.FrequencyHz(vt + 0.25));
  }
}

TEST_CASE("The bow: the chip's curvature lifts the centre of the usable range by the bow") {
  const ChipModel& chip = Cd4046b();
  VcoParts p;
  p.r1 = Ohm(330e3);
  p.c1 = Farad(22e-9);
  const Volt vdd(10.0);
  // Usable 1 … 9 V: centre 5 V, where q = 1; at the ends q = 0.
  const VcoCurve straight = VcoCurve::Chip(chip.vco, p, vdd);
  const VcoCurve bowed = VcoCurve::Chip(chip.vco, p, vdd, {1.0, 0.0, 0.01});
  CHECK(bowed.FrequencyHz(5.0) == Approx(1.01 * straight.FrequencyHz(5.0)).epsilon(1e-12));
  CHECK(bowed.FrequencyHz(1.0) == Approx(straight.FrequencyHz(1.0)).epsilon(1e-12));
  CHECK(bowed.FrequencyHz(9.0) == Approx(straight.FrequencyHz(9.0)).epsilon(1e-12));
  // The analytic gain agrees with a central difference, on and off the bow.
  for (double v : {2.0, 5.0, 7.3}) {
    const double fd = (bowed.FrequencyHz(v + 1e-5) - bowed.FrequencyHz(v - 1e-5)) / 2e-5;
    CHECK(bowed.GainHzPerV(v) == Approx(fd).epsilon(1e-5));
  }
}

TEST_CASE("Each chip states its usable VCO_IN range (ON K_VCO over VDD - 2 V, TI 1.1 V ... VCC - 0.9 V)") {
  CHECK(Cd4046b().UsableLow(Volt(5.0)).value() == 1.0);
  CHECK(Cd4046b().UsableHigh(Volt(12.0)).value() == 11.0);
  CHECK(Hc4046a().UsableLow(Volt(5.0)).value() == 1.1);
  CHECK(Hc4046a().UsableHigh(Volt(5.0)).value() == Approx(4.1));
  CHECK(Cd4046b().spread_slow == 0.29);
  CHECK(Hc4046a().spread_fast == 0.33);
  // The drift bounds: NX's range at 5 V, -0.22 ... +0.30 %/degC.
  CHECK(Cd4046b().tempco_min(5.0) == Approx(-0.0022));
  CHECK(Cd4046b().tempco_max(5.0) == Approx(0.0030));
}

}  // namespace tachopll
