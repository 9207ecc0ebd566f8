#include "sim/motor_response.hpp"

#include <catch2/catch.hpp>
#include <cmath>

namespace tachopll {

TEST_CASE("Motor step response equals the closed-form second-order step response") {
  // y(t) = 1 − e^{−ζω t}(cos ω_d t + ζ/√(1−ζ²) sin ω_d t), ω_d = ω√(1−ζ²) (any control text).
  MotorSpec m{Hertz(1.0), 0.7};
  const Profile step = Profile::Step(MetresPerSecond(0.2), MetresPerSecond(1.2), Second(1.0), Second(5));
  const MotorTrajectory traj = MotorTrajectory::Simulate(m, step, Second(-1), Second(5), Second(1e-3));
  const double w = 2 * kPi, z = 0.7, wd = w * std::sqrt(1 - z * z);
  for (double t : {1.0, 1.1234, 1.5, 2.0, 3.3, 4.99}) {
    const double x = t - 1.0;
    const double y = 1 - std::exp(-z * w * x) * (std::cos(wd * x) + z / std::sqrt(1 - z * z) * std::sin(wd * x));
    INFO(t);
    CHECK(traj.Speed(Second(t)).value() == Approx(0.2 + 1.0 * y).margin(1e-9));
  }
  // Steady state before the step; position is the integral of speed.
  CHECK(traj.Speed(Second(-0.5)).value() == Approx(0.2).margin(1e-12));
  CHECK(traj.Position(Second(0.5)).value() - traj.Position(Second(0.0)).value() ==
        Approx(0.1).margin(1e-12));
  CHECK(traj.Acceleration(Second(0.5)).value() == Approx(0.0).margin(1e-12));
}

TEST_CASE("Between grid points the quintic Hermite interpolant follows the exact response") {
  // A triangle reference is exactly piecewise linear, so every grid is exact at its points; a
  // 10 ms grid interpolated between them must match a 0.1 ms grid (error O(h^6)).
  MotorSpec m{Hertz(2.0), 0.5};
  const Profile tri = Profile::Triangle(MetresPerSecond(0.2), MetresPerSecond(1.4), Second(2), Second(4));
  const MotorTrajectory coarse = MotorTrajectory::Simulate(m, tri, Second(0), Second(4), Second(1e-2));
  const MotorTrajectory fine = MotorTrajectory::Simulate(m, tri, Second(0), Second(4), Second(1e-4));
  double worst_v = 0, worst_s = 0;
  for (double t = 0.0013; t < 4; t += 0.0371) {
    worst_v = std::max(worst_v, std::abs(coarse.Speed(Second(t)).value() - fine.Speed(Second(t)).value()));
    worst_s = std::max(worst_s, std::abs(coarse.Position(Second(t)).value() - fine.Position(Second(t)).value()));
  }
  CHECK(worst_v < 1e-7);
  CHECK(worst_s < 1e-9);
}

}  // namespace tachopll
