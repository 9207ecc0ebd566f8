#pragma once

#include <array>
#include <vector>

#include "sim/profile.hpp"
#include "spec/spec.hpp"
#include "units/quantity.hpp"

namespace tachopll {

/// The wheel's ground speed u(t) and travelled distance s(t): the reference r(t) filtered by the
/// motor response ω_n²/(s² + 2ζω_n·s + ω_n²). Integrated exactly on a grid for a reference that is
/// linear between grid points (first-order hold; the profile's breakpoints are grid points, so
/// square, triangle, step and table profiles are exact); between grid points s(t) is the quintic
/// Hermite interpolant of (s, u, du/dt) at both ends (error O(h⁶)).
/// Before t = 0 the reference is r(0) and the motor is in steady state: u = r(0), s = r(0)·t.
class MotorTrajectory {
 public:
  /// @param t_start ≤ 0 (s): where the trajectory starts (steady state).
  /// @param t_end (s): where it ends. @param max_step (s): the grid step.
  static MotorTrajectory Simulate(const MotorSpec& motor, const Profile& profile, Second t_start,
                                  Second t_end, Second max_step);

  /// u(t) in m/s (t clamped into the trajectory).
  MetresPerSecond Speed(Second t) const;
  /// s(t) in m.
  Metre Position(Second t) const;
  /// du/dt in m/s².
  MetresPerSecond2 Acceleration(Second t) const;

  /// Grid data for event generation.
  size_t intervals() const { return t_.size() - 1; }
  double t(size_t i) const { return t_[i]; }
  /// Polynomial coefficients of s(τ), τ = t − t(i), in interval i: s = Σ c_k τ^k, k = 0..5.
  const std::array<double, 6>& coefficients(size_t i) const { return coef_[i]; }
  Second start() const { return Second(t_.front()); }
  Second end() const { return Second(t_.back()); }

 private:
  size_t Interval(double t) const;
  std::vector<double> t_;
  std::vector<std::array<double, 6>> coef_;
};

}  // namespace tachopll
