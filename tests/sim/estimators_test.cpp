#include "sim/estimators/estimators.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "units/quantity.hpp"

namespace tachopll {
namespace {

// A constant-speed edge train: f Hz, 50 % duty, first rising edge at t = offset.
std::vector<EncoderEdge> Train(double f, double t0, double t1, double offset) {
  std::vector<EncoderEdge> e;
  for (long k = static_cast<long>(std::floor((t0 - offset) * f)); ; ++k) {
    const double t = offset + k / f;
    if (t >= t1) break;
    if (t >= t0) e.push_back({t, true});
    if (t + 0.5 / f >= t0 && t + 0.5 / f < t1) e.push_back({t + 0.5 / f, false});
  }
  return e;
}

std::vector<double> Times(double ts, int n) {
  std::vector<double> t;
  for (int k = 0; k < n; ++k) t.push_back(k * ts);
  return t;
}

}  // namespace

TEST_CASE("M method: counts in half-open windows, v = count/(W·cpm) — by hand") {
  // 65.4 Hz, W = 10 ms: 0 or 1 rising edge per window, so estimates of 0 or 1/(0.01·cpm).
  const double cpm = 38 / (kPi * 0.185);  // 65.382 cycles per metre
  const auto edges = Train(65.382, -1, 2, 0.0012);
  const auto v = MMethod(edges, Times(0.01, 100), cpm, 0.01);
  const double quantum = 1 / (0.01 * cpm);  // 1.5294 m/s (velocity.md §6)
  for (double x : v) CHECK((x == Approx(0.0).margin(1e-12) || x == Approx(quantum)));
  double mean = 0;
  for (double x : v) mean += x;
  CHECK(mean / 100 == Approx(1.0).margin(0.02));
}

TEST_CASE("T method and M/T at constant speed read the speed to the timer resolution") {
  const double cpm = 100.0;
  const auto edges = Train(100.0, -1, 2, 0.0003);  // 1 m/s
  const auto t = TMethod(edges, Times(0.01, 150), cpm, 1e6);
  const auto mt = MtMethod(edges, Times(0.01, 150), cpm, 1e6);
  for (size_t i = 2; i < t.size(); ++i) {
    CHECK(t[i] == Approx(1.0).epsilon(1e-3));
    CHECK(mt[i] == Approx(1.0).epsilon(1e-3));
  }
}

TEST_CASE("T method caps the estimate when the edges stop") {
  const double cpm = 100.0;
  auto edges = Train(100.0, -1, 0.5, 0.0003);
  const auto t = TMethod(edges, Times(0.01, 200), cpm, 1e6);
  // 0.5 s after the last edge the wheel cannot be faster than 1/(0.5·cpm) = 0.02 m/s.
  CHECK(t.back() < 0.021);
}

TEST_CASE("Tracking PLL converges to the speed with zero steady-state error") {
  const double cpm = 65.382;
  const auto edges = Train(65.382 * 0.8, -1, 5, 0.0);
  const auto v = TrackingPll(edges, Times(0.001, 5000), cpm, 100.0, 0.5);
  double mean = 0;
  for (size_t i = 4000; i < 5000; ++i) mean += v[i];
  CHECK(mean / 1000 == Approx(0.8).epsilon(0.01));
}

}  // namespace tachopll
