#include "sim/encoder.hpp"

#include <catch2/catch.hpp>
#include <cmath>

namespace tachopll {
namespace {

MotorTrajectory Constant(double speed, double t0, double t1) {
  const Profile p = Profile::Step(MetresPerSecond(speed), MetresPerSecond(speed), Second(0), Second(t1));
  return MotorTrajectory::Simulate(MotorSpec{Hertz(1.0), 0.7}, p, Second(t0), Second(t1), Second(1e-3));
}

EncoderModel Model(int holes, double duty) {
  EncoderModel e;
  e.holes = holes;
  e.wheel_diameter_m = 0.185;
  e.duty_cycle = duty;
  return e;
}

}  // namespace

TEST_CASE("At constant speed the edges are exactly periodic: rising at k/f, falling at (k + duty)/f") {
  const EncoderModel e = Model(38, 0.4);
  const double v = 1.0, f = v * e.CyclesPerMetre();  // 65.382 Hz
  const std::vector<EncoderEdge> edges = e.Edges(Constant(v, -1, 2), Second(0), Second(2));
  // s(0) = 0, so cycle k starts at t = k/f; [0, 2) holds ⌈2f⌉ rising edges.
  int rises = 0;
  for (const EncoderEdge& x : edges) {
    const double k = x.t * f - (x.rising ? 0.0 : 0.4);
    CHECK(std::abs(k - std::round(k)) < 1e-9);
    rises += x.rising;
  }
  CHECK(rises == static_cast<int>(std::ceil(2 * f)));
  for (size_t i = 1; i < edges.size(); ++i) CHECK(edges[i].rising != edges[i - 1].rising);
}

TEST_CASE("Edge windows are half-open and conserve edges") {
  const EncoderModel e = Model(38, 0.5);
  const MotorTrajectory m = Constant(0.7, -1, 3);
  const auto all = e.Edges(m, Second(0), Second(3));
  const auto a = e.Edges(m, Second(0), Second(1.3));
  const auto b = e.Edges(m, Second(1.3), Second(3));
  CHECK(a.size() + b.size() == all.size());
}

TEST_CASE("A wheel that stops and rolls back crosses the same holes the other way") {
  // Speed from 0.5 m/s to −0.2 m/s through an overshooting motor: s rises, then falls.
  const Profile p = Profile::Table("back", {{0, 0.5}, {1, 0.5}, {1.5, 0.0}, {4, 0.0}}, Second(4));
  const MotorTrajectory m = MotorTrajectory::Simulate(MotorSpec{Hertz(1.0), 0.2}, p, Second(0), Second(4), Second(1e-3));
  const EncoderModel e = Model(100, 0.5);
  const auto edges = e.Edges(m, Second(0), Second(4));
  bool rolled_back = false;
  double travelled = 0;  // ∫|u| dt: the distance in both directions
  for (double t = 0; t < 4; t += 1e-4) {
    rolled_back |= m.Speed(Second(t)).value() < 0;
    travelled += std::abs(m.Speed(Second(t)).value()) * 1e-4;
  }
  REQUIRE(rolled_back);
  // Two edges per cycle travelled, whichever the direction; the wave still alternates.
  CHECK(static_cast<double>(edges.size()) / 2 == Approx(travelled * e.CyclesPerMetre()).margin(2.0));
  for (size_t i = 1; i < edges.size(); ++i) CHECK(edges[i].rising != edges[i - 1].rising);
}

TEST_CASE("Hole errors and jitter are seeded and deterministic") {
  EncoderModel e = Model(38, 0.5);
  e.hole_position_error_rad = 0.005;
  e.edge_jitter_s = 20e-6;
  e.seed = 7;
  const MotorTrajectory m = Constant(1.0, -1, 2);
  const auto a = e.Edges(m, Second(0), Second(2));
  const auto b = e.Edges(m, Second(0), Second(2));
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) CHECK(a[i].t == b[i].t);
  e.seed = 8;
  const auto c = e.Edges(m, Second(0), Second(2));
  CHECK(c[3].t != a[3].t);
  // The hole pattern repeats every encoder turn (38 cycles): errors are per hole, not per edge.
  e.edge_jitter_s = 0;
  const auto d = e.Edges(m, Second(0), Second(2));
  const double f = e.CyclesPerMetre();
  std::vector<double> offset;
  for (const EncoderEdge& x : d) if (x.rising) offset.push_back(x.t * f - std::round(x.t * f));
  REQUIRE(offset.size() > 80);
  CHECK(offset[3] == Approx(offset[3 + 38]).margin(1e-9));
  CHECK(offset[3] != Approx(offset[4]).margin(1e-6));
}

TEST_CASE("Every cycle keeps both edges where most motor intervals hold none, hole errors at their bound") {
  // Edges passes over a 1 ms motor interval whose range of s misses every level's band (the
  // holes' extreme offsets around m and m + duty). At 0.05 m/s a 38-hole disc runs at 3.27 Hz,
  // ~300 intervals per cycle; the hole error (0.05 rad, σ 0.30 cycles) is clamped at
  // 0.45·min(duty, 1 − duty) = 0.135 cycles, so the bands are as wide as they get, and channel B
  // adds its 0.25 + 5/360 cycle offset. A band drawn too narrow or on the wrong side drops edges:
  // two edges of one polarity in a row, a count short, and the per-hole pattern out of step.
  EncoderModel a = Model(38, 0.3);
  a.hole_position_error_rad = 0.05;
  a.phase_error_deg = 5.0;
  a.seed = 11;
  const double v = 0.05, f = v * a.CyclesPerMetre(), duration = 30.0;
  const MotorTrajectory m = Constant(v, -1, duration);
  for (const EncoderModel& e : {a, a.ChannelB()}) {
    const auto edges = e.Edges(m, Second(0), Second(duration));
    std::vector<double> offset;
    for (size_t i = 0; i < edges.size(); ++i) {
      if (i > 0) CHECK(edges[i].rising != edges[i - 1].rising);
      if (edges[i].rising) offset.push_back(edges[i].t * f);
    }
    CHECK(static_cast<double>(offset.size()) == Approx(duration * f).margin(1.0));
    REQUIRE(offset.size() > 38 + 10);
    for (size_t k = 0; k + 38 < offset.size(); ++k) CHECK(offset[k + 38] - offset[k] == Approx(38.0).margin(1e-9));
  }
}

}  // namespace tachopll

namespace tachopll {

// The front ends (EncoderModel::SigEdges), by hand at a constant speed: 38 holes at 1 m/s on a
// 0.185 m wheel is f = 65.382 Hz; with duty 0.4 A rises at k/f and falls at (k + 0.4)/f.
TEST_CASE("Front end 2x: a pulse of width tau at every edge of A, rising first") {
  EncoderModel e = Model(38, 0.4);
  e.multiplier = 2;
  e.pulse_s = 1e-3;
  const double f = 1.0 * e.CyclesPerMetre();
  const std::vector<EncoderEdge> sig = e.SigEdges(Constant(1.0, -1, 2), Second(0), Second(2));
  const std::vector<EncoderEdge> a = e.Edges(Constant(1.0, -1, 2), Second(0), Second(2));
  int rises = 0;
  for (size_t i = 0; i + 1 < sig.size(); i += 2) {
    REQUIRE(sig[i].rising);
    REQUIRE_FALSE(sig[i + 1].rising);
    CHECK(sig[i + 1].t - sig[i].t == Approx(1e-3).margin(1e-12));
    // Each rising SIG edge sits on an edge of A: at k/f or (k + 0.4)/f.
    const double k = sig[i].t * f;
    const double frac = k - std::floor(k + 1e-9);
    CHECK((std::abs(frac) < 1e-9 || std::abs(frac - 0.4) < 1e-9 || std::abs(frac - 1.0) < 1e-9));
    ++rises;
  }
  CHECK(rises == static_cast<int>(a.size()));
  CHECK(e.SigCyclesPerMetre() == Approx(2 * e.CyclesPerMetre()));
}

TEST_CASE("Front end 4x: B reads the same holes a quarter cycle plus the phase error later") {
  EncoderModel e = Model(38, 0.5);
  e.hole_position_error_rad = 0.01;
  e.seed = 5;
  e.channels = 2;
  e.phase_error_deg = 9.0;  // B at 0.25 + 0.025 cycles
  e.multiplier = 4;
  e.pulse_s = 5e-4;
  const MotorTrajectory m = Constant(1.0, -1, 2);
  const double f = e.CyclesPerMetre();
  const std::vector<EncoderEdge> a = e.Edges(m, Second(0), Second(2));
  const std::vector<EncoderEdge> b = e.ChannelB().Edges(m, Second(0), Second(2));
  REQUIRE(a.size() == b.size());
  // Same disc: each B edge is its A edge shifted by 0.275 cycles exactly (no jitter).
  for (size_t i = 0; i < a.size(); ++i) CHECK((b[i].t - a[i].t) * f == Approx(0.275).margin(1e-9));
  const std::vector<EncoderEdge> sig = e.SigEdges(m, Second(0), Second(2));
  int rises = 0;
  for (const EncoderEdge& x : sig) rises += x.rising;
  CHECK(rises == static_cast<int>(a.size() + b.size()));
  CHECK(e.SigCyclesPerMetre() == Approx(4 * f));
}

TEST_CASE("The doubler's pulse is a quarter of the shortest edge spacing at 1.05x the top speed") {
  Spec s;
  s.wheel.diameter = Metre(0.185);
  s.encoder.holes = 38;
  s.encoder.duty_cycle = 0.4;
  s.motion.max_speed = MetresPerSecond(1.0);
  s.pll.front_end = FrontEnd::k1x;
  CHECK(FrontEndPulseS(s) == 0.0);
  s.pll.front_end = FrontEnd::k2x;
  // Shortest spacing of A's edges: 0.4 cycle at 65.382 x 1.05 Hz -> 5.827 ms; a quarter 1.457 ms.
  CHECK(FrontEndPulseS(s) == Approx(0.25 * 0.4 / (1.05 * 65.3820)).epsilon(1e-4));
  s.pll.front_end = FrontEnd::k4x;
  s.encoder.channels = 2;
  s.encoder.phase_error_deg = 18.0;  // B at 0.30: A 0, 0.4; B 0.30, 0.70 -> gaps 0.3, 0.1, 0.3, 0.3
  CHECK(FrontEndPulseS(s) == Approx(0.25 * 0.1 / (1.05 * 65.3820)).epsilon(1e-4));
}

}  // namespace tachopll
