#include "sim/profile.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "spec/input_error.hpp"
#include "spec/json_reader.hpp"
#include "spec/json_structure.hpp"

namespace tachopll {
namespace {

double Frac(double x) { return x - std::floor(x); }

std::vector<double> HalfPeriods(double period, double duration) {
  std::vector<double> b;
  for (int k = 1; k * period / 2 < duration; ++k) b.push_back(k * period / 2);
  return b;
}

}  // namespace

Profile Profile::Square(MetresPerSecond low, MetresPerSecond high, Second period,
                        Second duration) {
  Profile p;
  p.kind_ = Kind::kSquare;
  p.name_ = "square";
  p.a_ = low.value();
  p.b_ = high.value();
  p.period_ = period.value();
  p.duration_ = duration;
  p.breakpoints_ = HalfPeriods(p.period_, duration.value());
  p.description_ = fmt::format("square {:.4g} / {:.4g} m/s, period {:.4g} s, {:.4g} s", p.a_, p.b_,
                               p.period_, duration.value());
  return p;
}

Profile Profile::Triangle(MetresPerSecond low, MetresPerSecond high, Second period,
                          Second duration) {
  Profile p = Square(low, high, period, duration);
  p.kind_ = Kind::kTriangle;
  p.id_ = ProfileId::kTriangle;
  p.name_ = "triangle";
  p.description_ = fmt::format("triangle {:.4g} .. {:.4g} m/s, period {:.4g} s, {:.4g} s", p.a_,
                               p.b_, p.period_, duration.value());
  return p;
}

Profile Profile::Chirp(MetresPerSecond mean, MetresPerSecond amplitude, Hertz f_start,
                       Hertz f_end, Second duration) {
  Profile p;
  p.kind_ = Kind::kChirp;
  p.id_ = ProfileId::kChirp;
  p.name_ = "chirp";
  p.a_ = mean.value();
  p.b_ = amplitude.value();
  p.f0_ = f_start.value();
  p.f1_ = f_end.value();
  p.duration_ = duration;
  p.description_ = fmt::format("chirp {:.4g} +/- {:.4g} m/s, {:.4g} to {:.4g} Hz over {:.4g} s",
                               p.a_, p.b_, p.f0_, p.f1_, duration.value());
  return p;
}

Profile Profile::Step(MetresPerSecond from, MetresPerSecond to, Second at, Second duration) {
  Profile p;
  p.kind_ = Kind::kStep;
  p.id_ = ProfileId::kStep;
  p.name_ = "step";
  p.a_ = from.value();
  p.b_ = to.value();
  p.f0_ = at.value();
  p.duration_ = duration;
  if (at.value() > 0 && at < duration) p.breakpoints_ = {at.value()};
  p.description_ = fmt::format("step {:.4g} -> {:.4g} m/s at {:.4g} s, {:.4g} s", p.a_, p.b_,
                               p.f0_, duration.value());
  return p;
}

Profile Profile::Table(std::string name, std::vector<std::pair<double, double>> points,
                       Second duration, ProfileId id) {
  Profile p;
  p.kind_ = Kind::kTable;
  p.id_ = id;
  p.name_ = std::move(name);
  p.table_ = std::move(points);
  p.duration_ = duration;
  for (const auto& [t, v] : p.table_) {
    if (t > 0 && t < duration.value()) p.breakpoints_.push_back(t);
  }
  p.description_ = fmt::format("{}: {} points, {:.4g} s", p.name_, p.table_.size(), duration.value());
  return p;
}

Profile Profile::WithDuration(Second duration) const {
  switch (kind_) {
    case Kind::kSquare:
      return Square(MetresPerSecond(a_), MetresPerSecond(b_), Second(period_), duration);
    case Kind::kTriangle:
      return Triangle(MetresPerSecond(a_), MetresPerSecond(b_), Second(period_), duration);
    case Kind::kChirp:
      return Chirp(MetresPerSecond(a_), MetresPerSecond(b_), Hertz(f0_), Hertz(f1_), duration);
    case Kind::kStep:
      return Step(MetresPerSecond(a_), MetresPerSecond(b_), Second(f0_), duration);
    case Kind::kTable:
      return Table(name_, table_, duration, id_);
  }
  return *this;
}

MetresPerSecond Profile::Speed(Second time) const {
  const double t = std::max(time.value(), 0.0);
  switch (kind_) {
    case Kind::kSquare:
      return MetresPerSecond(Frac(t / period_) < 0.5 ? a_ : b_);
    case Kind::kTriangle: {
      const double f = Frac(t / period_);
      return MetresPerSecond(f < 0.5 ? a_ + (b_ - a_) * 2 * f : b_ - (b_ - a_) * (2 * f - 1));
    }
    case Kind::kChirp: {
      const double d = duration_.value();
      const double tc = std::min(t, d);
      return MetresPerSecond(
          a_ + b_ * std::sin(2 * kPi * (f0_ * tc + (f1_ - f0_) * tc * tc / (2 * d))));
    }
    case Kind::kStep:
      return MetresPerSecond(t < f0_ ? a_ : b_);
    case Kind::kTable: {
      if (table_.empty()) return MetresPerSecond(0.0);
      if (t <= table_.front().first) return MetresPerSecond(table_.front().second);
      if (t >= table_.back().first) return MetresPerSecond(table_.back().second);
      const auto it = std::upper_bound(table_.begin(), table_.end(), t,
                                       [](double x, const auto& p) { return x < p.first; });
      const auto& [t1, v1] = *it;
      const auto& [t0, v0] = *(it - 1);
      return MetresPerSecond(t1 > t0 ? v0 + (v1 - v0) * (t - t0) / (t1 - t0) : v1);
    }
  }
  return MetresPerSecond(0.0);
}

MetresPerSecond Profile::SpeedBefore(Second time) const {
  const double t = time.value();
  if (t <= 0.0) return Speed(time);
  if (kind_ == Kind::kSquare) {
    // At t = k·P/2 the left limit is the other level.
    const double half = t / (period_ / 2);
    if (std::abs(half - std::round(half)) < 1e-12) {
      return MetresPerSecond((static_cast<long>(std::llround(half)) % 2 == 1) ? a_ : b_);
    }
    return Speed(time);
  }
  if (kind_ == Kind::kStep) return MetresPerSecond(t <= f0_ ? a_ : b_);
  if (kind_ == Kind::kTable) {
    // A table with two points at the same time jumps there: the left limit is the first one
    // (found by bisection: motor grids ask once per breakpoint, so a scan would be quadratic).
    const auto first = std::lower_bound(table_.begin(), table_.end(), t,
                                        [](const auto& p, double x) { return p.first < x; });
    if (first != table_.end() && first->first == t && first + 1 != table_.end() && (first + 1)->first == t) {
      return MetresPerSecond(first->second);
    }
  }
  return Speed(time);
}

namespace {

constexpr std::array<std::pair<ProfileId, std::string_view>, 14> kProfileNames{{
    {ProfileId::kSquare, "square"},
    {ProfileId::kTriangle, "triangle"},
    {ProfileId::kChirp, "chirp"},
    {ProfileId::kStep, "step"},
    {ProfileId::kRamp, "ramp"},
    {ProfileId::kStop, "stop"},
    {ProfileId::kHoldMinSpeed, "hold-min-speed"},
    {ProfileId::kHoldMaxSpeed, "hold-max-speed"},
    {ProfileId::kStepMinSpeed, "step-min-speed"},
    {ProfileId::kPhaseKickMinSpeed, "phase-kick-min-speed"},
    {ProfileId::kUnlockedStart, "unlocked-start"},
    {ProfileId::kRangeSteps, "range-steps"},
    {ProfileId::kReverse, "reverse"},
    {ProfileId::kCsv, "csv"},
}};

// The paper's square and triangle: the spec's where given, else scaled to the speed range.
Profile SquareOrTriangle(ProfileId id, const Spec& spec, double period) {
  const double vmin = spec.motion.min_speed.value();
  const double span = spec.motion.max_speed.value() - vmin;
  const auto mps = [](double v) { return MetresPerSecond(v); };
  if (id == ProfileId::kSquare) {
    if (const auto& s = spec.profiles.square) return Profile::Square(s->low, s->high, s->period, s->duration);
    return Profile::Square(mps(vmin + 0.15 * span), mps(vmin + 0.75 * span), Second(period),
                           Second(2.5 * period));
  }
  if (const auto& s = spec.profiles.triangle) {
    return Profile::Triangle(s->low, s->high, s->period, s->duration);
  }
  return Profile::Triangle(mps(vmin + 0.07 * span), mps(vmin + 0.87 * span), Second(period),
                           Second(2.5 * period));
}

// Runs at the lowest speed last 60 of its periods (the loop settles in a few tens), 2 … 20 s.
double LowSpeedSeconds(const FrequencyWindow& w) { return std::clamp(60.0 / w.f_emin.value(), 2.0, 20.0); }

// A hold at SIG frequency f: `longest` seconds, or, where that is shorter, 500 ADC samples, 60
// periods of f and one turn of the encoder (holes × the front end's multiplier periods: the
// disc's hole errors repeat once a turn, so the RMSE sees every hole). A hold is steady and the
// run starts settled (WarmupPolicy::CircuitSeconds), so over whole turns of the disc its RMSE
// hardly depends on its length; a fast encoder's second at top speed is over 10⁵ edges.
double SteadyHoldSeconds(const Spec& spec, double f_hz, double longest) {
  const double turn = spec.encoder.holes * Multiplier(spec.pll.front_end) / f_hz;
  return std::min(longest, std::max({500.0 / spec.adc.sample_rate.value(), 60.0 / f_hz, turn}));
}

}  // namespace

Profile LowSpeedProfile(ProfileId id, const Spec& spec, const FrequencyWindow& w) {
  const double vmin = spec.motion.min_speed.value(), vmax = spec.motion.max_speed.value();
  const double t = LowSpeedSeconds(w);
  const std::string name = ToString(id);
  switch (id) {
    case ProfileId::kStepMinSpeed:
      return Profile::Table(name, {{0, vmin}, {t / 4, vmin}, {t / 4, 2 * vmin}, {0.6 * t, 2 * vmin}, {0.6 * t, vmin}, {t, vmin}},
                            Second(t), id);
    case ProfileId::kUnlockedStart: {
      const double mid = 0.5 * (vmin + vmax);
      return Profile::Table(name, {{0, mid}, {t, mid}}, Second(t), id);
    }
    case ProfileId::kRangeSteps: {
      // The motor's own response takes a few periods of f_vmax to follow each step.
      const double hold = std::clamp(3.0 / w.f_vmax.value(), 0.05, 1.5);
      return Profile::Table(name, {{0, vmin}, {hold, vmin}, {hold, vmax}, {2.5 * hold, vmax}, {2.5 * hold, vmin}, {4 * hold, vmin}},
                            Second(4 * hold), id);
    }
    default:
      return Profile::Table(name, {{0, vmin}, {t, vmin}}, Second(t), id);
  }
}

std::string ToString(ProfileId id) {
  for (const auto& [p, name] : kProfileNames) {
    if (p == id) return std::string(name);
  }
  return "csv";
}

std::optional<ProfileId> ProfileIdFromString(std::string_view name) {
  for (const auto& [p, text] : kProfileNames) {
    if (text == name && p != ProfileId::kCsv) return p;
  }
  return std::nullopt;
}

std::string AllowedProfileNames() {
  std::string out;
  for (const auto& [p, text] : kProfileNames) {
    if (p == ProfileId::kCsv) continue;
    if (!out.empty()) out += ", ";
    out += text;
  }
  return out;
}

std::vector<Profile> StandardProfiles(const Spec& spec, const FrequencyWindow& w) {
  std::vector<Profile> out;
  for (ProfileId id : {ProfileId::kSquare, ProfileId::kTriangle, ProfileId::kChirp}) {
    out.push_back(NamedProfile(id, spec, w));
  }
  return out;
}

Profile NamedProfile(ProfileId id, const Spec& spec, const FrequencyWindow& w) {
  const double vmin = spec.motion.min_speed.value();
  const double vmax = spec.motion.max_speed.value();
  const double span = vmax - vmin;
  // Defaults scale with the velocity bandwidth: the paper's 8 s period for a 1 Hz motor.
  const double period = std::clamp(8.0 / w.f_vmax.value(), 0.2, 60.0);
  const auto mps = [](double v) { return MetresPerSecond(v); };
  const double accel = spec.motion.max_accel.value();
  const double decel = spec.motion.max_decel.value();
  switch (id) {
    case ProfileId::kSquare:
    case ProfileId::kTriangle:
      return SquareOrTriangle(id, spec, period);
    case ProfileId::kChirp:
      if (const auto& s = spec.profiles.chirp) {
        return Profile::Chirp(s->mean, s->amplitude, s->f_start, s->f_end, s->duration);
      }
      // The amplitude keeps the chirp's end within the spec's acceleration limit.
      return Profile::Chirp(mps(vmin + 0.47 * span),
                            mps(std::min(0.33 * span, std::min(accel, decel) / (2 * kPi * w.f_vmax.value()))),
                            0.05 * w.f_vmax, w.f_vmax, Second(2.5 * period));
    case ProfileId::kStep:
      return Profile::Step(mps(vmin + span / 15), mps(vmin + 11 * span / 15), Second(period / 8),
                           Second(period / 8 + period / 2));
    case ProfileId::kRamp: {
      const double lo = vmin + 0.07 * span, hi = vmin + 0.93 * span;
      const double t1 = period / 8, t2 = t1 + (hi - lo) / accel, t3 = t2 + period / 4;
      const double t4 = t3 + (hi - lo) / decel, end = t4 + period / 4;
      return Profile::Table("ramp", {{0, lo}, {t1, lo}, {t2, hi}, {t3, hi}, {t4, lo}, {end, lo}},
                            Second(end), ProfileId::kRamp);
    }
    case ProfileId::kStop: {
      const double mid = vmin + 0.5 * span;
      const double t1 = period / 8, t2 = t1 + mid / decel, t3 = t2 + period / 8;
      const double t4 = t3 + mid / accel, end = t4 + period / 4;
      return Profile::Table("stop", {{0, mid}, {t1, mid}, {t2, 0.0}, {t3, 0.0}, {t4, mid}, {end, mid}},
                            Second(end), ProfileId::kStop);
    }
    case ProfileId::kReverse: {
      // The stop's shape, then backward at the same speed and back (the encoder's disc turns the
      // other way: its edges come as fast, the PLL reads the same magnitude).
      const double mid = vmin + 0.5 * span, hold = period / 8;
      const double t1 = hold, t2 = t1 + mid / decel, t3 = t2 + hold, t4 = t3 + mid / accel, t5 = t4 + hold;
      const double t6 = t5 + mid / decel, t7 = t6 + hold, t8 = t7 + mid / accel, end = t8 + period / 4;
      return Profile::Table("reverse",
                            {{0, mid}, {t1, mid}, {t2, 0.0}, {t3, 0.0}, {t4, -mid}, {t5, -mid}, {t6, 0.0}, {t7, 0.0},
                             {t8, mid}, {end, mid}},
                            Second(end), ProfileId::kReverse);
    }
    case ProfileId::kHoldMaxSpeed: {
      const double hold = SteadyHoldSeconds(spec, w.f_emax.value(), 1.0);
      return Profile::Table("hold-max-speed", {{0.0, vmax}, {hold, vmax}}, Second(hold), ProfileId::kHoldMaxSpeed);
    }
    case ProfileId::kStepMinSpeed:
    case ProfileId::kPhaseKickMinSpeed:
    case ProfileId::kUnlockedStart:
    case ProfileId::kRangeSteps:
      return LowSpeedProfile(id, spec, w);
    case ProfileId::kHoldMinSpeed:
    case ProfileId::kCsv:
      break;
  }
  const double hold = SteadyHoldSeconds(spec, w.f_emin.value(), 2.0);
  return Profile::Table("hold-min-speed", {{0.0, vmin}, {hold, vmin}}, Second(hold), ProfileId::kHoldMinSpeed);
}

namespace {

// One "t,v" row, or nullopt when the line is not two numbers separated by a comma.
// One number filling `field` (blanks around it allowed); strtod, not stod: a subnormal such as
// 1e-320 is a number (stod throws on underflow), an overflow comes back infinite.
// A profile CSV's bounds: 64 MiB (a million rows of two numbers fits easily), and the problems
// listed before giving up.
constexpr std::uintmax_t kMaxCsvBytes = 64u << 20;
constexpr size_t kMaxCsvProblems = 20;

std::optional<double> CsvNumber(const std::string& field) {
  const char* begin = field.c_str();
  char* end = nullptr;
  const double x = std::strtod(begin, &end);
  if (end == begin) return std::nullopt;
  if (field.find_first_not_of(" \t", static_cast<size_t>(end - begin)) != std::string::npos) return std::nullopt;
  return x;
}

std::optional<std::pair<double, double>> CsvRow(const std::string& line) {
  const size_t comma = line.find(',');
  if (comma == std::string::npos) return std::nullopt;
  const auto t = CsvNumber(line.substr(0, comma)), v = CsvNumber(line.substr(comma + 1));
  if (!t || !v) return std::nullopt;
  return std::make_pair(*t, *v);
}

// The problem with row (t, v) after `points`, or nullopt when it is acceptable.
std::optional<InputProblem> RowProblem(const std::string& where, double t, double v,
                                       const std::vector<std::pair<double, double>>& points) {
  if (!std::isfinite(t) || !std::isfinite(v) || t < 0 || t > 3600) {
    return InputProblem{where, "time out of range", fmt::format("{}", t), "0 \xE2\x89\xA4 t \xE2\x89\xA4 3600 s"};
  }
  if (v < 0 || v > 100) {
    return InputProblem{where, "speed out of range (the PLL cannot measure reversal)", fmt::format("{}", v),
                        "0 \xE2\x89\xA4 speed \xE2\x89\xA4 100 m/s"};
  }
  if (!points.empty() && t < points.back().first) {
    return InputProblem{where, "time goes backwards", fmt::format("{}", t),
                        fmt::format("\xE2\x89\xA5 {}", points.back().first)};
  }
  return std::nullopt;
}

}  // namespace

Profile ParseProfileCsv(const std::string& text, const std::string& source) {
  std::vector<InputProblem> problems;
  std::vector<std::pair<double, double>> points;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::string where = fmt::format("line {}", number);
    const auto row = CsvRow(line);
    if (!row) {
      if (points.empty() && problems.empty() && number == 1) continue;  // a header line
      problems.push_back({where, "not a 't_s,speed_m_s' row", fmt::format("\"{}\"", Printable(line, 60)),
                          "two numbers separated by a comma"});
      if (problems.size() >= kMaxCsvProblems) break;
      continue;
    }
    if (auto problem = RowProblem(where, row->first, row->second, points)) {
      problems.push_back(*problem);
      if (problems.size() >= kMaxCsvProblems) break;
      continue;
    }
    if (points.size() >= 1000000) {
      problems.push_back({where, "too many rows", "", "at most 1000000"});
      break;
    }
    points.push_back(*row);
  }
  if (problems.empty() && points.size() < 2) {
    problems.push_back({"", "needs at least two rows", fmt::format("{}", points.size()), "\xE2\x89\xA5 2 rows"});
  }
  if (problems.empty() && points.back().first <= 0.0) {
    problems.push_back({"", "the last time must be after 0", "", "> 0 s"});
  }
  if (problems.size() >= kMaxCsvProblems) {
    problems.push_back({"", fmt::format("stopped after {} problems", kMaxCsvProblems), "", ""});
  }
  if (!problems.empty()) throw InputError(source, std::move(problems));
  const double end = points.back().first;
  return Profile::Table("csv", std::move(points), Second(end));
}

Profile LoadProfileCsv(const std::string& path) {
  return ParseProfileCsv(ReadInputFile(path, kMaxCsvBytes, "profile CSV file (t_s,speed_m_s)"), Printable(path, 200));
}

}  // namespace tachopll
