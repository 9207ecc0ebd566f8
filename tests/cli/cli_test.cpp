// End-to-end tests of the tachopll binary: exit codes, messages, JSON output.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/cli_support.hpp"
#include "test_support.hpp"

namespace tachopll {
namespace {

using test::RunResult;

RunResult Run(const std::string& args) { return test::RunTachopll(args); }

int CountLines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace

TEST_CASE("check on the Pioneer sample: feasible, the window, exit 0") {
  const RunResult r = Run("check designs/pioneer-2dx.json");
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK_THAT(r.out, Catch::Contains("verdict: feasible"));
  CHECK_THAT(r.out, Catch::Contains("13.1 Hz"));  // f_emin = 38·0.2/(π·0.185)
  CHECK_THAT(r.out, Catch::Contains("1.01 Hz"));
}

TEST_CASE("check --map writes the feasibility maps with the infeasible spec's remedy drawn, and takes one spec") {
  const auto dir = test::ScratchDir("map");
  const std::string out = (dir / "map.svg").string();
  const RunResult r = Run("check designs/pioneer-2dx-5v.json --map " + out);
  CHECK(r.exit_code == 1);  // the 5 V Pioneer is infeasible: its remedy (the lowest speed) is drawn
  CHECK_THAT(r.err, Catch::Contains("wrote"));
  const std::string svg = test::ReadFile(out);
  CHECK_THAT(svg, Catch::Contains("this spec"));
  CHECK_THAT(svg, Catch::Contains("remedy"));
  CHECK_THAT(svg, Catch::Contains("VCO_IN leaves the chip's usable range"));
  const RunResult two = Run("check designs/pioneer-2dx.json designs/hobby-2wd-20slot.json --map " + out);
  CHECK(two.exit_code == 2);
  CHECK_THAT(two.err, Catch::Contains("--map takes one SPEC"));
}

TEST_CASE("check --json prints the contract's keys") {
  const RunResult r = Run("check designs/pioneer-2dx.json --json");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j.at("feasible").get<bool>());
  CHECK(j.at("reasons").is_array());
  for (const char* key : {"f_emin_hz", "f_emax_hz", "f_vmax_hz", "f_c_min_hz", "f_c_max_hz"}) {
    INFO(key);
    CHECK(j.at("bounds").at(key).is_number());
  }
  CHECK(j["bounds"]["f_emin_hz"].get<double>() == Approx(38 * 0.2 / (3.14159265358979 * 0.185)).epsilon(1e-9));
}

TEST_CASE("The infeasible sample exits 1 with a computed remedy") {
  const RunResult r = Run("check designs/infeasible-fast-loop.json");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Contains("INFEASIBLE"));
  CHECK_THAT(r.out, Catch::Contains("at least 18 holes"));
  const RunResult j = Run("check designs/infeasible-fast-loop.json --json");
  CHECK(j.exit_code == 1);
  const nlohmann::json doc = nlohmann::json::parse(j.out);
  CHECK_FALSE(doc["feasible"].get<bool>());
  CHECK(doc["remedies"].size() >= 4);
}

TEST_CASE("Every feasible sample robot checks feasible") {
  for (const char* name : {"pioneer-2dx", "hobby-2wd-20slot", "geared-motor-12ppr",
                           "fast-amr-500line"}) {
    INFO(name);
    CHECK(Run(std::string("check designs/") + name + ".json").exit_code == 0);
  }
}

TEST_CASE("Several specs give one summary line each, and the worst exit code") {
  const RunResult ok = Run("check designs/pioneer-2dx.json designs/hobby-2wd-20slot.json");
  CHECK(ok.exit_code == 0);
  CHECK(CountLines(ok.out) == 2);
  const RunResult mixed = Run("check designs/pioneer-2dx.json designs/infeasible-fast-loop.json");
  CHECK(mixed.exit_code == 1);
  CHECK(CountLines(mixed.out) == 2);
  const RunResult bad =
      Run("check designs/pioneer-2dx.json tests/data/bad/holes-zero.json designs/infeasible-fast-loop.json");
  CHECK(bad.exit_code == 2);
  CHECK(CountLines(bad.out) == 3);
  CHECK_THAT(bad.err, Catch::Contains("encoder.holes"));
  const RunResult json = Run("check designs/pioneer-2dx.json tests/data/bad/holes-zero.json --json");
  CHECK(json.exit_code == 2);
  CHECK(nlohmann::json::parse(json.out).size() == 2);
}

TEST_CASE("Bad inputs exit 2 with one line per problem naming the field") {
  struct Case {
    const char* file;
    const char* field;  // what the message must name
  };
  const std::vector<Case> cases{
      {"tests/data/bad/malformed.json", "line 2, column"},
      {"tests/data/bad/empty.json", "empty"},
      {"tests/data/bad/whitespace-only.json", "empty"},
      {"tests/data/bad/does-not-exist.json", "no such file"},
      {"tests/data/bad", "is a directory"},
      {"tests/data/bad/not-an-object.json", "JSON object"},
      {"tests/data/bad/holes-string.json", "encoder.holes"},
      {"tests/data/bad/holes-fractional.json", "encoder.holes"},
      {"tests/data/bad/holes-zero.json", "encoder.holes"},
      {"tests/data/bad/holes-huge.json", "encoder.holes"},
      {"tests/data/bad/diameter-zero.json", "wheel.diameter_m"},
      {"tests/data/bad/diameter-tiny.json", "wheel.diameter_m"},
      {"tests/data/bad/speed-negative.json", "motion.min_speed_m_s"},
      {"tests/data/bad/min-above-max.json", "motion.min_speed_m_s"},
      {"tests/data/bad/duty-one.json", "encoder.duty_cycle"},
      {"tests/data/bad/unknown-key.json", "encoder.hoels"},
      {"tests/data/bad/unknown-section.json", "did you mean \"encoder\""},
      {"tests/data/bad/unknown-chip.json", "pll.chip"},
      {"tests/data/bad/supply-too-high.json", "pll.supply_v"},
      {"tests/data/bad/supply-corner.json", "pll.supply_v"},
      {"tests/data/bad/hc-supply.json", "TIHC"},
      {"tests/data/bad/missing-motor.json", "motor: required key is missing"},
      {"tests/data/bad/null-value.json", "adc.bits"},
      {"tests/data/bad/bits-bool.json", "adc.bits"},
      {"tests/data/bad/bad-phase-comparator.json", "pll.phase_comparator"},
      {"tests/data/bad/bad-series.json", "parts.resistor_series"},
      {"tests/data/bad/profile-low-above-high.json", "profiles.square.low_m_s"},
      {"tests/data/bad/wheel-not-object.json", "wheel: must be an object"},
      {"tests/data/bad/chirp-reverses.json", "profiles.chirp.amplitude_m_s"},
  };
  for (const Case& c : cases) {
    INFO(c.file);
    const RunResult r = Run(std::string("check ") + c.file);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Contains(c.field));
    CHECK_THAT(r.err, Catch::StartsWith("error: "));
    // One line per problem, each in the contract's shape.
    for (size_t pos = 0; pos < r.err.size();) {
      const size_t end = r.err.find('\n', pos);
      CHECK(r.err.compare(pos, 7, "error: ") == 0);
      pos = end == std::string::npos ? r.err.size() : end + 1;
    }
  }
}

TEST_CASE("Usage: help, version, unknown commands and options") {
  CHECK(Run("--help").exit_code == 0);
  CHECK_THAT(Run("--help").out, Catch::Contains("check SPEC"));
  CHECK(Run("check --help").exit_code == 0);
  CHECK_THAT(Run("--version").out, Catch::StartsWith("tachopll "));
  CHECK(Run("").exit_code == 2);
  CHECK(Run("frobnicate").exit_code == 2);
  CHECK(Run("check").exit_code == 2);
  CHECK(Run("check designs/pioneer-2dx.json --jsn").exit_code == 2);
  CHECK_THAT(Run("check designs/pioneer-2dx.json --jsn").err, Catch::Contains("--jsn"));
}

}  // namespace tachopll

namespace tachopll {

TEST_CASE("compare --json: the robot's own disc always runs, T both ways, and the method table says what to build") {
  // The committed hobby-kit design (20 holes) with --holes 128 only: its own 20 holes are added.
  const RunResult r = Run("compare reports/hobby-2wd-20slot/design.json --holes 128 --json");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  int own = 0, fine = 0, last = 0;
  for (const auto& row : j.at("rows")) {
    own += row.at("holes") == 20 && row.at("method") == "T";
    fine += row.at("holes") == 128 && row.at("method") == "M";
    last += row.at("method") == "T-last";
  }
  CHECK(own == 3);  // square, triangle, chirp
  CHECK(fine == 3);
  CHECK(last == 6);
  const nlohmann::json& m = j.at("methods");
  CHECK(m.at("profiles") == nlohmann::json({"square", "triangle", "chirp"}));
  const nlohmann::json& first = m.at("rows").at(0);
  CHECK(first.at("method") == "PLL");
  CHECK(first.at("chosen") == true);
  CHECK(first.at("parts").get<int>() > 20);  // the whole board, counted from BuildBoard
  bool capture = false;
  for (const auto& row : m.at("rows")) {
    if (row.at("method") == "T" && row.at("holes") == 20) {
      capture = true;
      CHECK(row.at("same_disc") == true);
      CHECK(row.at("parts") == 3);
    }
    if (row.at("holes") == 128) CHECK(row.at("same_disc") == false);
  }
  CHECK(capture);
  CHECK_FALSE(m.at("recommended").get<std::string>().empty());
  CHECK_FALSE(m.at("reason").get<std::string>().empty());
}

}  // namespace tachopll

namespace tachopll {
namespace {

// compare --json's mean relative error of one row on one profile (NaN when absent).
double RelError(const nlohmann::json& j, const std::string& profile, const std::string& method, int holes,
                const std::string& front_end = "") {
  for (const auto& row : j.at("rows")) {
    if (row.at("profile") != profile || row.at("method") != method || row.at("holes") != holes) continue;
    if (method == "PLL" && row.at("front_end") != front_end) continue;
    return row.at("mean_relative_error").get<double>();
  }
  return NAN;
}

}  // namespace

TEST_CASE("Issue 14 targets on a perfect two-channel Pioneer disc: 2x beats M-4096 on square and triangle, 4x beats M-4096 and T on all three") {
  const RunResult r = Run("compare tests/data/targets/pioneer-perfect-2ch.json --holes 4096 --json");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* p : {"square", "triangle", "chirp"}) {
    INFO(p);
    const double x4 = RelError(j, p, "PLL", 38, "4x"), x2 = RelError(j, p, "PLL", 38, "2x");
    const double m4096 = RelError(j, p, "M", 4096);
    CHECK(x4 < m4096);
    CHECK(x4 < RelError(j, p, "T", 38));
    CHECK(x4 < RelError(j, p, "T-last", 38));
    if (std::string(p) != "chirp") CHECK(x2 < m4096);
  }
  CHECK(j.at("methods").at("recommended") == "PLL 4x");
}

TEST_CASE("Issue 14 target on a 45 % duty Pioneer disc: the chosen front end scores no worse than 1x, and T by the last interval collapses") {
  const RunResult r = Run("compare tests/data/targets/pioneer-duty45.json --holes 4096 --json");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  double chosen = NAN, one = NAN, last = NAN, full = NAN;
  for (const auto& row : j.at("methods").at("rows")) {
    if (row.at("holes") != 38) continue;
    if (row.at("method") == "PLL" && row.at("chosen") == true) chosen = row.at("score").get<double>();
    if (row.at("method") == "PLL" && row.at("front_end") == "1x") one = row.at("score").get<double>();
    if (row.at("method") == "T-last") last = row.at("score").get<double>();
    if (row.at("method") == "T") full = row.at("score").get<double>();
  }
  CHECK(chosen <= one);
  // 1/(2·0.45) and 1/(2·0.55): alternate readings +11 % and −9 %, about 10 % on average.
  CHECK(last == Approx(0.10).margin(0.01));
  CHECK(full < 0.02);
}

}  // namespace tachopll
