#include "design/designer.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <optional>

#include "chips/eseries.hpp"
#include "design/eseries_snap.hpp"
#include "design/hand_design.hpp"
#include "design/loop_analysis.hpp"
#include "design/calibration.hpp"
#include "design/objective.hpp"
#include "design/requirements.hpp"
#include "design/search_space.hpp"
#include "chips/passive_library.hpp"
#include "design/variation.hpp"
#include "design/vco_range.hpp"
#include "sample_design.hpp"
#include "test_support.hpp"
#include "design/topology_search.hpp"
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

bool InSeries(double value, const std::string& series) { return tachopll::InSeries(value, *ParseESeries(series)); }

}  // namespace

TEST_CASE("Loop figures by hand: the datasheet formulas (ON Fig. 3, PH97)") {
  // PC2 (K_d = 5/4π = 0.39789 V/rad), linear-law VCO gain read from the design, lag-lead
  // R3 = 16 k, R4 = 2.2 k, C2 = 10 µF: τ1 + τ2 = 0.182 s, τ2 = 0.022 s.
  const Spec s = test::PaperPioneerSpec();
  CircuitDesign d = HandDesign(s, *ChipLibrary::Builtin().Find("CD4046B"), PhaseComparator::kPc2, LoopFilterKind::kLagLead);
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
  const std::vector<double>& pots = PassiveLibrary::Builtin().Trimmer().values_ohm;
  for (const Component& c : r.components) {
    INFO(c.ref << " = " << c.value << " (" << c.series << ")");
    if (c.ref == "RV1") {
      CHECK(std::find(pots.begin(), pots.end(), c.value) != pots.end());
      continue;  // a trimmer has no continuous optimum
    }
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
  // The optimiser scores the paper's three, the holds at min and max speed, the step at the
  // lowest speed and the phase kick there.
  std::vector<ProfileId> scored;
  for (const ProfileScore& p : r.chosen.scores) scored.push_back(p.id);
  CHECK(scored == std::vector<ProfileId>{ProfileId::kSquare, ProfileId::kTriangle, ProfileId::kChirp,
                                         ProfileId::kHoldMinSpeed, ProfileId::kHoldMaxSpeed,
                                         ProfileId::kStepMinSpeed, ProfileId::kPhaseKickMinSpeed});
  // The validation adds the ramp at the acceleration limits, the step, the unlocked start, and
  // the paper's three and the top-speed hold at both temperature limits (0 and 50 °C).
  REQUIRE(r.validation.scores.size() == 7 + 3 + 2 * 4);
  CHECK(r.validation.scores[7].id == ProfileId::kRamp);
  CHECK(r.validation.scores[9].id == ProfileId::kUnlockedStart);
  int hot = 0, cold = 0;
  for (const ProfileScore& p : r.validation.scores) {
    hot += p.temperature_c == 50.0;
    cold += p.temperature_c == 0.0;
  }
  CHECK(hot == 4);
  CHECK(cold == 4);
}

TEST_CASE("design: the Pioneer's bench figures: trim, operating point, temperature, kick, disc") {
  const DesignResult& r = Pioneer();
  const CircuitDesign& d = r.chosen.snapped;
  const Spec& s = r.check.spec;
  // 12 V: the chip's spread needs the trimmer; at bring-up its target is f_emax on VCO_IN inside
  // the usable range.
  REQUIRE(d.trim.present());
  CHECK(d.trim.target_hz.value() == Approx(r.check.window.f_emax.value()));
  CHECK(d.trim.pot.value() >= d.trim.pot_needed.value());
  const VcoConditions cond = ConditionsFor(s, *d.chip, true);
  const VcoOperatingRange op = OperatingRange(*d.chip, cond, r.check.window, d.vco);
  const auto [lo, hi] = UsableSpan(*d.chip, cond);
  CHECK(op.v_min >= lo);
  CHECK(op.v_max <= hi);
  CHECK(d.trim.target_v.value() > lo);
  CHECK(d.trim.target_v.value() < hi);
  // The ADC never sees more than its reference (the divider and the clamp), unlocked start included.
  for (const ProfileScore& p : r.validation.scores) {
    INFO(p.profile);
    CHECK(p.adc_in_max_v <= s.adc.vref.value() + 1e-9);
  }
  // The phase kick was measured, settles, and meets the requirement.
  const ProfileScore* kick = FindScore(r.validation.scores, ProfileId::kPhaseKickMinSpeed);
  REQUIRE(kick != nullptr);
  CHECK(kick->ringing.kicked);
  CHECK(kick->ringing.settle_s >= 0);
  CHECK(KickOk(s, kick->ringing));
  // The disc sweep holds the spec's own disc, and the error at the lowest speed grows with the
  // hole error.
  bool has_spec = false;
  for (size_t i = 0; i < r.disc.points.size(); ++i) {
    has_spec |= r.disc.points[i].hole_error_rad == s.encoder.hole_position_error_rad;
    if (i > 0) CHECK(r.disc.points[i].hold_min_rmse_m_s >= r.disc.points[i - 1].hold_min_rmse_m_s);
  }
  CHECK(has_spec);
  CHECK(r.disc.largest_ok_rad >= s.encoder.hole_position_error_rad);
  // The Monte Carlo draws everything the issue lists.
  for (const char* what : {"parts", "chip_spread", "supply", "leakage", "temperature", "dielectric", "disc"}) {
    INFO(what);
    CHECK(std::find(r.tolerance.includes.begin(), r.tolerance.includes.end(), what) != r.tolerance.includes.end());
  }
}

TEST_CASE("design: the optimiser's own best beats the datasheet procedure (no swap counted)") {
  for (const char* name : {"pioneer-2dx", "hobby-2wd-20slot"}) {
    INFO(name);
    const Spec s = LoadSpecFile(test::SourcePath(std::string("designs/") + name + ".json"));
    const DesignResult r = RunDesign(s, name, ChipLibrary::Builtin(), Quick());
    REQUIRE(r.feasible);
    // candidates.front() is the optimiser's cheapest topology, whatever RunDesign kept.
    CHECK(r.candidates.front().cost <= r.hand.cost);
    CHECK_FALSE(r.hand_kept);
  }
}

TEST_CASE("design: the continuous optimum is a local minimum of its objective") {
  // A step of 3 % in any log-parameter must not find a point cheaper by more than 1 %. The
  // objective is rough: the RMSE depends on where the encoder edges fall, so ω_n and ζ steps of
  // 1 % move the Pioneer's cost by up to 10 % (measured); along the smooth post-filter direction
  // BOBYQA stops 0.3 % short of the descent (it shrinks its trust region on the rough ones).
  // A budget too small or a search box that misses the optimum fails this by far more.
  const DesignResult& r = Pioneer();
  const Spec& s = r.check.spec;  // with the front end the design chose
  const FrequencyWindow w = ComputeFrequencyWindow(s);
  const Evaluator evaluator(Experiment(s, DesignProfiles(s, w), 42));
  const DesignContext c{s, *r.check.chip, w, evaluator, s.pll.supply, ESeries::kE24, ESeries::kE12,
                        r.check.trimmed, ConditionsFor(s, *r.check.chip, r.check.trimmed)};
  const Candidate& best = r.candidates.front();
  const SearchBox box = SearchSpace(c, best.topology);
  const double at_optimum = DesignCost(c, FromParameters(c, best.topology, best.summary.x), nullptr);
  CHECK(at_optimum == Approx(best.summary.final_cost).epsilon(1e-12));
  for (size_t i = 0; i < best.summary.x.size(); ++i) {
    for (double step : {-0.03, 0.03}) {
      std::vector<double> x = best.summary.x;
      x[i] = std::clamp(x[i] + step, box.lower[i], box.upper[i]);
      INFO("parameter " << i << " step " << step);
      CHECK(DesignCost(c, FromParameters(c, best.topology, x), nullptr) >= at_optimum * (1 - 0.01));
    }
  }
}

TEST_CASE("design: the chosen design satisfies its own constraints when re-checked") {
  const DesignResult& r = Pioneer();
  const LoopFigures again = AnalyseLoop(r.check.spec, r.chosen.snapped);
  CHECK(again.f_c_hz >= ComputeFrequencyWindow(r.check.spec).f_vmax.value());
  CHECK(again.ripple_attenuation_db >= 3.0);
  CHECK(r.chosen.violations.empty());
  CHECK(r.nominal_pass == MeetsRequirements(r.check.spec, r.validation.scores));
}

TEST_CASE("design: the validation's figures are the optimiser's own, from a fresh simulation") {
  // ValidateDesign simulates the winner again on the design experiment; the report's figures and
  // the optimiser's score of the same parts must agree to the last bit, else the optimiser and
  // the validation run different experiments.
  const DesignResult& r = Pioneer();
  REQUIRE(r.validation.runs.size() == 3);
  for (const ProfileScore& optimiser : r.chosen.scores) {
    INFO(optimiser.profile);
    const ProfileScore* validated = FindScore(r.validation.scores, optimiser.id);
    REQUIRE(validated != nullptr);
    CHECK(validated->metrics.rmse_m_s == optimiser.metrics.rmse_m_s);
    CHECK(validated->metrics.max_abs_error_m_s == optimiser.metrics.max_abs_error_m_s);
    CHECK(validated->metrics.lag_s == optimiser.metrics.lag_s);
    CHECK(validated->locked == optimiser.locked);
  }
  for (const ScenarioResult& run : r.validation.runs) {
    const ProfileScore* optimiser = FindScore(r.chosen.scores, run.id);
    REQUIRE(optimiser != nullptr);
    CHECK(run.pll_method.metrics.rmse_m_s == optimiser->metrics.rmse_m_s);
  }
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
  REQUIRE_FALSE(r.findings.empty());
  CHECK(r.findings.front().severity == Severity::kInfeasible);
  CHECK(r.findings.front().code == "window-empty");
  CHECK_THAT(r.findings.front().message, Catch::StartsWith("No loop-filter cutoff fits"));
}

TEST_CASE("design: requirements that cannot be met make it fail, with the reason") {
  Spec s = test::PioneerSpec();
  s.requirements.max_error = MetresPerSecond(0.001);
  const DesignResult r = RunDesign(s, "strict", ChipLibrary::Builtin(), Quick());
  CHECK(r.feasible);
  CHECK_FALSE(r.meets_spec);
  bool says_why = false;
  for (const Finding& f : r.findings) {
    if (f.code != "rmse-exceeds-requirement") continue;
    says_why = true;
    CHECK(f.severity == Severity::kFails);
    CHECK(f.measured > f.limit);
    CHECK(f.limit == 0.001);
    CHECK(f.unit == "m/s");
  }
  CHECK(says_why);
}

TEST_CASE("Calibration: enough points for the chip's bow and knee, each chip on its own curve") {
  const DesignResult& r = Pioneer();
  const Spec& s = r.check.spec;
  // The scheme leaves at most 10 % of the requirement over the chip's uncertainty (or uses the
  // most points tachopll offers).
  CHECK((r.calibration.worst_m_s <= 0.1 * s.requirements.max_error.value() || r.calibration.points == 17));
  CHECK(r.calibration.nominal_m_s <= r.calibration.worst_m_s);
  CHECK(CalibrationPointCount(r.chosen.snapped.calibration) == r.calibration.points);
  CHECK(r.chosen.snapped.calibration.speed_m_s_per_v > 0);
  // Two points on a chip bowed by the datasheet's 1 % leave more than a table does.
  const CalibrationCheck two = CheckCalibration(s, r.chosen.snapped, 2);
  const CalibrationCheck nine = CheckCalibration(s, r.chosen.snapped, 9);
  CHECK(nine.worst_m_s < two.worst_m_s);
}

}  // namespace tachopll

namespace tachopll {

TEST_CASE("front ends: on a perfect disc the 2x doubler tracks the Pioneer's square better than 1x") {
  // Twice the phase samples per hole: the loop may be twice as fast for the same sampling bound
  // (f_n <= f_emin/2), so the square's lag and RMSE fall (issue 14's study: 0.72 % -> 0.28 %).
  Spec s = test::PioneerSpec();
  s.encoder.duty_cycle = 0.5;
  s.encoder.hole_position_error_rad = 0.0;
  DesignOptions o;
  o.validate = false;
  s.pll.front_end = FrontEnd::k1x;
  const DesignResult one = RunDesign(s, "1x", ChipLibrary::Builtin(), o);
  s.pll.front_end = FrontEnd::k2x;
  const DesignResult two = RunDesign(s, "2x", ChipLibrary::Builtin(), o);
  REQUIRE(one.feasible);
  REQUIRE(two.feasible);
  REQUIRE(one.chosen.scores.front().profile == "square");
  INFO("square RMSE 1x " << one.chosen.scores.front().metrics.rmse_m_s << ", 2x " << two.chosen.scores.front().metrics.rmse_m_s);
  CHECK(two.chosen.scores.front().metrics.rmse_m_s < 0.9 * one.chosen.scores.front().metrics.rmse_m_s);
  CHECK(two.chosen.loop.natural_frequency_hz > one.chosen.loop.natural_frequency_hz);
  CHECK(two.front_ends.size() == 1);
  CHECK(two.check.spec.pll.front_end == FrontEnd::k2x);
}

TEST_CASE("front ends: auto tries 1x, 2x and 4x on a two-channel disc and builds the cheapest") {
  const Spec s = LoadSpecFile(test::SourcePath("designs/quadrature-2wd.json"));
  DesignOptions o;
  o.validate = false;
  const DesignResult r = RunDesign(s, "quadrature-2wd.json", ChipLibrary::Builtin(), o);
  REQUIRE(r.front_ends.size() == 3);
  CHECK(r.front_ends[0].front_end == FrontEnd::k1x);
  CHECK(r.front_ends[1].front_end == FrontEnd::k2x);
  CHECK(r.front_ends[2].front_end == FrontEnd::k4x);
  int chosen = 0;
  for (const FrontEndOption& f : r.front_ends) {
    chosen += f.chosen;
    if (f.chosen) {
      CHECK(f.front_end == r.check.spec.pll.front_end);
      CHECK(f.cost == Approx(r.chosen.cost));
    }
    // The 2x/4x designs use PC2 only (PC1 needs a 50 % duty input).
    if (f.front_end != FrontEnd::k1x) CHECK(f.topology.rfind("PC2", 0) == 0);
  }
  CHECK(chosen == 1);
  for (const FrontEndOption& f : r.front_ends) {
    if (f.feasible) CHECK(r.chosen.cost <= f.cost);
  }
}

}  // namespace tachopll

namespace tachopll {

// The trim reaches every board: at each corner of the chip's spread (CD4046B ±29 %), C1's
// tolerance, the threshold shift (cd4046b.json: V_t 0.35 V ± 0.35 V), the bow and the supply's
// tolerance, with R1 and RV1 at the ends of their tolerances that shorten RV1's reach, the
// bring-up (AtCalibration: RV1 set until f_emax sits at target_v) lands exactly on the target;
// a clamped trimmer would leave the VCO off it. The hobby kit's 240 kΩ R1 (sized by the spread
// and C1 alone) missed the slow chip with a low threshold at 5 V by about 2 kΩ.
TEST_CASE("the trimmer reaches f_emax at target_v on every corner of the bring-up") {
  for (const char* sample : {"hobby-2wd-20slot", "pioneer-2dx"}) {
    const DesignResult& r = test::SampleDesign(sample);
    const CircuitDesign& d = r.chosen.snapped;
    const Spec& s = r.check.spec;
    REQUIRE(d.trim.present());
    const ChipModel& chip = *d.chip;
    const VcoConditions k = ConditionsFor(s, chip, true);
    const double rtol = s.parts.resistor_tolerance, ctol = s.parts.capacitor_tolerance;
    const double ptol = PassiveLibrary::Builtin().Trimmer().tolerance;
    int corners = 0;
    for (const double spread : {1 - chip.spread_slow, 1 + chip.spread_fast}) {
      for (const double c1 : {1 - ctol, 1 + ctol}) {
        for (const double shift : {k.threshold_shift_min_v, k.threshold_shift_max_v}) {
          for (const double bow : {-k.bow, k.bow}) {
            for (const double supply : {1 - s.pll.supply_tolerance, 1 + s.pll.supply_tolerance}) {
              // A slow board needs a small R1 (R1 high, the trimmer's travel useless), a fast one
              // a large R1 (R1 low, RV1 short).
              const bool slow = spread < 1;
              BuildVariation v;
              v.chip_spread = spread;
              v.threshold_shift_v = shift;
              v.bow = bow;
              v.supply = supply;
              v.parts["C1"].factor = c1;
              v.parts["R1"].factor = slow ? 1 + rtol : 1 - rtol;
              v.parts["RV1"].factor = 1 - ptol;
              const CircuitDesign b = AtCalibration(d, v);
              INFO(sample << ": spread " << spread << ", C1 x" << c1 << ", shift " << shift << " V, bow " << bow
                          << ", VDD x" << supply << ": R1 total " << b.vco.r1.value());
              CHECK(b.Vco().FrequencyHz(d.trim.target_v.value()) == Approx(d.trim.target_hz.value()).epsilon(1e-6));
              ++corners;
            }
          }
        }
      }
    }
    CHECK(corners == 32);
  }
}

}  // namespace tachopll

namespace tachopll {
namespace {

// The Pioneer's design context, with the front end its design chose.
struct PioneerContext {
  const Spec& s = Pioneer().check.spec;
  FrequencyWindow w = ComputeFrequencyWindow(s);
  Evaluator evaluator{Experiment(s, DesignProfiles(s, w), 42)};
  DesignContext c{s, *Pioneer().check.chip, w, evaluator, s.pll.supply, ESeries::kE24, ESeries::kE12,
                  Pioneer().check.trimmed, ConditionsFor(s, *Pioneer().check.chip, Pioneer().check.trimmed)};
};

}  // namespace

TEST_CASE("BoundedDesignCost: DesignCost's value to the bit when it does not prune, nothing when it must") {
  const PioneerContext p;
  const CircuitDesign& d = Pioneer().chosen.snapped;
  std::vector<ProfileScore> full_scores;
  const double full = DesignCost(p.c, d, &full_scores);
  const size_t n_runs = RunWork(p.c, d).size();
  REQUIRE(n_runs == p.evaluator.experiment().size() + 4);  // + PC2's two leakage holds, two kick corners
  // Any run order sums to the same bits: the cost is summed in DesignCost's order at the end.
  std::vector<double> reversed(n_runs);
  for (size_t i = 0; i < n_runs; ++i) reversed[i] = static_cast<double>(i);
  for (const std::vector<double>& priority : {std::vector<double>{}, reversed}) {
    std::vector<ProfileScore> scores;
    std::vector<double> terms;
    CostRuns runs;
    const std::optional<double> unbounded =
        BoundedDesignCost(p.c, d, std::numeric_limits<double>::infinity(), priority, &scores, &runs, &terms);
    REQUIRE(unbounded);
    CHECK(*unbounded == full);
    CHECK(runs.exact == static_cast<int>(n_runs));
    REQUIRE(scores.size() == full_scores.size());
    for (size_t i = 0; i < scores.size(); ++i) CHECK(scores[i].metrics.rmse_m_s == full_scores[i].metrics.rmse_m_s);
    // The terms are Evaluator::Cost's, one per run: their mean is the cost (no constraint is broken).
    double sum = 0.0;
    for (double t : terms) sum += t;
    CHECK(sum / static_cast<double>(n_runs) == Approx(full).epsilon(1e-12));
    // At its own cost the set is kept; below it, never.
    CHECK(BoundedDesignCost(p.c, d, full, priority, nullptr, nullptr) == full);
    CHECK_FALSE(BoundedDesignCost(p.c, d, 0.999 * full, priority, nullptr, nullptr));
  }
  // Scored largest term first, a bound of a twentieth of the cost stops after the first run: the
  // largest of the 11 terms is at least their mean, so it alone puts the bound (largest/11) above
  // mean/11 > mean/20.
  std::vector<double> terms;
  REQUIRE(BoundedDesignCost(p.c, d, std::numeric_limits<double>::infinity(), {}, nullptr, nullptr, &terms));
  CostRuns few;
  CHECK_FALSE(BoundedDesignCost(p.c, d, 0.05 * full, terms, nullptr, &few));
  CHECK(few.exact == 1);
}

TEST_CASE("DesignCost has the same bits and scores on 1 to 3 threads (its runs side by side)") {
  // The optimiser's candidates run their profiles on all threads, largest first to whichever
  // thread is free; the cost is summed in the canonical order afterwards, so the thread count
  // cannot move a bit of it (the search's path, and so the parts, depend on every bit).
  const PioneerContext p;
  const CircuitDesign& d = Pioneer().chosen.snapped;
  std::vector<ProfileScore> one_scores;
  CostRuns one_runs;
  const double one = DesignCost(p.c, d, &one_scores, RunFidelity::kExact, &one_runs, 1);
  REQUIRE(std::isfinite(one));
  for (int threads : {2, 3}) {
    INFO(threads << " threads");
    std::vector<ProfileScore> scores;
    CostRuns runs;
    CHECK(DesignCost(p.c, d, &scores, RunFidelity::kExact, &runs, threads) == one);
    CHECK(runs.exact == one_runs.exact);
    REQUIRE(scores.size() == one_scores.size());
    for (size_t i = 0; i < scores.size(); ++i) {
      CHECK(scores[i].profile == one_scores[i].profile);
      CHECK(scores[i].metrics.rmse_m_s == one_scores[i].metrics.rmse_m_s);
      CHECK(scores[i].metrics.lag_s == one_scores[i].metrics.lag_s);
    }
  }
  // A different design is a different cost on any thread count (the runs are the design's own).
  CircuitDesign other = d;
  other.filter.r3 = Ohm(1.5 * d.filter.r3.value());
  CHECK(DesignCost(p.c, other, nullptr, RunFidelity::kExact, nullptr, 2) != one);
}

TEST_CASE("a tie of E-series costs goes to the set nearer the optimum, not to the costs' last bits") {
  // WinnerOf: costs 1e-12 apart (relative) tie, so the nearer set wins either way round; 1e-6
  // apart they do not, and the cheaper wins however far it lies. NaN (not scored) and infinite
  // costs never win; with no finite cost there is no winner.
  const double c = 0.009009317521, nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(WinnerOf({c, c * (1 + 1e-12)}, {0.2, 0.1}) == 1);
  CHECK(WinnerOf({c * (1 + 1e-12), c}, {0.1, 0.2}) == 0);
  CHECK(WinnerOf({c, c * (1 + 1e-6)}, {0.2, 0.1}) == 0);
  CHECK(WinnerOf({c * (1 + 1e-6), c}, {0.1, 0.9}) == 1);
  CHECK(WinnerOf({nan, inf, c}, {0.0, 0.0, 5.0}) == 2);
  CHECK(WinnerOf({nan, inf}, {0.0, 0.0}) == 2);
  CHECK(WinnerOf({c, c}, {0.3, 0.3}) == 0);  // equal distance: the first
  // A chain of near-ties (A, B 0.8e-9 above, C 1.6e-9 above) in either order: the winner is within
  // kCostTie of the lowest, never C, which a pairwise walk from A through B would reach.
  const std::vector<double> chain{c, c * (1 + 0.8e-9), c * (1 + 1.6e-9)};
  CHECK(WinnerOf(chain, {0.3, 0.2, 0.1}) == 1);
  CHECK(WinnerOf({chain[2], chain[1], chain[0]}, {0.1, 0.2, 0.3}) == 1);
  // The Pioneer's trimmed R1: 240 k with 18 n and 200 k with 22 n are one loop once trimmed;
  // LogDistance tells them apart by how far each part was rounded from the optimum.
  CircuitDesign ideal = Pioneer().chosen.ideal, a = Pioneer().chosen.snapped, b = a;
  a.vco.r1 = Ohm(240e3);
  a.vco.c1 = Farad(18e-9);
  b.vco.r1 = Ohm(200e3);
  b.vco.c1 = Farad(22e-9);
  ideal.vco.r1 = Ohm(205e3);
  ideal.vco.c1 = Farad(21e-9);
  const Spec& spec = Pioneer().check.spec;
  CHECK(LogDistance(spec, b, ideal) < LogDistance(spec, a, ideal));
}

TEST_CASE("the E-series screen prunes only sets that cannot be chosen: the winner and the best four are full scoring's") {
  // OptimiseTopology scores its neighbourhood nearest the optimum first and stops on a set once
  // it cannot be the winner or one of the three alternatives (and scores twins once). Scoring
  // every set in full must give the same winner, at the same cost, and the same four best
  // distinct sets.
  const PioneerContext p;
  const Topology t = Pioneer().chosen.topology;
  SearchBudget budget;
  budget.global_evaluations = 30;
  budget.local_evaluations = 30;
  std::vector<Alternative> pool;
  const Candidate cand = OptimiseTopology(p.c, t, budget, pool, 2);
  const std::vector<CircuitDesign> sets = SnappedNeighbourhood(p.c, cand.ideal);
  REQUIRE(sets.size() > 8);
  std::vector<double> full(sets.size());
  for (size_t i = 0; i < sets.size(); ++i) full[i] = DesignCost(p.c, sets[i], nullptr);
  // The winner of full scoring: the lowest cost, a tie (kCostTie) to the set nearer the optimum.
  std::vector<double> distance(sets.size());
  for (size_t i = 0; i < sets.size(); ++i) distance[i] = LogDistance(p.s, sets[i], cand.ideal);
  const size_t winner = WinnerOf(full, distance);
  REQUIRE(winner < sets.size());
  CHECK(cand.cost == full[winner]);
  CHECK(cand.snapped.SameParts(sets[winner], p.s));
  CHECK(cand.fidelity.pruned_sets > 0);            // the screen did prune here ...
  CHECK(pool.size() + cand.fidelity.pruned_sets == sets.size());
  const auto best_distinct = [&](std::vector<std::pair<double, CircuitDesign>> all) {
    std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<double> out;
    std::vector<CircuitDesign> seen;
    for (const auto& [cost, d] : all) {
      if (std::any_of(seen.begin(), seen.end(), [&](const CircuitDesign& o) { return o.SameParts(d, p.s); })) continue;
      seen.push_back(d);
      out.push_back(cost);
      if (out.size() == 4) break;
    }
    return out;
  };
  std::vector<std::pair<double, CircuitDesign>> everything, kept;
  for (size_t i = 0; i < sets.size(); ++i) everything.push_back({full[i], sets[i]});
  for (const Alternative& a : pool) kept.push_back({a.cost, a.design});
  const std::vector<double> expected = best_distinct(everything);
  REQUIRE(expected.size() == 4);
  CHECK(best_distinct(kept) == expected);  // ... and kept every set that can be chosen
  // Every kept set's cost is its full scoring's, to the bit.
  for (const Alternative& a : pool) {
    const auto it = std::find_if(sets.begin(), sets.end(), [&](const CircuitDesign& d) { return d.SameParts(a.design, p.s); });
    REQUIRE(it != sets.end());
    CHECK(a.cost == full[static_cast<size_t>(it - sets.begin())]);
  }
}

}  // namespace tachopll

namespace tachopll {

TEST_CASE("the E-series screen keeps every set that can be chosen, whichever set it starts from") {
  // Started from the worst set, the best sets come last, after poor ones set the bound; started
  // from the best, it sets the bound at once and the runners-up come later. Either way every set
  // at or below the fourth best distinct cost must be scored in full and kept with its full
  // cost (a bound at the best set's cost would prune the runners-up in the second case).
  const PioneerContext p;
  const std::vector<CircuitDesign> sets = SnappedNeighbourhood(p.c, Pioneer().chosen.ideal);
  REQUIRE(sets.size() > 8);
  std::vector<double> full(sets.size());
  for (size_t i = 0; i < sets.size(); ++i) full[i] = DesignCost(p.c, sets[i], nullptr);
  const size_t worst = static_cast<size_t>(std::max_element(full.begin(), full.end()) - full.begin());
  const size_t best = static_cast<size_t>(std::min_element(full.begin(), full.end()) - full.begin());
  for (const auto& [start, threads] : {std::pair<size_t, int>{worst, 1}, {worst, 2}, {best, 1}, {best, 2}}) {
    INFO("started from set " << start << " on " << threads << " thread(s)");
    const NeighbourhoodScores screen = ScreenNeighbourhood(p.c, sets, sets[start], threads);
    std::vector<size_t> by_cost(sets.size());
    for (size_t i = 0; i < sets.size(); ++i) by_cost[i] = i;
    std::stable_sort(by_cost.begin(), by_cost.end(), [&](size_t a, size_t b) { return full[a] < full[b]; });
    std::vector<size_t> distinct;
    for (size_t i : by_cost) {
      if (std::none_of(distinct.begin(), distinct.end(), [&](size_t j) { return sets[i].SameParts(sets[j], p.s); })) {
        distinct.push_back(i);
      }
    }
    REQUIRE(distinct.size() >= 5);
    const double fourth = full[distinct[3]];
    int pruned = 0;
    for (size_t i = 0; i < sets.size(); ++i) {
      INFO("set " << i << " full cost " << full[i] << ", fourth best " << fourth);
      if (screen.pruned[i]) {
        ++pruned;
        CHECK(full[i] > fourth);
      } else {
        CHECK(screen.cost[i] == full[i]);
      }
      if (full[i] <= fourth) CHECK_FALSE(screen.pruned[i]);
    }
    CHECK(pruned > 0);
    static std::vector<bool> first;
    if (threads == 1) first = screen.pruned;
    CHECK(screen.pruned == first);  // the same sets pruned on 1 and 2 threads
    int runs = 0;
    for (const CostRuns& r : screen.runs) runs += r.exact;
    static int runs_on_one = 0;
    if (threads == 1) runs_on_one = runs;
    CHECK(runs == runs_on_one);
  }
}

}  // namespace tachopll
