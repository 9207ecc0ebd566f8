#include "sim/scenario.hpp"

#include <catch2/catch.hpp>

#include "chips/chip_library.hpp"
#include "design/front_end.hpp"
#include "test_support.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {

TEST_CASE("Square, triangle and chirp lock and track on the Pioneer sample") {
  const SpecDesign sd = DesignForSpec(test::PioneerSpec(), *ChipLibrary::Builtin().Find("CD4046B"));
  const Spec& s = sd.spec;
  const CircuitDesign& d = sd.design;
  const PllCircuit c = BuildCircuit(s, d);
  const Experiment e(s, StandardProfiles(s, ComputeFrequencyWindow(s)), 1);
  for (const ScenarioResult& r : RunScenarios(e, c, ScenarioOptions{})) {
    INFO(r.profile << ": " << r.pll.message);
    CHECK(r.pll.status == SimulationStatus::kReachedEnd);
    CHECK(r.pll.locked());
    CHECK(r.pll_method.metrics.correlation > 0.95);
    CHECK(r.pll_method.metrics.mean_relative_error < 0.1);
    CHECK(r.pll_method.metrics.samples == 2001);
  }
}

TEST_CASE("Baselines run on encoders of other hole counts over the same motion") {
  const SpecDesign sd = DesignForSpec(test::PioneerSpec(), *ChipLibrary::Builtin().Find("CD4046B"));
  const Spec& s = sd.spec;
  const CircuitDesign& d = sd.design;
  ScenarioOptions o;
  o.baseline_holes = {38, 4096};
  o.pll = false;
  const Experiment e(s, {NamedProfile(ProfileId::kSquare, s, ComputeFrequencyWindow(s))}, 1);
  const ScenarioResult r = RunScenario(e, 0, BuildCircuit(s, d), o);
  // M, T (full cycle), T-last, M/T, tracking PLL per hole count.
  REQUIRE(r.baselines.size() == 10);
  // More holes, less M-method error (velocity.md §6: resolution C/(N·T_s)).
  const Metrics& m38 = r.baselines[0].metrics;
  const Metrics& m4096 = r.baselines[5].metrics;
  CHECK(r.baselines[0].method == "M");
  CHECK(r.baselines[2].method == "T-last");
  CHECK(r.baselines[5].method == "M");
  CHECK(m4096.mean_relative_error < m38.mean_relative_error / 20);
}

TEST_CASE("A scenario's PLL metrics are the experiment's own score of the same run") {
  const SpecDesign sd = DesignForSpec(test::PioneerSpec(), *ChipLibrary::Builtin().Find("CD4046B"));
  const Spec& s = sd.spec;
  const CircuitDesign& d = sd.design;
  const PllCircuit c = BuildCircuit(s, d);
  const Experiment e(s, StandardProfiles(s, ComputeFrequencyWindow(s)), 7);
  const ScenarioResult r = RunScenario(e, 1, c, ScenarioOptions{});
  const ProfileScore direct = e.RunAndScore(c, 1);
  CHECK(r.id == ProfileId::kTriangle);
  CHECK(r.pll_method.metrics.rmse_m_s == direct.metrics.rmse_m_s);
  CHECK(r.pll_method.metrics.lag_s == direct.metrics.lag_s);
  CHECK(r.warmup_s == -e.at(1).t_begin);
  // The warm-up depends on the profile only: 30 SIG periods at r(0) = 0.2 m/s (13.1 Hz per
  // pulse per hole: 26.3 Hz behind the 2x front end the design chose), in [1, 10] s.
  REQUIRE(s.pll.front_end == FrontEnd::k2x);
  CHECK(r.warmup_s == Approx(30.0 / (2 * 0.2 * 38 / (kPi * 0.185))));
}

}  // namespace tachopll

namespace tachopll {

TEST_CASE("The phase kick's edges run to the end of the record, the kicked and the plain alike") {
  // The kick shifts every later edge a quarter period early; without edges generated past t_end
  // the kicked run would see none in its last quarter period and its reading would fall there.
  const Spec s = test::PioneerSpec();
  const FrequencyWindow w = ComputeFrequencyWindow(s);
  const Experiment e(s, {NamedProfile(ProfileId::kPhaseKickMinSpeed, s, w)}, 42);
  const PreparedProfile& q = e.at(0);
  const double period = 1.0 / q.initial_frequency_hz;
  REQUIRE(q.kick_s > 0);
  CHECK(q.KickShiftS() == Approx(0.25 * period));
  CHECK(q.edges.back().t <= q.t_end);
  CHECK(q.edges.back().t > q.t_end - 0.5 * period);
  CHECK(q.unkicked_edges.back().t <= q.t_end);
  CHECK(q.unkicked_edges.back().t > q.t_end - 0.5 * period);
  // Sampled densely enough (≥ 8 per encoder period) for the ringing to be the loop's.
  CHECK(q.dense * s.adc.sample_rate.value() >= 8 * q.initial_frequency_hz);
}

}  // namespace tachopll
