#include "sim/direction_detector.hpp"

#include <catch2/catch.hpp>

#include "sim/motor_response.hpp"
#include "sim/profile.hpp"

namespace tachopll {

TEST_CASE("Direction flip-flop: B's level at A's falling edges, hand-worked") {
  // A: period 1 s, high on [k, k + 0.5). B a quarter later (forward): high on [k + 0.25, k + 0.75).
  // At A's falls (k + 0.5) B is high: forward. Then the wheel turns back at t = 3.1: B's edge
  // pattern reverses, A's next fall comes where B is low.
  std::vector<EncoderEdge> a{{0.0, true}, {0.5, false}, {1.0, true}, {1.5, false}, {2.0, true}, {2.5, false},
                             {3.0, true}, {3.2, false}};  // back out of the hole it entered at 3.0
  std::vector<EncoderEdge> b{{0.25, true}, {0.75, false}, {1.25, true}, {1.75, false}, {2.25, true}, {2.75, false}};
  const std::vector<bool> f = ForwardFlags(a, b, {0.4, 0.5, 1.6, 2.9, 3.19, 3.2, 4.0});
  CHECK(f == std::vector<bool>{true, true, true, true, true, false, false});
}

TEST_CASE("Direction flip-flop on the encoder model: forward, then backward, then forward") {
  // A 20-hole disc on a 0.1 m wheel, B a quarter cycle behind A: 0.2 m/s forward for 1 s, the
  // reverse at 0.2 m/s for 1 s, forward again (a motor fast enough to follow the steps).
  Spec spec;
  spec.encoder.holes = 20;
  spec.encoder.channels = 2;
  spec.wheel.diameter = Metre(0.1);
  spec.motor.natural_frequency = Hertz(50.0);
  spec.motor.damping_ratio = 1.0;
  const Profile p = Profile::Table("rev", {{0, 0.2}, {1.0, 0.2}, {1.05, -0.2}, {2.0, -0.2}, {2.05, 0.2}, {3.0, 0.2}},
                                   Second(3.0));
  const MotorTrajectory m = MotorTrajectory::Simulate(spec.motor, p, Second(0.0), Second(3.0), Second(1e-4));
  const EncoderModel enc = EncoderModel::FromSpec(spec, 1);
  const std::vector<EncoderEdge> a = enc.Edges(m, Second(0.0), Second(3.0)), b = enc.ChannelB().Edges(m, Second(0.0), Second(3.0));
  const std::vector<bool> f = ForwardFlags(a, b, {0.9, 1.6, 1.9, 2.6, 2.95});
  // One A cycle is 2π·0.05/20 = 15.7 mm, 79 ms at 0.2 m/s: DIR settles within a cycle of each turn.
  CHECK(f == std::vector<bool>{true, false, false, true, true});
}

}  // namespace tachopll
