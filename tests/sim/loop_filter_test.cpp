#include "sim/loop_filter.hpp"

#include <catch2/catch.hpp>
#include <cmath>

namespace tachopll {

TEST_CASE("RC filter driven high: V = VDD + (V0 − VDD)·e^{−t/RC}, and its integral") {
  LoopFilterParts p;
  p.kind = LoopFilterKind::kRc;
  p.r3 = Ohm(100e3);
  p.c2 = Farad(1e-6);  // τ = 0.1 s
  const LoopFilterModel f(p, Volt(5.0), Ampere(0.0));
  const auto seg = f.Begin(f.SteadyState(1.0), DriveMode::kHigh);
  const double t = 0.037;
  CHECK(seg.VcoIn(t) == Approx(5 - 4 * std::exp(-t / 0.1)).epsilon(1e-12));
  // ∫ = 5t − 4τ(1 − e^{−t/τ}).
  CHECK(seg.VcoInIntegral(t) == Approx(5 * t - 0.4 * (1 - std::exp(-t / 0.1))).epsilon(1e-12));
  CHECK(f.SlowestTimeConstant() == Approx(0.1));
}

TEST_CASE("Lag-lead: VCO_IN jumps by R4/(R3 + R4) of the drive, C2 charges through R3 + R4") {
  LoopFilterParts p;
  p.kind = LoopFilterKind::kLagLead;
  p.r3 = Ohm(90e3);
  p.r4 = Ohm(10e3);
  p.c2 = Farad(1e-6);
  const LoopFilterModel f(p, Volt(5.0), Ampere(0.0));
  const auto x0 = f.SteadyState(2.0);
  CHECK(f.VcoIn(x0, DriveMode::kHigh) == Approx(2.0 + 0.1 * 3.0));
  CHECK(f.VcoIn(x0, DriveMode::kLow) == Approx(2.0 - 0.1 * 2.0));
  CHECK(f.VcoIn(x0, DriveMode::kFloat) == Approx(2.0));
  const auto seg = f.Begin(x0, DriveMode::kHigh);
  const double vc2 = 5 - 3 * std::exp(-0.05 / 0.1);
  CHECK(seg.State(0.05)(0) == Approx(vc2).epsilon(1e-12));
  CHECK(seg.VcoIn(0.05) == Approx(vc2 + 0.1 * (5 - vc2)).epsilon(1e-12));
}

TEST_CASE("PC2 floating: C2 holds, and ramps with the 3-state leakage") {
  LoopFilterParts p;
  p.kind = LoopFilterKind::kLagLead;
  p.r3 = Ohm(50e3);
  p.r4 = Ohm(20e3);
  p.c2 = Farad(1e-6);
  const LoopFilterModel held(p, Volt(5.0), Ampere(0.0));
  CHECK(held.Begin(held.SteadyState(1.5), DriveMode::kFloat).VcoIn(10.0) == Approx(1.5));
  // −1 µA into 1 µF: −1 V/s on C2, and −20 mV across R4.
  const LoopFilterModel leaky(p, Volt(5.0), Ampere(-1e-6));
  const auto seg = leaky.Begin(leaky.SteadyState(1.5), DriveMode::kFloat);
  CHECK(seg.VcoIn(0.2) == Approx(1.5 - 0.2 - 0.02).epsilon(1e-12));
  CHECK(seg.VcoInIntegral(0.2) == Approx((1.5 - 0.02) * 0.2 - 0.5 * 0.04).epsilon(1e-12));
}

TEST_CASE("A two-section post-filter matches a fine Runge-Kutta integration") {
  LoopFilterParts p;
  p.kind = LoopFilterKind::kLagLead;
  p.r3 = Ohm(68e3);
  p.r4 = Ohm(27e3);
  p.c2 = Farad(2.7e-6);
  p.post = {{Ohm(100e3), Farad(470e-9)}, {Ohm(47e3), Farad(2.2e-6)}};
  const LoopFilterModel f(p, Volt(5.0), Ampere(0.0));
  LoopFilterModel::Vector x0(3);
  x0 << 1.0, 0.5, 0.2;
  const auto seg = f.Begin(x0, DriveMode::kHigh);
  // Reference: RK4 on the same ODEs with 1 µs steps.
  auto deriv = [&](const std::array<double, 3>& x) {
    const double i = (5.0 - x[0]) / 95e3;
    const double vin = x[0] + 27e3 * i;
    return std::array<double, 3>{i / 2.7e-6, (vin - x[1]) / 0.047, (x[1] - x[2]) / (47e3 * 2.2e-6)};
  };
  std::array<double, 3> x{1.0, 0.5, 0.2};
  const double h = 1e-6;
  for (int k = 0; k < 30000; ++k) {
    const auto k1 = deriv(x);
    std::array<double, 3> t;
    for (int j = 0; j < 3; ++j) t[j] = x[j] + 0.5 * h * k1[j];
    const auto k2 = deriv(t);
    for (int j = 0; j < 3; ++j) t[j] = x[j] + 0.5 * h * k2[j];
    const auto k3 = deriv(t);
    for (int j = 0; j < 3; ++j) t[j] = x[j] + h * k3[j];
    const auto k4 = deriv(t);
    for (int j = 0; j < 3; ++j) x[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  const auto exact = seg.State(0.03);
  for (int j = 0; j < 3; ++j) CHECK(exact(j) == Approx(x[static_cast<size_t>(j)]).epsilon(1e-9));
  CHECK(f.Output(exact, DriveMode::kHigh) == exact(2));
}

TEST_CASE("Equal post-filter time constants are separated by 1e-6 and stay accurate") {
  LoopFilterParts p;
  p.kind = LoopFilterKind::kRc;
  p.r3 = Ohm(100e3);
  p.c2 = Farad(1e-6);
  p.post = {{Ohm(100e3), Farad(1e-6)}};  // the same 0.1 s as the loop filter
  const LoopFilterModel f(p, Volt(5.0), Ampere(0.0));
  const auto seg = f.Begin(f.SteadyState(0.0), DriveMode::kHigh);
  // Two equal poles: y(t) = 5(1 − e^{−t/τ}(1 + t/τ)).
  const double t = 0.2;
  CHECK(seg.State(t)(1) == Approx(5 * (1 - std::exp(-2.0) * 3.0)).epsilon(1e-5));
}

}  // namespace tachopll
