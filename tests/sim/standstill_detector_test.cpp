#include "sim/standstill_detector.hpp"

#include <catch2/catch.hpp>

namespace tachopll {

TEST_CASE("Standstill detector: the hand-worked timing of a stop and a restart") {
  // Rising edges at 0, 1, 2, 3 s, then none until 10 s, then every 0.5 s. T_a = 1.5 s, T_b = 0.7 s.
  //   Q_a falls at 3 + 1.5 = 4.5 s: MOVING falls there.
  //   At 10 s Q_a was low (the gap 7 s ≥ T_a): Q_ff stays low; MOVING stays low.
  //   At 10.5 s Q_a was high (0.5 s < T_a): Q_ff rises, Q_b holds off until 11.2 s.
  std::vector<EncoderEdge> edges;
  for (double t : {0.0, 1.0, 2.0, 3.0}) edges.push_back({t, true}), edges.push_back({t + 0.5, false});
  for (int k = 0; k < 8; ++k) edges.push_back({10.0 + 0.5 * k, true}), edges.push_back({10.25 + 0.5 * k, false});
  const StandstillTiming timing{1.5, 0.7};
  const std::vector<double> times{0.0, 4.49, 4.5, 9.99, 10.0, 10.6, 11.19, 11.2, 13.0};
  const StandstillFlags f = DetectStandstill(edges, 0.0, times, timing);
  const std::vector<bool> expected{true, true, false, false, false, false, false, true, true};
  CHECK(f.moving == expected);
  REQUIRE(f.falls.size() == 1);
  CHECK(f.falls[0] == Approx(4.5));
  REQUIRE(f.rises.size() == 1);
  CHECK(f.rises[0] == Approx(11.2));
  // Without the hold-off MOVING returns at the second edge, where the rate check first passes.
  const StandstillFlags no_holdoff = DetectStandstill(edges, 0.0, times, {1.5, 0.0});
  REQUIRE(no_holdoff.rises.size() == 1);
  CHECK(no_holdoff.rises[0] == Approx(10.5));
  // A bare timeout (no rate check) counts the first edge after the stop as moving.
  const StandstillFlags bare = DetectStandstill(edges, 0.0, times, {1.5, 0.0, false});
  REQUIRE(bare.rises.size() == 1);
  CHECK(bare.rises[0] == Approx(10.0));
  // A timeout shorter than the edges' spacing flags every interval: MOVING never stays up.
  const StandstillFlags short_timeout = DetectStandstill(edges, 0.0, {0.5, 1.5, 2.5}, {0.9, 0.0});
  CHECK(short_timeout.moving == std::vector<bool>{true, false, false});
}

TEST_CASE("Longest interval between rising edges") {
  const std::vector<EncoderEdge> edges{{0.0, true}, {0.3, false}, {1.0, true}, {1.2, false}, {3.5, true}, {4.0, true}};
  CHECK(LongestRiseInterval(edges, 0.0, 10.0) == Approx(2.5));
  CHECK(LongestRiseInterval(edges, 0.5, 10.0) == Approx(2.5));
  CHECK(LongestRiseInterval(edges, 3.0, 10.0) == Approx(0.5));
  CHECK(LongestRiseInterval(edges, 3.8, 10.0) == 0.0);
}

}  // namespace tachopll
