#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "spec/spec.hpp"
#include "units/quantity.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {

/// The named reference profiles. The validation runs, the plots and the netlist stimulus key
/// their profiles by these, never by position.
enum class ProfileId {
  kSquare,        ///< the paper's square wave (the spec's `profiles.square`, else a default)
  kTriangle,      ///< the paper's triangle
  kChirp,         ///< the paper's sine of rising frequency
  kStep,          ///< one step up across most of the speed range
  kRamp,          ///< up and down at the spec's acceleration limits
  kStop,          ///< down to standstill and back
  kHoldMinSpeed,  ///< 2 s (or shorter, NamedProfile) at the lowest speed (PC2 samples least often there)
  kHoldMaxSpeed,  ///< 1 s (or shorter, NamedProfile) at the highest speed (the VCO's top, the ripple)
  kStepMinSpeed,  ///< lowest → twice the lowest → lowest: the loop's large-signal steps where it is weakest
  kPhaseKickMinSpeed,  ///< the lowest speed held, the disc's phase kicked by ¼ cycle: ringing, slips
  kUnlockedStart,  ///< mid speed, started out of lock with VCO_IN at VDD (power-up): the ADC's worst
  kRangeSteps,    ///< lowest → highest → lowest (the netlist's stimulus)
  kReverse,       ///< forward → stop → backward → stop → forward (direction, issue 14)
  kCsv,           ///< a table of the user's (a CSV file)
};

/// "square", "triangle", "chirp", "step", "ramp", "stop", "hold-min-speed", "hold-max-speed",
/// "step-min-speed", "phase-kick-min-speed", "unlocked-start", "range-steps", "reverse", "csv".
std::string ToString(ProfileId id);
/// The inverse of ToString for the names a user may give (every id but kCsv); nullopt otherwise.
std::optional<ProfileId> ProfileIdFromString(std::string_view name);
/// "square, triangle, chirp, step, ramp, stop, hold-min-speed, hold-max-speed".
std::string AllowedProfileNames();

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
                       Second duration, ProfileId id = ProfileId::kCsv);

  /// The same profile run for another duration (square/triangle keep their period, a chirp
  /// stretches its sweep, a table holds its last value).
  Profile WithDuration(Second duration) const;

  /// r(t) in m/s; t < 0 gives r(0); the right limit at a discontinuity.
  MetresPerSecond Speed(Second t) const;
  /// r(t⁻): the left limit (differs from Speed only at a discontinuity).
  MetresPerSecond SpeedBefore(Second t) const;

  const std::string& name() const { return name_; }
  ProfileId id() const { return id_; }
  Kind kind() const { return kind_; }
  Second duration() const { return duration_; }
  /// Times in (0, duration) where r jumps or bends.
  const std::vector<double>& breakpoints() const { return breakpoints_; }
  /// A table profile's (t, speed) points (empty for the other kinds).
  const std::vector<std::pair<double, double>>& table() const { return table_; }
  /// A one-line description with the parameters.
  const std::string& description() const { return description_; }

 private:
  Kind kind_{Kind::kSquare};
  ProfileId id_{ProfileId::kSquare};
  std::string name_, description_;
  Second duration_{0.0};
  double a_{0}, b_{0}, period_{0}, f0_{0}, f1_{0};
  std::vector<std::pair<double, double>> table_;
  std::vector<double> breakpoints_;
};

/// The standard validation profiles of a spec: the spec's `profiles` where given, else defaults
/// derived from the speed range and f_vmax (documented in the README).
std::vector<Profile> StandardProfiles(const Spec& spec, const FrequencyWindow& window);

/// A named profile: square, triangle, chirp (the spec's or default), step, ramp, stop and the
/// holds at the lowest and highest speed (documented in the README; hold-min-speed lasts 2 s and
/// hold-max-speed 1 s, or max(500 ADC samples, 60 SIG periods, one turn of the encoder) where
/// that is shorter). kCsv has no default: it
/// gives a hold at the lowest speed.
Profile NamedProfile(ProfileId id, const Spec& spec, const FrequencyWindow& window);

/// The runs about the lowest speed (step-min-speed, phase-kick-min-speed: 60 periods of f_emin,
/// 2 … 20 s) and the others of a fixed shape: unlocked-start (mid speed, as long), range-steps
/// (lowest, highest, lowest, each held 3/f_vmax within 0.05 … 1.5 s).
Profile LowSpeedProfile(ProfileId id, const Spec& spec, const FrequencyWindow& window);

/// Reads a CSV of `t_s,speed_m_s` rows (a header line is allowed), times increasing from ≥ 0,
/// speeds ≥ 0. @throws InputError naming the file, line and value.
Profile LoadProfileCsv(const std::string& path);
/// Parses CSV text (as LoadProfileCsv) with `source` naming it in errors.
Profile ParseProfileCsv(const std::string& text, const std::string& source);

}  // namespace tachopll
