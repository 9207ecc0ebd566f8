#include "sim/scenario.hpp"

#include <catch2/catch.hpp>

#include "chips/chip_library.hpp"
#include "design/front_end.hpp"
#include "test_support.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {

TEST_CASE("Square, triangle and chirp lock and track on the Pioneer sample") {
  const Spec s = test::PioneerSpec();
  const CircuitDesign d = DesignFrontEnd(s, *ChipLibrary::Builtin().Find("CD4046B"));
  const PllCircuit c = BuildCircuit(s, d);
  for (const Profile& p : StandardProfiles(s, ComputeFrequencyWindow(s))) {
    const ScenarioResult r = RunScenario(s, c, p, ScenarioOptions{});
    INFO(p.name() << ": " << r.pll.message);
    CHECK(r.pll.status == SimulationStatus::kReachedEnd);
    CHECK(r.pll.locked());
    CHECK(r.pll_method.metrics.correlation > 0.95);
    CHECK(r.pll_method.metrics.mean_relative_error < 0.1);
    CHECK(r.pll_method.metrics.samples == 2001);
  }
}

TEST_CASE("Baselines run on encoders of other hole counts over the same motion") {
  const Spec s = test::PioneerSpec();
  const CircuitDesign d = DesignFrontEnd(s, *ChipLibrary::Builtin().Find("CD4046B"));
  ScenarioOptions o;
  o.baseline_holes = {38, 4096};
  o.pll = false;
  const ScenarioResult r = RunScenario(s, BuildCircuit(s, d), NamedProfile("square", s, ComputeFrequencyWindow(s)), o);
  REQUIRE(r.baselines.size() == 8);
  // More holes, less M-method error (velocity.md §6: resolution C/(N·T_s)).
  const Metrics& m38 = r.baselines[0].metrics;
  const Metrics& m4096 = r.baselines[4].metrics;
  CHECK(r.baselines[0].method == "M");
  CHECK(r.baselines[4].method == "M");
  CHECK(m4096.mean_relative_error < m38.mean_relative_error / 20);
}

}  // namespace tachopll
