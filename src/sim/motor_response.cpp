#include "sim/motor_response.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

namespace tachopll {
namespace {

using Matrix5 = Eigen::Matrix<double, 5, 5>;
using Vector5 = Eigen::Matrix<double, 5, 1>;

// State z = [s, u, du/dt, r, dr/dt]: the motor plus a reference that is linear in time.
Matrix5 Generator(const MotorSpec& m) {
  const double wn = 2 * kPi * m.natural_frequency.value();
  const double z = m.damping_ratio;
  Matrix5 a = Matrix5::Zero();
  a(0, 1) = 1.0;
  a(1, 2) = 1.0;
  a(2, 1) = -wn * wn;
  a(2, 2) = -2 * z * wn;
  a(2, 3) = wn * wn;
  a(3, 4) = 1.0;
  return a;
}

std::array<double, 6> Hermite(double h, double s0, double v0, double a0, double s1, double v1,
                              double a1) {
  const double c0 = s0, c1 = v0, c2 = a0 / 2;
  const double d0 = s1 - (c0 + c1 * h + c2 * h * h);
  const double d1 = v1 - (c1 + 2 * c2 * h);
  const double d2 = a1 - 2 * c2;
  const double h2 = h * h, h3 = h2 * h;
  return {c0,
          c1,
          c2,
          (10 * d0 - 4 * d1 * h + 0.5 * d2 * h2) / h3,
          (-15 * d0 + 7 * d1 * h - d2 * h2) / (h3 * h),
          (6 * d0 - 3 * d1 * h + 0.5 * d2 * h2) / (h3 * h2)};
}

}  // namespace

MotorTrajectory MotorTrajectory::Simulate(const MotorSpec& motor, const Profile& profile,
                                          Second t_start, Second t_end, Second max_step) {
  MotorTrajectory m;
  const double t0 = std::min(t_start.value(), 0.0);
  const double t1 = std::max(t_end.value(), 1e-9);
  const double h = max_step.value();
  // Grid: t0, 0, uniform steps from 0, and every breakpoint of the profile.
  std::vector<double> grid{t0};
  if (t0 < 0) grid.push_back(0.0);
  const long steps = static_cast<long>(std::ceil(t1 / h));
  for (long k = 1; k <= steps; ++k) grid.push_back(std::min(k * h, t1));
  for (double b : profile.breakpoints()) {
    if (b > 0 && b < t1) grid.push_back(b);
  }
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end(),
                         [](double a, double b) { return std::abs(a - b) < 1e-12; }),
             grid.end());

  const Matrix5 gen = Generator(motor);
  const Matrix5 step_h = (gen * h).exp();
  const double r0 = profile.Speed(Second(0.0)).value();
  double s = r0 * t0, u = r0, a = 0.0;
  m.t_.reserve(grid.size());
  m.coef_.reserve(grid.size());
  m.t_.push_back(grid[0]);
  for (size_t i = 0; i + 1 < grid.size(); ++i) {
    const double ta = grid[i], tb = grid[i + 1], dt = tb - ta;
    Vector5 z;
    double ra, rb;
    if (tb <= 0.0) {
      ra = rb = r0;
    } else {
      ra = profile.Speed(Second(ta)).value();
      rb = profile.SpeedBefore(Second(tb)).value();
    }
    z << s, u, a, ra, (rb - ra) / dt;
    const Vector5 zb = std::abs(dt - h) < 1e-12 ? Vector5(step_h * z) : Vector5((gen * dt).exp() * z);
    m.coef_.push_back(Hermite(dt, s, u, a, zb(0), zb(1), zb(2)));
    s = zb(0);
    u = zb(1);
    a = zb(2);
    m.t_.push_back(tb);
  }
  return m;
}

size_t MotorTrajectory::Interval(double t) const {
  if (t <= t_.front()) return 0;
  if (t >= t_.back()) return t_.size() - 2;
  const size_t i = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
  return i - 1;
}

Metre MotorTrajectory::Position(Second time) const {
  const size_t i = Interval(time.value());
  const double x = std::clamp(time.value(), t_.front(), t_.back()) - t_[i];
  const auto& c = coef_[i];
  return Metre(c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * (c[4] + x * c[5])))));
}

MetresPerSecond MotorTrajectory::Speed(Second time) const {
  const size_t i = Interval(time.value());
  const double x = std::clamp(time.value(), t_.front(), t_.back()) - t_[i];
  const auto& c = coef_[i];
  return MetresPerSecond(c[1] + x * (2 * c[2] + x * (3 * c[3] + x * (4 * c[4] + x * 5 * c[5]))));
}

MetresPerSecond2 MotorTrajectory::Acceleration(Second time) const {
  const size_t i = Interval(time.value());
  const double x = std::clamp(time.value(), t_.front(), t_.back()) - t_[i];
  const auto& c = coef_[i];
  return MetresPerSecond2(2 * c[2] + x * (6 * c[3] + x * (12 * c[4] + x * 20 * c[5])));
}

}  // namespace tachopll
