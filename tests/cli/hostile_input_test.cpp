// The command line against careless and hostile input (issue 15): every case gets its documented
// exit code and a message naming the file, field or flag; nothing crashes, hangs or writes half.
#include <algorithm>
#include <catch2/catch.hpp>
#include <functional>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/cli_support.hpp"
#include "test_support.hpp"

namespace tachopll {
namespace fs = std::filesystem;
using test::RunTachopll;

namespace {

// A copy of a sample spec with `edit` applied, written into `dir`.
std::string EditedSpec(const fs::path& dir, const std::string& sample, const std::string& name,
                       const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = nlohmann::json::parse(test::ReadFile(test::SourcePath("designs/" + sample + ".json")));
  edit(j);
  const std::string path = (dir / name).string();
  test::WriteFile(path, j.dump(2));
  return path;
}

}  // namespace

TEST_CASE("Hostile JSON: deep nesting and duplicate keys are bad input, never a crash") {
  for (const char* file : {"deep-array-100k.json", "deep-in-string-place.json"}) {
    for (const char* command : {"check", "simulate"}) {
      INFO(command << " " << file);
      const auto r = RunTachopll(std::string(command) + " tests/data/fuzz-regressions/" + file);
      CHECK(r.exit_code == 2);
      CHECK_THAT(r.err, Catch::Contains("nested deeper than 64 levels"));
    }
  }
  for (const char* file : {"design-deep-in-components.json", "design-deep-in-spec.json"}) {
    INFO(file);
    const auto r = RunTachopll(std::string("simulate tests/data/fuzz-regressions/") + file);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("nested deeper than 64 levels"));
  }
  const auto dup = RunTachopll("check tests/data/fuzz-regressions/duplicate-key.json");
  CHECK(dup.exit_code == 2);
  CHECK_THAT(dup.err, Catch::Contains("encoder.holes: duplicate key (first on line 1, again on line 2)"));
}

TEST_CASE("Hostile files: names that are not UTF-8, pipes, directories") {
  const auto name = RunTachopll("check \"$(printf 'x\\377y')\".json");
  CHECK(name.exit_code == 2);
  CHECK_THAT(name.err, Catch::Contains("x\\xFFy.json: no such file"));
  const auto pipe = RunTachopll("check /dev/stdin < designs/pioneer-2dx.json");
  CHECK(pipe.exit_code == 0);
  CHECK_THAT(pipe.out, Catch::Contains("verdict: feasible"));
  // A file past the size limit is refused before it is read (a sparse 65 MiB file).
  const fs::path scratch = test::ScratchDir("big");
  const std::string big = (scratch / "big.json").string();
  fs::resize_file((test::WriteFile(big, "{"), big), 65u << 20);
  const auto huge = RunTachopll("simulate " + big);
  CHECK(huge.exit_code == 2);
  CHECK_THAT(huge.err, Catch::Contains("is too large for a spec or design JSON file (allowed at most 64 MiB)"));
  fs::remove_all(scratch);
  const auto dir = RunTachopll("check designs");
  CHECK(dir.exit_code == 2);
  CHECK_THAT(dir.err, Catch::Contains("designs: is a directory"));
}

TEST_CASE("I/O failures have their own exit code and are found before the work") {
  const fs::path scratch = test::ScratchDir("io");
  const auto full = RunTachopll("check designs/pioneer-2dx.json > /dev/full");
  CHECK(full.exit_code == 4);
  CHECK_THAT(full.err, Catch::Contains("cannot write to standard output"));
  test::WriteFile((scratch / "afile").string(), "x");
  const auto onto_file = RunTachopll("design designs/pioneer-2dx.json --out " + (scratch / "afile").string());
  CHECK(onto_file.exit_code == 2);
  CHECK_THAT(onto_file.err, Catch::Contains("exists and is not a directory"));
  const auto proc = RunTachopll("design designs/infeasible-fast-loop.json --out /proc/tachopll-no/out");
  CHECK(proc.exit_code == 4);
  const auto csv = RunTachopll("simulate reports/hobby-2wd-20slot/design.json --csv " + (scratch / "no" / "x.csv").string());
  CHECK(csv.exit_code == 4);
  CHECK_THAT(csv.err, Catch::Contains("does not exist"));
  // A second run into a directory another run is writing is refused at once: flock(1) holds the
  // lock file as a running design would.
  const std::string lock = (scratch / ".held.lock").string();
  const auto refused = test::RunShell("flock " + lock + " " + TACHOPLL_BINARY +
                                      " design designs/infeasible-fast-loop.json --out " + (scratch / "held").string());
  CHECK(refused.exit_code == 4);
  CHECK_THAT(refused.err, Catch::Contains("another tachopll run is writing it"));
  CHECK_FALSE(fs::exists(scratch / "held"));
  fs::remove_all(scratch);
}

TEST_CASE("A rerun leaves no stale file, and spec text cannot inject Markdown") {
  const fs::path scratch = test::ScratchDir("rerun");
  fs::create_directories(scratch / "out");
  for (const char* f : {"bom.csv", "netlist.cir", "transient_square.svg"}) test::WriteFile((scratch / "out" / f).string(), "old");
  const std::string spec = EditedSpec(scratch, "infeasible-fast-loop", "evil.json", [](nlohmann::json& j) {
    j["name"] = "Evil\n# Injected heading | cell ![img](x)";
  });
  const auto r = RunTachopll("design " + spec + " --out " + (scratch / "out").string());
  CHECK(r.exit_code == 1);
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(scratch / "out")) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  CHECK(files == std::vector<std::string>{"design.json", "feasibility_map.svg", "report.html", "report.md", "window.svg"});
  const std::string md = test::ReadFile((scratch / "out" / "report.md").string());
  CHECK(md.find("\n# Injected") == std::string::npos);
  CHECK_THAT(md, Catch::StartsWith("# Evil \\# Injected heading \\| cell \\!\\[img\\](x)"));
  const std::string html = test::ReadFile((scratch / "out" / "report.html").string());
  CHECK_THAT(html, Catch::Contains("<h1>Evil # Injected heading | cell ![img](x)"));
  fs::remove_all(scratch);
}

TEST_CASE("The work budget refuses what would run for minutes, before any work, naming the field") {
  const fs::path scratch = test::ScratchDir("budget");
  const std::string fast_adc = EditedSpec(scratch, "hobby-2wd-20slot", "adc.json",
                                          [](nlohmann::json& j) { j["adc"]["sample_rate_hz"] = 1e5; });
  const auto design = RunTachopll("design " + fast_adc + " --out " + (scratch / "out").string());
  CHECK(design.exit_code == 2);
  CHECK_THAT(design.err, Catch::Contains("adc.sample_rate_hz: design would simulate about"));
  CHECK_FALSE(fs::exists(scratch / "out"));
  // check says so as a warning (the spec itself is feasible).
  const auto check = RunTachopll("check " + fast_adc);
  CHECK(check.exit_code == 0);
  CHECK_THAT(check.out, Catch::Contains("design would refuse it"));
  const std::string tiny = EditedSpec(scratch, "hobby-2wd-20slot", "tiny.json",
                                      [](nlohmann::json& j) { j["wheel"]["diameter_m"] = 0.001; });
  // A 1 mm wheel: the design's own runs fit the budget, but the validation's M method on its
  // 4096-count reference encoder would need 149 M edges on the square: refused before the search.
  const auto tiny_design = RunTachopll("design " + tiny + " --out " + (scratch / "out").string());
  CHECK(tiny_design.exit_code == 2);
  CHECK_THAT(tiny_design.err, Catch::Contains("profiles: the 45.9 s square baseline (the validation's M method on a "
                                              "4096-count reference encoder) run would need about 149 million"));
  CHECK_FALSE(fs::exists(scratch / "out"));
  // 10 kHz ADC with a 1000 s lag allowance: the samples' work (100 s measured, stop 29).
  const std::string adc10k = EditedSpec(scratch, "hobby-2wd-20slot", "adc10k.json", [](nlohmann::json& j) {
    j["adc"]["sample_rate_hz"] = 1e4;
    j["requirements"]["max_lag_s"] = 1000;
  });
  const auto adc_design = RunTachopll("design " + adc10k + " --out " + (scratch / "out").string());
  CHECK(adc_design.exit_code == 2);
  CHECK_THAT(adc_design.err, Catch::Contains("adc.sample_rate_hz: design would simulate about"));
  fs::remove_all(scratch);
}

TEST_CASE("simulate: no empty runs, no profile below the lowest speed, subnormal CSV numbers are numbers") {
  const fs::path scratch = test::ScratchDir("sim");
  const std::string design = "reports/hobby-2wd-20slot/design.json";
  const auto tiny = RunTachopll("simulate " + design + " --profile step --duration 1e-9");
  CHECK(tiny.exit_code == 2);
  CHECK_THAT(tiny.err, Catch::Contains("fewer than two ADC samples"));
  test::WriteFile((scratch / "still.csv").string(), "0,0\n5,0\n");
  const auto still = RunTachopll("simulate " + design + " --profile " + (scratch / "still.csv").string());
  CHECK(still.exit_code == 2);
  CHECK_THAT(still.err, Catch::Contains("never reaches motion.min_speed_m_s"));
  test::WriteFile((scratch / "sub.csv").string(), "0,0.3\n1,1e-320\n2,0.3\n");
  const auto sub = RunTachopll("simulate " + design + " --profile " + (scratch / "sub.csv").string());
  CHECK(sub.exit_code == 0);
  // A pin-10 readout needs its load resistor (the 4000B source follower's).
  nlohmann::json pin10 = nlohmann::json::parse(test::ReadFile(test::SourcePath(design)));
  pin10["pll"]["readout"] = "pin10";
  test::WriteFile((scratch / "pin10.json").string(), pin10.dump());
  const auto no_rs = RunTachopll("simulate " + (scratch / "pin10.json").string());
  CHECK(no_rs.exit_code == 2);
  CHECK_THAT(no_rs.err, Catch::Contains("components.RS: required for the pin 10 readout"));
  const auto bad_seed = RunTachopll("simulate " + design + " --seed 1.7");
  CHECK(bad_seed.exit_code == 2);
  CHECK_THAT(bad_seed.err, Catch::Contains("--seed 1.7: not an integer"));
  fs::remove_all(scratch);
}

}  // namespace tachopll
