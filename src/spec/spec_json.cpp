#include "spec/spec_json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "spec/input_error.hpp"

namespace tachopll {

using nlohmann::json;

int EditDistance(std::string_view a, std::string_view b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

namespace {

/// A numeric range with open or closed ends, described the way the error line prints it.
struct Range {
  double lo;
  bool lo_open;
  double hi;
  bool hi_open;

  bool Contains(double x) const {
    const bool above = lo_open ? x > lo : x >= lo;
    const bool below = hi_open ? x < hi : x <= hi;
    return above && below;
  }
  std::string Describe() const {
    return fmt::format("{} {} value {} {}", fmt::format("{}", lo), lo_open ? "<" : "\xE2\x89\xA4",
                       hi_open ? "<" : "\xE2\x89\xA4", fmt::format("{}", hi));
  }
};

constexpr Range Closed(double lo, double hi) { return {lo, false, hi, false}; }
constexpr Range OpenLow(double lo, double hi) { return {lo, true, hi, false}; }
constexpr Range Open(double lo, double hi) { return {lo, true, hi, true}; }

std::string JsonTypeName(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

std::string Shown(const json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

std::string Join(const std::vector<std::string>& items, std::string_view sep) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i) out += sep;
    out += items[i];
  }
  return out;
}

/// Collects every problem of one file.
class Problems {
 public:
  void Add(std::string path, std::string message, std::string got = "", std::string allowed = "") {
    list_.push_back({std::move(path), std::move(message), std::move(got), std::move(allowed)});
  }
  bool empty() const { return list_.empty(); }
  std::vector<InputProblem>& list() { return list_; }

 private:
  std::vector<InputProblem> list_;
};

/// Reads the keys of one JSON object, remembering which were consumed so that the rest can be
/// reported as unknown.
class ObjectReader {
 public:
  ObjectReader(const json* object, std::string path, Problems& problems, Spec& spec)
      : object_(object), path_(std::move(path)), problems_(problems), spec_(spec) {}

  std::string PathOf(std::string_view key) const {
    return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
  }

  /// The raw value of `key`, or nullptr when absent (or when this object itself is absent).
  const json* Get(std::string_view key) {
    known_.emplace_back(key);
    if (object_ == nullptr) return nullptr;
    auto it = object_->find(std::string(key));
    return it == object_->end() ? nullptr : &*it;
  }

  // A missing or mistyped section is reported once, not once per required key inside it.
  void Missing(std::string_view key) {
    if (object_ != nullptr) problems_.Add(PathOf(key), "required key is missing");
  }

  void Defaulted(std::string_view key, std::string value) {
    spec_.defaults_used.push_back({PathOf(key), std::move(value)});
  }

  /// A number in `range`. Absent: a problem if required, else nullopt.
  std::optional<double> Number(std::string_view key, Range range, bool required) {
    const json* v = Get(key);
    if (v == nullptr) {
      if (required) Missing(key);
      return std::nullopt;
    }
    if (!v->is_number() || v->is_boolean()) {
      problems_.Add(PathOf(key), fmt::format("must be a number, not {}", JsonTypeName(*v)),
                    Shown(*v), range.Describe());
      return std::nullopt;
    }
    const double x = v->get<double>();
    if (!std::isfinite(x) || !range.Contains(x)) {
      problems_.Add(PathOf(key), "out of range", Shown(*v), range.Describe());
      return std::nullopt;
    }
    return x;
  }

  bool Has(std::string_view key) const {
    return object_ != nullptr && object_->contains(std::string(key));
  }

  /// A number with a default that is recorded when the key is absent.
  double NumberOr(std::string_view key, Range range, double fallback, std::string_view unit) {
    if (!Has(key)) {
      known_.emplace_back(key);
      Defaulted(key, fmt::format("{}{}", fallback, unit));
      return fallback;
    }
    return Number(key, range, false).value_or(fallback);
  }

  /// An integer in [lo, hi]; integral floats (38.0) are accepted.
  std::optional<int> Integer(std::string_view key, int lo, int hi, bool required) {
    const json* v = Get(key);
    const std::string allowed = fmt::format("an integer {} \xE2\x80\xA6 {}", lo, hi);
    if (v == nullptr) {
      if (required) Missing(key);
      return std::nullopt;
    }
    if (!v->is_number() || v->is_boolean()) {
      problems_.Add(PathOf(key), fmt::format("must be an integer, not {}", JsonTypeName(*v)),
                    Shown(*v), allowed);
      return std::nullopt;
    }
    const double x = v->get<double>();
    if (std::floor(x) != x) {
      problems_.Add(PathOf(key), "must be a whole number", Shown(*v), allowed);
      return std::nullopt;
    }
    if (x < lo || x > hi) {
      problems_.Add(PathOf(key), "out of range", Shown(*v), allowed);
      return std::nullopt;
    }
    return static_cast<int>(x);
  }

  int IntegerOr(std::string_view key, int lo, int hi, int fallback) {
    if (!Has(key)) {
      known_.emplace_back(key);
      Defaulted(key, fmt::format("{}", fallback));
      return fallback;
    }
    return Integer(key, lo, hi, false).value_or(fallback);
  }

  /// A string, one of `choices` if given. Absent: the fallback, recorded as a default.
  std::string StringOr(std::string_view key, const std::vector<std::string>& choices,
                       const std::string& fallback, bool record_default = true) {
    const json* v = Get(key);
    if (v == nullptr) {
      if (record_default) Defaulted(key, fallback);
      return fallback;
    }
    const std::string allowed =
        choices.empty() ? "a string" : fmt::format("one of {}", Join(choices, ", "));
    if (!v->is_string()) {
      problems_.Add(PathOf(key), fmt::format("must be a string, not {}", JsonTypeName(*v)),
                    Shown(*v), allowed);
      return fallback;
    }
    const std::string s = v->get<std::string>();
    if (!choices.empty() && std::find(choices.begin(), choices.end(), s) == choices.end()) {
      std::string message = "unknown value";
      const std::string suggestion = Closest(s, choices);
      if (!suggestion.empty()) message += fmt::format(" (did you mean \"{}\"?)", suggestion);
      problems_.Add(PathOf(key), message, Shown(*v), allowed);
      return fallback;
    }
    return s;
  }

  /// A nested object; nullptr (and no problem) when absent, a problem when not an object.
  const json* Object(std::string_view key, bool required) {
    const json* v = Get(key);
    if (v == nullptr) {
      if (required) Missing(key);
      return nullptr;
    }
    if (!v->is_object()) {
      problems_.Add(PathOf(key), fmt::format("must be an object, not {}", JsonTypeName(*v)),
                    Shown(*v), "an object { ... }");
      return nullptr;
    }
    return v;
  }

  /// Reports every key of this object that no Get() asked for.
  void RejectUnknownKeys() {
    if (object_ == nullptr) return;
    for (auto it = object_->begin(); it != object_->end(); ++it) {
      if (std::find(known_.begin(), known_.end(), it.key()) != known_.end()) continue;
      std::string message = "unknown key";
      const std::string suggestion = Closest(it.key(), known_);
      if (!suggestion.empty()) message += fmt::format(" (did you mean \"{}\"?)", suggestion);
      problems_.Add(PathOf(it.key()), message, "",
                    known_.empty() ? "no keys" : fmt::format("keys {}", Join(known_, ", ")));
    }
  }

  const std::string& path() const { return path_; }

  static std::string Closest(const std::string& word, const std::vector<std::string>& choices) {
    std::string best;
    int best_distance = std::numeric_limits<int>::max();
    for (const std::string& c : choices) {
      int d = EditDistance(word, c);
      // Case-only differences are the most likely typo.
      std::string lower_w = word, lower_c = c;
      // Through unsigned char: tolower of a negative char (a UTF-8 byte) is undefined.
      const auto lower = [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); };
      std::transform(lower_w.begin(), lower_w.end(), lower_w.begin(), lower);
      std::transform(lower_c.begin(), lower_c.end(), lower_c.begin(), lower);
      if (lower_w == lower_c) d = 0;
      if (d < best_distance) {
        best_distance = d;
        best = c;
      }
    }
    const int limit = std::max(2, static_cast<int>(word.size()) / 3);
    return best_distance <= limit ? best : std::string();
  }

 private:
  const json* object_;
  std::string path_;
  Problems& problems_;
  Spec& spec_;
  std::vector<std::string> known_;
};

const std::vector<std::string> kSeries{"E6", "E12", "E24", "E48", "E96", "E192"};

template <typename Q>
Q As(double x) {
  return Q(x);
}

void ReadProfiles(const json* profiles_json, Problems& problems, Spec& spec) {
  ObjectReader profiles(profiles_json, "profiles", problems, spec);
  const Range speed = Closed(0.0, 100.0);
  const Range period = Closed(0.01, 1e4);
  const Range duration = Closed(0.01, 3600.0);
  if (const json* j = profiles.Object("square", false)) {
    ObjectReader r(j, "profiles.square", problems, spec);
    auto lo = r.Number("low_m_s", speed, true);
    auto hi = r.Number("high_m_s", speed, true);
    auto p = r.Number("period_s", period, true);
    auto d = r.Number("duration_s", duration, true);
    r.RejectUnknownKeys();
    if (lo && hi && *lo >= *hi) {
      problems.Add("profiles.square.low_m_s", "must be below profiles.square.high_m_s",
                   fmt::format("{}", *lo), fmt::format("< {}", *hi));
    } else if (lo && hi && p && d) {
      spec.profiles.square = SquareProfileSpec{MetresPerSecond(*lo), MetresPerSecond(*hi),
                                               Second(*p), Second(*d)};
    }
  }
  if (const json* j = profiles.Object("triangle", false)) {
    ObjectReader r(j, "profiles.triangle", problems, spec);
    auto lo = r.Number("low_m_s", speed, true);
    auto hi = r.Number("high_m_s", speed, true);
    auto p = r.Number("period_s", period, true);
    auto d = r.Number("duration_s", duration, true);
    r.RejectUnknownKeys();
    if (lo && hi && *lo >= *hi) {
      problems.Add("profiles.triangle.low_m_s", "must be below profiles.triangle.high_m_s",
                   fmt::format("{}", *lo), fmt::format("< {}", *hi));
    } else if (lo && hi && p && d) {
      spec.profiles.triangle = TriangleProfileSpec{MetresPerSecond(*lo), MetresPerSecond(*hi),
                                                   Second(*p), Second(*d)};
    }
  }
  if (const json* j = profiles.Object("chirp", false)) {
    ObjectReader r(j, "profiles.chirp", problems, spec);
    auto mean = r.Number("mean_m_s", speed, true);
    auto amp = r.Number("amplitude_m_s", speed, true);
    auto f0 = r.Number("f_start_hz", Closed(0.0, 1e4), true);
    auto f1 = r.Number("f_end_hz", Closed(0.0, 1e4), true);
    auto d = r.Number("duration_s", duration, true);
    r.RejectUnknownKeys();
    if (mean && amp && *amp > *mean) {
      problems.Add("profiles.chirp.amplitude_m_s",
                   "must not exceed profiles.chirp.mean_m_s (the PLL cannot measure reversal)",
                   fmt::format("{}", *amp), fmt::format("\xE2\x89\xA4 {}", *mean));
    } else if (mean && amp && f0 && f1 && d) {
      spec.profiles.chirp = ChirpProfileSpec{MetresPerSecond(*mean), MetresPerSecond(*amp),
                                             Hertz(*f0), Hertz(*f1), Second(*d)};
    }
  }
  profiles.RejectUnknownKeys();
}

Spec ParseDocument(const json& doc, const std::string& source) {
  Problems problems;
  Spec spec;
  if (!doc.is_object()) {
    problems.Add("", fmt::format("the spec must be a JSON object, not {}", JsonTypeName(doc)),
                 Shown(doc), "an object { \"wheel\": ..., \"encoder\": ..., ... }");
    throw InputError(source, std::move(problems.list()));
  }
  ObjectReader root(&doc, "", problems, spec);

  auto text_field = [&](std::string_view key, std::string& out) {
    const json* v = root.Get(key);
    if (v == nullptr) return;
    if (v->is_string()) {
      out = v->get<std::string>();
    } else if (v->is_array() && std::all_of(v->begin(), v->end(),
                                            [](const json& e) { return e.is_string(); })) {
      std::vector<std::string> parts;
      for (const json& e : *v) parts.push_back(e.get<std::string>());
      out = Join(parts, " ");
    } else {
      problems.Add(std::string(key), fmt::format("must be a string, not {}", JsonTypeName(*v)),
                   Shown(*v), "a string or an array of strings");
    }
  };
  text_field("name", spec.name);
  text_field("notes", spec.notes);
  text_field("source", spec.source);

  {
    ObjectReader r(root.Object("wheel", true), "wheel", problems, spec);
    if (auto d = r.Number("diameter_m", Closed(0.001, 10.0), true)) spec.wheel.diameter = Metre(*d);
    r.RejectUnknownKeys();
  }
  {
    ObjectReader r(root.Object("encoder", true), "encoder", problems, spec);
    if (auto n = r.Integer("holes", 1, 1000000, true)) spec.encoder.holes = *n;
    spec.encoder.turns_per_wheel_turn =
        r.NumberOr("turns_per_wheel_turn", Closed(0.001, 10000.0), 1.0, "");
    spec.encoder.duty_cycle = r.NumberOr("duty_cycle", Open(0.0, 1.0), 0.5, "");
    spec.encoder.edge_jitter = Second(r.NumberOr("edge_jitter_s", Closed(0.0, 1.0), 0.0, " s"));
    spec.encoder.hole_position_error_rad =
        r.NumberOr("hole_position_error_rad", Closed(0.0, 0.5), 0.0, " rad");
    r.RejectUnknownKeys();
  }
  {
    ObjectReader r(root.Object("motion", true), "motion", problems, spec);
    auto vmax = r.Number("max_speed_m_s", Closed(1e-4, 100.0), true);
    auto vmin = r.Number("min_speed_m_s", Closed(1e-6, 100.0), true);
    auto amax = r.Number("max_accel_m_s2", Closed(1e-4, 1000.0), true);
    std::optional<double> dmax;
    if (r.Get("max_decel_m_s2") != nullptr) {
      dmax = r.Number("max_decel_m_s2", Closed(1e-4, 1000.0), false);
    } else if (amax) {
      dmax = amax;
      r.Defaulted("max_decel_m_s2", fmt::format("{} m/s\xC2\xB2 (= max_accel_m_s2)", *amax));
    }
    if (r.Get("bandwidth_hz") != nullptr) {
      if (auto bw = r.Number("bandwidth_hz", Closed(1e-4, 1e5), false)) {
        spec.motion.bandwidth = Hertz(*bw);
      }
    }
    r.RejectUnknownKeys();
    if (vmin && vmax && *vmin >= *vmax) {
      problems.Add("motion.min_speed_m_s", "must be below motion.max_speed_m_s",
                   fmt::format("{}", *vmin), fmt::format("< {}", *vmax));
    }
    if (vmax) spec.motion.max_speed = MetresPerSecond(*vmax);
    if (vmin) spec.motion.min_speed = MetresPerSecond(*vmin);
    if (amax) spec.motion.max_accel = MetresPerSecond2(*amax);
    if (dmax) spec.motion.max_decel = MetresPerSecond2(*dmax);
  }
  {
    ObjectReader r(root.Object("motor", true), "motor", problems, spec);
    if (auto f = r.Number("natural_frequency_hz", Closed(1e-3, 1e4), true)) {
      spec.motor.natural_frequency = Hertz(*f);
    }
    if (auto z = r.Number("damping_ratio", OpenLow(0.0, 10.0), true)) spec.motor.damping_ratio = *z;
    r.RejectUnknownKeys();
  }
  {
    ObjectReader r(root.Object("robot", false), "robot", problems, spec);
    if (r.Get("wheelbase_m") != nullptr) {
      if (auto b = r.Number("wheelbase_m", Closed(0.01, 100.0), false)) {
        spec.robot.wheelbase = Metre(*b);
      }
    }
    r.RejectUnknownKeys();
  }
  {
    ObjectReader r(root.Object("pll", false), "pll", problems, spec);
    // The chip name is checked against datasheets/ by the chip library (it knows the list).
    spec.pll.chip = r.StringOr("chip", {}, "CD4046B");
    spec.pll.supply = Volt(r.NumberOr("supply_v", OpenLow(0.0, 50.0), 5.0, " V"));
    spec.pll.supply_tolerance = r.NumberOr("supply_tolerance", Closed(0.0, 0.5), 0.05, "");
    const std::string pc = r.StringOr("phase_comparator", {"auto", "PC1", "PC2"}, "auto");
    spec.pll.phase_comparator = pc == "PC1"   ? PhaseComparatorChoice::kPc1
                                : pc == "PC2" ? PhaseComparatorChoice::kPc2
                                              : PhaseComparatorChoice::kAuto;
    const std::string lf = r.StringOr("loop_filter", {"auto", "rc", "lag-lead"}, "auto");
    spec.pll.loop_filter = lf == "rc"         ? LoopFilterChoice::kRc
                           : lf == "lag-lead" ? LoopFilterChoice::kLagLead
                                              : LoopFilterChoice::kAuto;
    r.RejectUnknownKeys();
  }
  {
    ObjectReader r(root.Object("adc", false), "adc", problems, spec);
    spec.adc.bits = r.IntegerOr("bits", 1, 32, 12);
    if (r.Get("vref_v") != nullptr) {
      spec.adc.vref = Volt(r.Number("vref_v", OpenLow(0.0, 50.0), false).value_or(5.0));
    } else {
      spec.adc.vref = spec.pll.supply;
      r.Defaulted("vref_v", fmt::format("{} V (= pll.supply_v)", spec.pll.supply.value()));
    }
    spec.adc.sample_rate = Hertz(r.NumberOr("sample_rate_hz", Closed(0.1, 1e7), 100.0, " Hz"));
    r.RejectUnknownKeys();
  }
  {
    ObjectReader r(root.Object("parts", false), "parts", problems, spec);
    spec.parts.resistor_series = r.StringOr("resistor_series", kSeries, "E24");
    spec.parts.resistor_tolerance =
        r.NumberOr("resistor_tolerance", OpenLow(0.0, 0.5), 0.01, "");
    spec.parts.capacitor_series = r.StringOr("capacitor_series", kSeries, "E12");
    spec.parts.capacitor_tolerance =
        r.NumberOr("capacitor_tolerance", OpenLow(0.0, 0.5), 0.05, "");
    r.RejectUnknownKeys();
  }
  {
    ObjectReader r(root.Object("requirements", false), "requirements", problems, spec);
    const double fallback_error = 0.01 * spec.motion.max_speed.value();
    if (r.Get("max_error_m_s") != nullptr) {
      spec.requirements.max_error = MetresPerSecond(
          r.Number("max_error_m_s", OpenLow(0.0, 100.0), false).value_or(fallback_error));
    } else {
      spec.requirements.max_error = MetresPerSecond(fallback_error);
      r.Defaulted("max_error_m_s",
                  fmt::format("{:.4g} m/s (1 % of motion.max_speed_m_s)", fallback_error));
    }
    spec.requirements.max_lag = Second(r.NumberOr("max_lag_s", OpenLow(0.0, 1000.0), 0.5, " s"));
    r.RejectUnknownKeys();
  }
  ReadProfiles(root.Object("profiles", false), problems, spec);
  root.RejectUnknownKeys();

  if (!problems.empty()) throw InputError(source, std::move(problems.list()));
  return spec;
}

std::pair<int, int> LineAndColumn(std::string_view text, size_t byte) {
  int line = 1, column = 1;
  for (size_t i = 0; i < std::min(byte, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

}  // namespace

Spec ParseSpec(std::string_view text, const std::string& source) {
  if (std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); })) {
    throw InputError(source, {{"", "the file is empty", "", "a JSON object"}});
  }
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::out_of_range& e) {
    // A number too large for a double ("1e99999") is reported by the parser as out of range.
    throw InputError(source, {{"", std::string("malformed JSON: ") + e.what(), "", "numbers within ±1.8e308"}});
  } catch (const json::parse_error& e) {
    const auto [line, column] = LineAndColumn(text, e.byte == 0 ? 0 : e.byte - 1);
    std::string what = e.what();
    const size_t colon = what.rfind(": ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw InputError(source, {{"", fmt::format("malformed JSON at line {}, column {}: {}", line,
                                               column, what),
                               "", ""}});
  } catch (const json::exception& e) {
    throw InputError(source, {{"", std::string("malformed JSON: ") + e.what(), "", "a JSON object"}});
  }
  return ParseDocument(doc, source);
}

Spec LoadSpecFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    throw InputError(path, {{"", "no such file", "", "a path to a spec JSON file"}});
  }
  if (fs::is_directory(status)) {
    throw InputError(path, {{"", "is a directory, not a spec file", "", "a JSON file"}});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, {{"", "cannot be opened for reading", "", ""}});
  constexpr std::uintmax_t kMaxBytes = 16u << 20;
  if (fs::is_regular_file(status) && fs::file_size(path, ec) > kMaxBytes) {
    throw InputError(path, {{"", "is too large for a spec", "", "at most 16 MiB"}});
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return ParseSpec(buffer.str(), path);
}

}  // namespace tachopll
