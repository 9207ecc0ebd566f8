#include "design/designer.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "chips/eseries.hpp"
#include "design/hand_design.hpp"
#include "design/loop_analysis.hpp"
#include "test_support.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {
namespace {

DesignOptions Quick() {
  DesignOptions o;
  o.monte_carlo_builds = 100;
  return o;
}

const DesignResult& Pioneer() {
  static const DesignResult r =
      RunDesign(test::PioneerSpec(), "pioneer-2dx.json", ChipLibrary::Builtin(), Quick());
  return r;
}

bool InSeries(double value, const std::string& series) {
  const ESeries s = *ParseESeries(series);
  return std::abs(Nearest(value, s) / value - 1.0) < 1e-9;
}

}  // namespace

TEST_CASE("Loop figures by hand: the datasheet formulas (ON Fig. 3, PH97)") {
  // PC2 (K_d = 5/4π = 0.39789 V/rad), linear-law VCO gain read from the design, lag-lead
  // R3 = 16 k, R4 = 2.2 k, C2 = 10 µF: τ1 + τ2 = 0.182 s, τ2 = 0.022 s.
  const Spec s = test::PioneerSpec();
  CircuitDesign d = HandDesign(s, *ChipLibrary::Builtin().Find("CD4046B"), "PC2", LoopFilterKind::kLagLead);
  d.filter.r3 = Ohm(16e3);
  d.filter.r4 = Ohm(2.2e3);
  d.filter.c2 = Farad(10e-6);
  d.filter.post.clear();
  const LoopFigures f = AnalyseLoop(s, d);
  const double k = f.kd_v_per_rad * f.kv_rad_per_s_per_v;
  CHECK(f.kd_v_per_rad == Approx(5.0 / (4 * kPi)));
  const double wn = std::sqrt(k / 0.182);
  CHECK(2 * kPi * f.natural_frequency_hz == Approx(wn).epsilon(1e-9));
  CHECK(f.damping_ratio == Approx((1 + k * 0.022) / (2 * wn * 0.182)).epsilon(1e-9));
  // A loop of unity DC gain: the reading's bandwidth is finite and above zero.
  CHECK(f.f_c_hz > 0.1);
}

TEST_CASE("design: the Pioneer result is feasible, every part an E-series value in range") {
  const DesignResult& r = Pioneer();
  REQUIRE(r.feasible);
  const ChipModel& chip = *r.chosen.snapped.chip;
  for (const Component& c : r.components) {
    INFO(c.ref << " = " << c.value);
    CHECK(InSeries(c.value, c.series));
    CHECK(c.ideal > 0);
    CHECK(!c.role.empty());
  }
  const VcoParts& v = r.chosen.snapped.vco;
  CHECK(v.r1.value() >= chip.r1.min);
  CHECK(v.r1.value() <= chip.r1.max);
  CHECK(v.c1 >= chip.C1Min(r.chosen.snapped.vdd));
  CHECK(v.c1.value() <= chip.c1.max);
  CHECK(r.tolerance.builds == 100);
  CHECK(r.chosen.scores.size() == 5);  // square, triangle, chirp, hold at min and at max speed
  CHECK(r.extra_scores.size() == 1);   // the ramp at the acceleration limits
}

TEST_CASE("design: the optimiser is never worse than the datasheet procedure") {
  for (const char* name : {"pioneer-2dx", "hobby-2wd-20slot"}) {
    INFO(name);
    const Spec s = LoadSpecFile(test::SourcePath(std::string("designs/") + name + ".json"));
    const DesignResult r = RunDesign(s, name, ChipLibrary::Builtin(), Quick());
    REQUIRE(r.feasible);
    CHECK(r.chosen.cost <= r.hand.cost);
    // The continuous optimum is a real improvement over the starting point.
    for (const Candidate& c : r.candidates) CHECK(c.summary.final_cost <= c.summary.initial_cost);
  }
}

TEST_CASE("design: the chosen design satisfies its own constraints when re-checked") {
  const DesignResult& r = Pioneer();
  const LoopFigures again = AnalyseLoop(test::PioneerSpec(), r.chosen.snapped);
  CHECK(again.f_c_hz >= ComputeFrequencyWindow(test::PioneerSpec()).f_vmax.value());
  CHECK(again.ripple_attenuation_db >= 3.0);
  CHECK(r.chosen.violations.empty());
  CHECK(r.nominal_pass == MeetsRequirements(test::PioneerSpec(), r.chosen.scores));
}

TEST_CASE("design: same spec and seed, same result") {
  const DesignResult a = RunDesign(test::PioneerSpec(), "p", ChipLibrary::Builtin(), Quick());
  const DesignResult& b = Pioneer();
  REQUIRE(a.components.size() == b.components.size());
  for (size_t i = 0; i < a.components.size(); ++i) CHECK(a.components[i].value == b.components[i].value);
  CHECK(a.tolerance.yield == b.tolerance.yield);
  CHECK(a.chosen.cost == b.chosen.cost);
}

TEST_CASE("design: an infeasible spec is reported, not designed") {
  const DesignResult r = RunDesign(LoadSpecFile(test::SourcePath("designs/infeasible-fast-loop.json")),
                                   "x", ChipLibrary::Builtin(), Quick());
  CHECK_FALSE(r.feasible);
  CHECK_FALSE(r.meets_spec);
  REQUIRE_FALSE(r.reasons.empty());
  CHECK_THAT(r.reasons.front(), Catch::StartsWith("infeasible: No loop-filter cutoff fits"));
}

TEST_CASE("design: requirements that cannot be met make it fail, with the reason") {
  Spec s = test::PioneerSpec();
  s.requirements.max_error = MetresPerSecond(0.001);
  const DesignResult r = RunDesign(s, "strict", ChipLibrary::Builtin(), Quick());
  CHECK(r.feasible);
  CHECK_FALSE(r.meets_spec);
  bool says_why = false;
  for (const std::string& reason : r.reasons) says_why |= reason.find("exceeds requirements.max_error_m_s") != std::string::npos;
  CHECK(says_why);
}

TEST_CASE("Calibration: two points, and the residual of the static model") {
  const DesignResult& r = Pioneer();
  // The law is linear in VCO_IN but for its small delay term, so two points leave a small
  // residual (well under a millimetre per second here).
  CHECK(r.calibration_residual_m_s < 1e-3);
  CHECK(r.chosen.snapped.calibration.speed_m_s_per_v > 0);
}

}  // namespace tachopll
