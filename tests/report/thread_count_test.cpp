// Issue 12: "deterministic for a given seed whatever the thread count". A candidate's runs, the
// E-series screen's sets, the validation's runs and the Monte Carlo's builds run on threads (ParallelFor gives each
// thread a fixed set of indices, ParallelForInOrder the next one free); every result is stored by
// its index, so the outputs must be the same bytes on any thread count. What this catches: a stage whose result depends on how
// the work was split (a shared accumulator, a "best so far" read across threads, a data race).
#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

#include "chips/chip_library.hpp"
#include "report/design_files.hpp"
#include "spec/spec_json.hpp"
#include "test_support.hpp"

namespace tachopll {

namespace {

// Every output of `design` on `threads` threads.
std::vector<std::pair<std::string, std::string>> Outputs(const Spec& spec, const nlohmann::json& spec_json, int threads) {
  DesignOptions o;
  o.threads = threads;
  o.monte_carlo_builds = 200;
  const DesignResult r = RunDesign(spec, "hobby-2wd-20slot.json", ChipLibrary::Builtin(), o);
  REQUIRE(r.feasible);
  return DesignFiles(r, spec_json, "hobby-2wd-20slot");
}

// "" when every run's outputs equal the first run's, else the first run and file that differ.
std::string FirstDifference(const std::vector<std::vector<std::pair<std::string, std::string>>>& outputs) {
  for (size_t k = 1; k < outputs.size(); ++k) {
    if (outputs[k].size() != outputs[0].size()) return "run " + std::to_string(k) + ": another file count";
    for (size_t i = 0; i < outputs[0].size(); ++i) {
      if (outputs[k][i] != outputs[0][i]) return "run " + std::to_string(k) + ": " + outputs[0][i].first;
    }
  }
  return "";
}

}  // namespace

TEST_CASE("design's outputs are the same bytes on 1 to 4 threads") {
  // 200 builds take the Monte Carlo's linearised path (at 100 builds and more), whose check
  // builds and re-runs are threaded too.
  const std::string path = test::SourcePath("designs/hobby-2wd-20slot.json");
  const Spec spec = LoadSpecFile(path);
  const nlohmann::json spec_json = nlohmann::json::parse(test::ReadFile(path));
  // One front end (PC1 and PC2 topologies, each candidate's runs side by side): 1, 2 and 3
  // threads split the search three ways.
  Spec one = spec;
  one.pll.front_end = FrontEnd::k1x;
  const std::vector<std::vector<std::pair<std::string, std::string>>> split{
      Outputs(one, spec_json, 1), Outputs(one, spec_json, 2), Outputs(one, spec_json, 3)};
  CHECK(split[0].size() >= 5);  // design.json, report.md, report.html, bom.csv, netlist.cir, plots
  CHECK(FirstDifference(split) == "");
  // Both front ends (1x then 2x, each on all the threads): 1 thread, and 4.
  std::vector<std::vector<std::pair<std::string, std::string>>> outputs;
  for (int threads : {1, 4}) {
    outputs.push_back(Outputs(spec, spec_json, threads));
  }
  CHECK(FirstDifference(outputs) == "");
}

}  // namespace tachopll
