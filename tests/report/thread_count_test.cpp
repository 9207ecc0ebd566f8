// Issue 12: "deterministic for a given seed whatever the thread count". The front ends, the
// topologies, the E-series screen and the Monte Carlo's builds run on threads and store their
// results by index, so every output of `design` is the same bytes on 1, 2 or 3 threads (3 on a
// 2-core machine: oversubscribed, the threads finish in another order).
#include <catch2/catch.hpp>

#include "chips/chip_library.hpp"
#include "report/design_files.hpp"
#include "spec/spec_json.hpp"
#include "test_support.hpp"

namespace tachopll {

TEST_CASE("design's outputs are the same bytes on 1, 2 and 3 threads") {
  // The hobby kit tries 1x (PC1 and PC2 topologies) and 2x; 200 builds take the Monte Carlo's
  // linearised path (at 100 builds and more), whose check builds and re-runs are threaded too.
  const std::string path = test::SourcePath("designs/hobby-2wd-20slot.json");
  const Spec spec = LoadSpecFile(path);
  const nlohmann::json spec_json = nlohmann::json::parse(test::ReadFile(path));
  std::vector<std::vector<std::pair<std::string, std::string>>> outputs;
  for (int threads : {1, 2, 3}) {
    DesignOptions o;
    o.threads = threads;
    o.monte_carlo_builds = 200;
    const DesignResult r = RunDesign(spec, "hobby-2wd-20slot.json", ChipLibrary::Builtin(), o);
    REQUIRE(r.feasible);
    outputs.push_back(DesignFiles(r, spec_json, "hobby-2wd-20slot"));
  }
  REQUIRE(outputs[0].size() >= 5);
  for (size_t k = 1; k < outputs.size(); ++k) {
    REQUIRE(outputs[k].size() == outputs[0].size());
    for (size_t i = 0; i < outputs[0].size(); ++i) {
      INFO("threads " << k + 1 << ", file " << outputs[0][i].first);
      CHECK(outputs[k][i].first == outputs[0][i].first);
      CHECK(outputs[k][i].second == outputs[0][i].second);
    }
  }
}

}  // namespace tachopll
