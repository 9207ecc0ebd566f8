#include "spec/spec_json.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "spec/input_error.hpp"
#include "spec/json_reader.hpp"
#include "test_support.hpp"

namespace tachopll {
namespace {

using nlohmann::json;

const json kMinimal = json::parse(R"({
  "wheel": { "diameter_m": 0.185 },
  "encoder": { "holes": 38 },
  "motion": { "max_speed_m_s": 1.6, "min_speed_m_s": 0.1, "max_accel_m_s2": 0.3 },
  "motor": { "natural_frequency_hz": 1.0, "damping_ratio": 0.7 }
})");

Spec Parse(const json& j) { return ParseSpec(j.dump(), "test.json"); }

/// The problems the loader reports for `j` (empty when it loads).
std::vector<InputProblem> ProblemsOf(const json& j) {
  try {
    Parse(j);
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

bool HasProblemAt(const json& j, const std::string& path) {
  for (const InputProblem& p : ProblemsOf(j)) {
    if (p.path == path) return true;
  }
  return false;
}

json With(json j, const json::json_pointer& where, const json& value) {
  j[where] = value;
  return j;
}

}  // namespace

TEST_CASE("A minimal spec loads and takes the documented defaults") {
  const Spec s = Parse(kMinimal);
  CHECK(s.wheel.diameter.value() == 0.185);
  CHECK(s.encoder.holes == 38);
  CHECK(s.encoder.turns_per_wheel_turn == 1.0);
  CHECK(s.encoder.duty_cycle == 0.5);
  CHECK(s.motion.max_decel.value() == 0.3);  // defaults to max_accel
  CHECK_FALSE(s.motion.bandwidth.has_value());
  CHECK(s.pll.chip == "CD4046B");
  CHECK(s.pll.supply.value() == 5.0);
  CHECK(s.pll.supply_tolerance == 0.05);
  CHECK_FALSE(s.pll.phase_comparator.has_value());  // "auto"
  CHECK_FALSE(s.pll.loop_filter.has_value());
  CHECK(s.adc.bits == 12);
  CHECK(s.adc.vref.value() == 5.0);  // = supply
  CHECK(s.adc.sample_rate.value() == 100.0);
  CHECK(s.parts.resistor_series == "E24");
  CHECK(s.parts.capacitor_series == "E12");
  CHECK(s.requirements.max_error.value() == Approx(0.016));  // 1 % of max speed
  CHECK(s.requirements.max_lag.value() == 0.5);
  bool recorded = false;
  for (const DefaultUsed& d : s.defaults_used) recorded |= d.path == "adc.vref_v";
  CHECK(recorded);
}

TEST_CASE("Every sample robot in designs/ loads") {
  for (const char* name : {"pioneer-2dx", "hobby-2wd-20slot", "geared-motor-12ppr",
                           "fast-amr-500line", "infeasible-fast-loop"}) {
    INFO(name);
    const Spec s = LoadSpecFile(test::SourcePath(std::string("designs/") + name + ".json"));
    CHECK_FALSE(s.source.empty());
    CHECK_FALSE(s.name.empty());
  }
}

TEST_CASE("The Pioneer sample carries the paper's profiles exactly") {
  const Spec s = test::PioneerSpec();
  REQUIRE(s.profiles.square);
  REQUIRE(s.profiles.triangle);
  REQUIRE(s.profiles.chirp);
  CHECK(s.profiles.square->low.value() == 0.3);
  CHECK(s.profiles.square->high.value() == 1.2);
  CHECK(s.profiles.triangle->period.value() == 8.0);
  CHECK(s.profiles.chirp->f_end.value() == 1.0);
  CHECK(s.robot.wheelbase->value() == 0.33);
}

TEST_CASE("Required keys are reported by path") {
  for (const char* key : {"/wheel/diameter_m", "/encoder/holes", "/motion/max_speed_m_s",
                          "/motion/min_speed_m_s", "/motion/max_accel_m_s2",
                          "/motor/natural_frequency_hz", "/motor/damping_ratio"}) {
    INFO(key);
    json j = kMinimal;
    const json::json_pointer p(key);
    j[p.parent_pointer()].erase(p.back());
    std::string dotted = std::string(key).substr(1);
    std::replace(dotted.begin(), dotted.end(), '/', '.');
    CHECK(HasProblemAt(j, dotted));
  }
}

TEST_CASE("Ranges are enforced with the allowed range in the message") {
  struct Case {
    const char* pointer;
    json value;
  };
  const std::vector<Case> cases{
      {"/wheel/diameter_m", 0.0},        {"/wheel/diameter_m", 11.0},
      {"/encoder/holes", 0},             {"/encoder/holes", 2000000},
      {"/encoder/duty_cycle", 0.0},      {"/encoder/duty_cycle", 1.0},
      {"/encoder/turns_per_wheel_turn", 0.0}, {"/encoder/edge_jitter_s", -1e-6},
      {"/motion/max_speed_m_s", -1.0},   {"/motion/max_accel_m_s2", 0.0},
      {"/motion/bandwidth_hz", 0.0},     {"/motor/damping_ratio", 0.0},
      {"/motor/natural_frequency_hz", 1e300}, {"/pll/supply_tolerance", 0.9},
      {"/adc/bits", 0},                  {"/adc/bits", 33},
      {"/adc/sample_rate_hz", 0.0},      {"/parts/resistor_tolerance", 0.0},
      {"/requirements/max_error_m_s", 0.0}, {"/robot/wheelbase_m", 0.0}};
  for (const Case& c : cases) {
    INFO(c.pointer << " = " << c.value.dump());
    const auto problems = ProblemsOf(With(kMinimal, json::json_pointer(c.pointer), c.value));
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].got == c.value.dump());
    CHECK_FALSE(problems[0].allowed.empty());
  }
}

TEST_CASE("Types are enforced: numbers, integers, strings, objects") {
  CHECK(HasProblemAt(With(kMinimal, "/encoder/holes"_json_pointer, "38"), "encoder.holes"));
  CHECK(HasProblemAt(With(kMinimal, "/encoder/holes"_json_pointer, 38.5), "encoder.holes"));
  CHECK(HasProblemAt(With(kMinimal, "/adc"_json_pointer, json{{"bits", true}}), "adc.bits"));
  CHECK(HasProblemAt(With(kMinimal, "/pll"_json_pointer, json{{"chip", 4046}}), "pll.chip"));
  CHECK(HasProblemAt(With(kMinimal, "/wheel"_json_pointer, 0.185), "wheel"));
  CHECK(HasProblemAt(With(kMinimal, "/name"_json_pointer, 3), "name"));
  // An integral float is an integer.
  CHECK(Parse(With(kMinimal, "/encoder/holes"_json_pointer, 38.0)).encoder.holes == 38);
  // source may be a list of strings.
  CHECK(Parse(With(kMinimal, "/source"_json_pointer, json{"a", "b"})).source == "a b");
}

TEST_CASE("Cross-field rules") {
  CHECK(HasProblemAt(With(kMinimal, "/motion/min_speed_m_s"_json_pointer, 1.6),
                     "motion.min_speed_m_s"));
  json square = kMinimal;
  square["profiles"]["square"] = {{"low_m_s", 1.0}, {"high_m_s", 0.5}, {"period_s", 8},
                                  {"duration_s", 20}};
  CHECK(HasProblemAt(square, "profiles.square.low_m_s"));
  json chirp = kMinimal;
  chirp["profiles"]["chirp"] = {{"mean_m_s", 0.5}, {"amplitude_m_s", 0.6}, {"f_start_hz", 0.05},
                                {"f_end_hz", 1.0}, {"duration_s", 20}};
  CHECK(HasProblemAt(chirp, "profiles.chirp.amplitude_m_s"));
}

TEST_CASE("Front ends: 4x needs two channels, 2x and 4x need PC2, the A/B phase error is bounded") {
  CHECK(HasProblemAt(With(kMinimal, "/pll"_json_pointer, json{{"front_end", "4x"}}), "pll.front_end"));
  json two = With(kMinimal, "/encoder/channels"_json_pointer, 2);
  CHECK_FALSE(HasProblemAt(With(two, "/pll"_json_pointer, json{{"front_end", "4x"}}), "pll.front_end"));
  CHECK(HasProblemAt(With(kMinimal, "/pll"_json_pointer, json{{"front_end", "2x"}, {"phase_comparator", "PC1"}}),
                     "pll.front_end"));
  CHECK(HasProblemAt(With(kMinimal, "/pll"_json_pointer, json{{"front_end", "8x"}}), "pll.front_end"));
  CHECK(HasProblemAt(With(two, "/encoder/phase_error_deg"_json_pointer, 45), "encoder.phase_error_deg"));
  CHECK(HasProblemAt(With(kMinimal, "/encoder/channels"_json_pointer, 3), "encoder.channels"));
  const Spec s = Parse(With(two, "/pll"_json_pointer, json{{"front_end", "4x"}}));
  CHECK(s.pll.front_end == FrontEnd::k4x);
  CHECK(Multiplier(s.pll.front_end) == 4);
  CHECK(Parse(kMinimal).pll.front_end == FrontEnd::kAuto);
}

TEST_CASE("Unknown keys are rejected with a did-you-mean suggestion") {
  auto problems = ProblemsOf(With(kMinimal, "/encoder/hoels"_json_pointer, 38));
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].path == "encoder.hoels");
  CHECK_THAT(problems[0].message, Catch::Contains("did you mean \"holes\""));
  problems = ProblemsOf(With(kMinimal, "/moter"_json_pointer, json::object()));
  REQUIRE(problems.size() == 1);
  CHECK_THAT(problems[0].message, Catch::Contains("\"motor\""));
  problems = ProblemsOf(With(kMinimal, "/pll"_json_pointer, json{{"phase_comparator", "pc2"}}));
  REQUIRE(problems.size() == 1);
  CHECK_THAT(problems[0].message, Catch::Contains("\"PC2\""));
  problems = ProblemsOf(With(kMinimal, "/zzzzzz"_json_pointer, 1));
  REQUIRE(problems.size() == 1);
  CHECK_THAT(problems[0].message, !Catch::Contains("did you mean"));
}

TEST_CASE("All problems of one file are reported at once") {
  json j = kMinimal;
  j["encoder"]["holes"] = 0;
  j["wheel"]["diameter_m"] = -1;
  j["adc"] = {{"bitz", 12}};
  j["motion"]["min_speed_m_s"] = 5.0;
  CHECK(ProblemsOf(j).size() == 4);
}

TEST_CASE("Malformed, empty and non-object documents are bad input") {
  CHECK_THROWS_AS(ParseSpec("", "x.json"), InputError);
  CHECK_THROWS_AS(ParseSpec("{\"wheel\": ", "x.json"), InputError);
  CHECK_THROWS_AS(ParseSpec("[1]", "x.json"), InputError);
  try {
    ParseSpec("{\n \"a\": 1,\n}", "x.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.problems().at(0).message, Catch::Contains("line 3"));
    CHECK(e.Lines().at(0).rfind("error: x.json: ", 0) == 0);
  }
}

TEST_CASE("The error line has the contract's shape") {
  const InputProblem p{"encoder.holes", "out of range", "0", "an integer 1 \xE2\x80\xA6 1000000"};
  CHECK(p.Describe() == "encoder.holes: out of range (got 0; allowed an integer 1 \xE2\x80\xA6 1000000)");
  const InputError e("s.json", {p});
  CHECK(e.Lines().at(0) == "error: s.json: " + p.Describe());
}

TEST_CASE("Edit distance") {
  CHECK(EditDistance("holes", "hoels") == 2);
  CHECK(EditDistance("", "abc") == 3);
  CHECK(EditDistance("motor", "motor") == 0);
}


TEST_CASE("A slot sensor takes its data sheet figures, a module takes none") {
  const json slot{{"kind", "slot"},           {"led_forward_v", 1.6},    {"led_current_a", 0.02},
                  {"ctr_min", 0.05},          {"switching_time_s", 8e-6}, {"switching_load_ohm", 100}};
  const Spec s = Parse(With(kMinimal, "/encoder/sensor"_json_pointer, slot));
  CHECK(s.encoder.sensor.slot);
  CHECK(s.encoder.sensor.led_forward.value() == Approx(1.6));
  CHECK(s.encoder.sensor.led_current.value() == Approx(0.02));
  CHECK(s.encoder.sensor.ctr_min == Approx(0.05));
  CHECK(s.encoder.sensor.switching_time.value() == Approx(8e-6));
  CHECK(s.encoder.sensor.switching_load.value() == Approx(100));
  CHECK(s.encoder.sensor.emitters == 1);
  CHECK_FALSE(Parse(kMinimal).encoder.sensor.slot);
  // Every figure is required for a slot sensor, by its path.
  for (const char* key : {"led_forward_v", "led_current_a", "ctr_min", "switching_time_s", "switching_load_ohm"}) {
    json partial = slot;
    partial.erase(key);
    CHECK(HasProblemAt(With(kMinimal, "/encoder/sensor"_json_pointer, partial), std::string("encoder.sensor.") + key));
  }
  // A module takes none of them; a kind outside the two, an LED current beyond 100 mA, and two
  // emitters on a one-channel encoder are refused.
  CHECK(HasProblemAt(With(kMinimal, "/encoder/sensor"_json_pointer, json{{"kind", "module"}, {"ctr_min", 0.1}}),
                     "encoder.sensor.ctr_min"));
  CHECK(HasProblemAt(With(kMinimal, "/encoder/sensor"_json_pointer, json{{"kind", "bare"}}), "encoder.sensor.kind"));
  json hot = slot;
  hot["led_current_a"] = 0.2;
  CHECK(HasProblemAt(With(kMinimal, "/encoder/sensor"_json_pointer, hot), "encoder.sensor.led_current_a"));
  json two = slot;
  two["emitters"] = 2;
  CHECK(HasProblemAt(With(kMinimal, "/encoder/sensor"_json_pointer, two), "encoder.sensor.emitters"));
  json quad = With(With(kMinimal, "/encoder/sensor"_json_pointer, two), "/encoder/channels"_json_pointer, 2);
  CHECK(Parse(quad).encoder.sensor.emitters == 2);
}

}  // namespace tachopll
