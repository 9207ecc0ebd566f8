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

TEST_CASE("T method on a 45 % duty disc: full cycle exact, last interval off by 1/(2D) and 1/(2(1-D)) — by hand") {
  // 100 Hz at cpm = 100: 1 m/s. Holes open for 4.5 ms of each 10 ms cycle (duty 0.45).
  // Full cycle: rising to rising (or falling to falling) is 10 ms, v = 1/(0.01·100) = 1 m/s.
  // Last interval: at a falling edge the interval since the rising edge is 4.5 ms, v =
  // 1/(2·0.0045·100) = 1.1111 m/s (for 4.5 ms; then the cap lowers it, no edge having come);
  // at a rising edge it is the 5.5 ms since the falling edge, v = 1/(2·0.0055·100) = 0.90909 m/s.
  const double cpm = 100.0, f = 100.0, duty = 0.45;
  std::vector<EncoderEdge> edges;
  for (int k = -5; k < 200; ++k) {
    edges.push_back({0.0003 + k / f, true});
    edges.push_back({0.0003 + (k + duty) / f, false});
  }
  const std::vector<double> t = Times(0.001, 1000);
  const auto full = TMethod(edges, t, cpm, 1e6);
  const auto last = TMethodLastInterval(edges, t, cpm, 1e6);
  int high = 0, low = 0;
  for (size_t i = 10; i < t.size(); ++i) {
    CHECK(full[i] == Approx(1.0).epsilon(2e-4));
    // Which edge came last decides the reading.
    const double phase = std::fmod(t[i] - 0.0003 + 1.0, 1 / f) * f;
    if (phase >= 0.001 && phase < duty - 0.001) {
      CHECK(last[i] == Approx(1.0 / (2 * 0.0055 * cpm)).epsilon(3e-4));
      ++low;
    } else if (phase >= duty + 0.001 && phase < 2 * duty - 0.001) {
      CHECK(last[i] == Approx(1.0 / (2 * 0.0045 * cpm)).epsilon(3e-4));
      ++high;
    } else if (phase >= 2 * duty + 0.001 && phase < 0.999) {
      // Capped: 1/(2·elapsed·cpm), below the 4.5 ms reading.
      CHECK(last[i] < 1.0 / (2 * 0.0045 * cpm));
    }
  }
  CHECK(high > 300);
  CHECK(low > 300);
}

TEST_CASE("T method, last interval, caps the estimate when the edges stop") {
  const double cpm = 100.0;
  const auto edges = Train(100.0, -1, 0.5, 0.0003);
  const auto t = TMethodLastInterval(edges, Times(0.01, 200), cpm, 1e6);
  CHECK(t[20] == Approx(1.0).epsilon(1e-3));
  // 1.49 s after the last edge: v ≤ 1/(2·1.49·cpm) = 0.00336 m/s.
  CHECK(t.back() < 0.0034);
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
