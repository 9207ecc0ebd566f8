#pragma once

#include <string>
#include <vector>

#include "spec/spec.hpp"
#include "units/quantity.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {

/// A reference speed r(t) for t in [0, duration]; before t = 0 it stays at r(0) (steady state).
/// Discontinuities and kinks are listed as breakpoints so that the motor response can be
/// integrated exactly across them.
class Profile {
 public:
  enum class Kind { kSquare, kTriangle, kChirp, kStep, kTable };

  /// Square: `low` for frac(t/P) in [0, ½), `high` for [½, 1).
  static Profile Square(MetresPerSecond low, MetresPerSecond high, Second period, Second duration);
  /// Triangle: `low` at t = 0, `high` at P/2, `low` again at P.
  static Profile Triangle(MetresPerSecond low, MetresPerSecond high, Second period,
                          Second duration);
  /// mean + amplitude·sin(2π(f_start·t + (f_end − f_start)·t²/(2·duration))).
  static Profile Chirp(MetresPerSecond mean, MetresPerSecond amplitude, Hertz f_start,
                       Hertz f_end, Second duration);
  /// `from` before `at`, `to` from `at` on (half-open: r(at) = to).
  static Profile Step(MetresPerSecond from, MetresPerSecond to, Second at, Second duration);
  /// A piecewise-linear table of (t, speed) points; linear between them, held after the last.
  static Profile Table(std::string name, std::vector<std::pair<double, double>> points,
                       Second duration);

  /// The same profile run for another duration (square/triangle keep their period, a chirp
  /// stretches its sweep, a table holds its last value).
  Profile WithDuration(Second duration) const;

  /// r(t) in m/s; t < 0 gives r(0); the right limit at a discontinuity.
  MetresPerSecond Speed(Second t) const;
  /// r(t⁻): the left limit (differs from Speed only at a discontinuity).
  MetresPerSecond SpeedBefore(Second t) const;

  const std::string& name() const { return name_; }
  Kind kind() const { return kind_; }
  Second duration() const { return duration_; }
  /// Times in (0, duration) where r jumps or bends.
  const std::vector<double>& breakpoints() const { return breakpoints_; }
  /// A one-line description with the parameters.
  const std::string& description() const { return description_; }

 private:
  Kind kind_{Kind::kSquare};
  std::string name_, description_;
  Second duration_{0.0};
  double a_{0}, b_{0}, period_{0}, f0_{0}, f1_{0};
  std::vector<std::pair<double, double>> table_;
  std::vector<double> breakpoints_;
};

/// The standard validation profiles of a spec: the spec's `profiles` where given, else defaults
/// derived from the speed range and f_vmax (documented in the README).
std::vector<Profile> StandardProfiles(const Spec& spec, const FrequencyWindow& window);

/// A named profile: square, triangle, chirp (the spec's or default), step, ramp, stop.
/// @throws UsageError for an unknown name.
Profile NamedProfile(const std::string& name, const Spec& spec, const FrequencyWindow& window);

/// Reads a CSV of `t_s,speed_m_s` rows (a header line is allowed), times increasing from ≥ 0,
/// speeds ≥ 0. @throws InputError naming the file, line and value.
Profile LoadProfileCsv(const std::string& path);
/// Parses CSV text (as LoadProfileCsv) with `source` naming it in errors.
Profile ParseProfileCsv(const std::string& text, const std::string& source);

}  // namespace tachopll
