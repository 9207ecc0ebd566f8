// The Monte Carlo's fast fidelity (design/linearised_build_model.hpp) against the exact
// event-driven runs it stands in for: at its reference point it is the exact run; on random builds
// its figures stay within 10 % of the exact ones; and the multi-fidelity Monte Carlo counts the
// same yield as simulating every build, also when the requirement cuts through the builds.
#include "design/linearised_build_model.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "design/designer.hpp"
#include "design/requirements.hpp"
#include "test_support.hpp"

namespace tachopll {
namespace {

struct Fixture {
  Spec spec;
  DesignResult design;
  Evaluator evaluator;
};

const Fixture& Hobby() {
  static const Fixture f = [] {
    const Spec spec = LoadSpecFile(test::SourcePath("designs/hobby-2wd-20slot.json"));
    DesignOptions o;
    o.validate = false;
    DesignResult r = RunDesign(spec, "hobby-2wd-20slot.json", ChipLibrary::Builtin(), o);
    Evaluator ev(Experiment(spec, DesignProfiles(spec, r.check.window), o.seed));
    return Fixture{spec, std::move(r), std::move(ev)};
  }();
  return f;
}

}  // namespace

TEST_CASE("linearised builds: at its reference point the model is the exact run") {
  const Fixture& f = Hobby();
  const CircuitDesign& d = f.design.chosen.snapped;
  const std::vector<BuildAxis> axes = BuildAxes(f.spec, d);
  const LinearisedBuildModel model(f.spec, d, f.evaluator, axes, 2);
  REQUIRE(model.valid());
  std::vector<double> x0;
  for (const BuildAxis& a : axes) x0.push_back(0.5 * (a.lo + a.hi));
  const std::vector<ProfileScore> predicted = model.Predict(x0);
  const std::vector<ProfileScore> exact = f.evaluator.Score(BuildOf(f.spec, d, VariationAt(axes, x0)));
  REQUIRE(predicted.size() == exact.size());
  for (size_t i = 0; i < exact.size(); ++i) {
    INFO(exact[i].profile);
    CHECK(predicted[i].metrics.rmse_m_s == Approx(exact[i].metrics.rmse_m_s).epsilon(1e-12));
    CHECK(predicted[i].adc_in_max_v == Approx(exact[i].adc_in_max_v).epsilon(1e-12));
    CHECK(predicted[i].ringing.peak_m_s == Approx(exact[i].ringing.peak_m_s).epsilon(1e-12));
  }
}

TEST_CASE("linearised builds: random builds' figures within 10 % of their exact runs") {
  const Fixture& f = Hobby();
  const CircuitDesign& d = f.design.chosen.snapped;
  const std::vector<BuildAxis> axes = BuildAxes(f.spec, d);
  const LinearisedBuildModel model(f.spec, d, f.evaluator, axes, 2);
  REQUIRE(model.valid());
  double worst = 0.0;
  for (int i = 0; i < 12; ++i) {
    const std::vector<double> x = DrawCoordinates(axes, 7, i);
    const std::vector<ProfileScore> predicted = model.Predict(x);
    // The same disc as the model's runs: the comparison is of the parts, not of the disc draw.
    const std::vector<ProfileScore> exact = f.evaluator.Score(BuildOf(f.spec, d, VariationAt(axes, x)));
    for (size_t k = 0; k < exact.size(); ++k) {
      INFO("build " << i << ", " << exact[k].profile << ": predicted RMSE " << predicted[k].metrics.rmse_m_s
                    << ", exact " << exact[k].metrics.rmse_m_s);
      const double e = exact[k].metrics.rmse_m_s;
      CHECK(std::abs(predicted[k].metrics.rmse_m_s - e) <= 0.10 * e + 1e-4);
      worst = std::max(worst, std::abs(predicted[k].metrics.rmse_m_s - e) / e);
    }
    CHECK(std::abs(RequirementMargin(f.spec, predicted) - RequirementMargin(f.spec, exact)) < 0.1);
  }
  WARN("largest relative RMSE difference over 12 builds x 7 profiles: " << worst);
}

TEST_CASE("Monte Carlo: the multi-fidelity count equals simulating every build") {
  const Fixture& f = Hobby();
  const CircuitDesign& d = f.design.chosen.snapped;
  const MonteCarloResult exact = RunMonteCarlo(f.spec, d, f.evaluator, 200, 42, 2, BuildFidelity::kExact);
  const MonteCarloResult fast = RunMonteCarlo(f.spec, d, f.evaluator, 200, 42, 2);
  CHECK(exact.fidelity.model == "exact");
  CHECK(exact.fidelity.exact_builds == 200);
  REQUIRE(fast.fidelity.model == "linearised");
  CHECK(fast.fidelity.exact_builds >= 32);
  CHECK(fast.fidelity.exact_builds < 200);
  CHECK(fast.fidelity.bound >= 0.02);
  CHECK(fast.passed == exact.passed);
  CHECK(fast.worst_rmse_m_s == Approx(exact.worst_rmse_m_s).epsilon(0.05));
  CHECK(fast.p95_rmse_m_s == Approx(exact.p95_rmse_m_s).epsilon(0.10));
}

TEST_CASE("Monte Carlo: builds near a requirement that cuts through them are re-run and counted exactly") {
  const Fixture& f = Hobby();
  const CircuitDesign& d = f.design.chosen.snapped;
  const MonteCarloResult spread = RunMonteCarlo(f.spec, d, f.evaluator, 200, 42, 2, BuildFidelity::kExact);
  // The requirement at the builds' median worst RMSE: about half of them fail.
  std::vector<double> rmse = spread.rmse_per_build;
  std::sort(rmse.begin(), rmse.end());
  Spec tight = f.spec;
  tight.requirements.max_error = MetresPerSecond(rmse[rmse.size() / 2]);
  const Evaluator evaluator(Experiment(tight, DesignProfiles(tight, f.design.check.window), 42));
  const MonteCarloResult exact = RunMonteCarlo(tight, d, evaluator, 200, 42, 2, BuildFidelity::kExact);
  const MonteCarloResult fast = RunMonteCarlo(tight, d, evaluator, 200, 42, 2);
  INFO("exact " << exact.passed << " passed; fast " << fast.passed << " with " << fast.fidelity.exact_builds
                << " exact builds, bound " << fast.fidelity.bound);
  CHECK(exact.passed > 40);
  CHECK(exact.passed < 160);
  CHECK(fast.passed == exact.passed);
  CHECK(fast.fidelity.exact_builds > 32);  // the builds near the limit ran exactly
}

TEST_CASE("requirement margin: the kick's term and the smooth terms, a hand calculation") {
  // max_error 0.02 m/s, max_lag 0.1 s: the kick is harmless below a peak of 0.005 m/s and must
  // settle within max(10 input periods, 2 max_lag) = max(10/50 Hz, 0.2 s) = 0.2 s.
  Spec spec = Hobby().spec;
  spec.requirements.max_error = MetresPerSecond(0.02);
  spec.requirements.max_lag = Second(0.1);
  ProfileScore hold;
  hold.profile = "hold";
  hold.steady = true;
  hold.metrics.rmse_m_s = 0.004;  // 1 − 0.004/0.02 = 0.8
  ProfileScore kick = hold;
  kick.profile = "kick";
  kick.metrics.rmse_m_s = 0.002;  // 0.9
  kick.ringing.kicked = true;
  kick.ringing.input_hz = 50.0;
  kick.ringing.peak_m_s = 0.0075;  // harmless: 1 − 0.0075/0.005 = −0.5
  kick.ringing.damping = 0.25;     // 0.25/0.2 − 1 = 0.25
  kick.ringing.settle_s = 0.15;    // 1 − 0.15/0.2 = 0.25
  CHECK(KickMargin(spec, kick.ringing) == Approx(0.25));
  kick.ringing.settle_s = 0.18;  // 1 − 0.18/0.2 = 0.1: settling binds
  CHECK(KickMargin(spec, kick.ringing) == Approx(0.1));
  // Past twice the limit a settling time counts as never (the kick is read only that far):
  // 1 − 0.5/0.2 = −1.5 is held at −1, the margin of a kick that never settles.
  kick.ringing.peak_m_s = 0.02;  // far from harmless: 1 − 0.02/0.005 = −3
  kick.ringing.settle_s = 0.5;
  CHECK(KickMargin(spec, kick.ringing) == Approx(-1.0));
  kick.ringing.settle_s = -1.0;
  CHECK(KickMargin(spec, kick.ringing) == Approx(-1.0));
  kick.ringing.settle_s = 0.3;  // 1 − 0.3/0.2 = −0.5, within twice the limit: as it was
  CHECK(KickMargin(spec, kick.ringing) == Approx(-0.5));
  kick.ringing.peak_m_s = 0.0075;
  kick.ringing.settle_s = 0.18;
  kick.ringing.peak_m_s = 0.002;  // harmless, 1 − 0.002/0.005 = 0.6, whatever the ringing
  kick.ringing.damping = 0.05;
  CHECK(KickMargin(spec, kick.ringing) == Approx(0.6));
  CHECK(KickMargin(spec, hold.ringing) == 1.0);  // no kick measured
  const std::vector<ProfileScore> scores{hold, kick};
  CHECK(SmoothRequirementMargin(spec, scores) == Approx(0.8));
  CHECK(RequirementMargin(spec, scores) == Approx(0.6));
  kick.ringing.peak_m_s = 0.0075;
  // Not harmless (−0.5), damping 0.05/0.2 − 1 = −0.75 under settling's 0.1: the kick's term is −0.5.
  CHECK(RequirementMargin(spec, {hold, kick}) == Approx(-0.5));
  kick.locked = false;
  CHECK(RequirementMargin(spec, {hold, kick}) == -1.0);
  CHECK(SmoothRequirementMargin(spec, {hold, kick}) == -1.0);
}

TEST_CASE("Monte Carlo: a kick the model cannot predict runs exactly on every build that could pass, and the count is the exact one") {
  // The two-channel kit: its phase kick's damping swings between about 0.3 and 1 (no second
  // swing) from build to build and disc to disc, so the whole margin disagreed by about 0.4 and
  // every build used to run exactly. Its other figures the model predicts within 0.01.
  // The design of the exact search (stop 27's parts): the default search's (stop 28) has another
  // loop, whose kick the model predicts, so it no longer exercises the kick-only path.
  const Spec spec = LoadSpecFile(test::SourcePath("designs/quadrature-2wd.json"));
  DesignOptions o;
  o.validate = false;
  o.search_fidelity = RunFidelity::kExact;
  const DesignResult r = RunDesign(spec, "quadrature-2wd.json", ChipLibrary::Builtin(), o);
  REQUIRE(r.feasible);
  const Spec& s = r.check.spec;
  const Evaluator evaluator(Experiment(s, DesignProfiles(s, r.check.window), o.seed));
  const CircuitDesign& d = r.chosen.snapped;
  const MonteCarloResult exact = RunMonteCarlo(s, d, evaluator, 200, 42, 2, BuildFidelity::kExact);
  const MonteCarloResult fast = RunMonteCarlo(s, d, evaluator, 200, 42, 2);
  INFO("kick margin difference " << fast.fidelity.margin_difference_with_kick << ", other figures' "
                                 << fast.fidelity.max_margin_difference << ", bound " << fast.fidelity.bound);
  REQUIRE(fast.fidelity.model == "linearised");
  CHECK(fast.fidelity.kick_exact_builds > 100);
  // A build is counted once: run in full, or on its kick alone, or predicted.
  CHECK(fast.fidelity.exact_builds + fast.fidelity.kick_exact_builds <= 200);
  CHECK(fast.fidelity.checked_builds == 48);  // 16 worst, 16 random, 16 worst without the kick
  CHECK(fast.fidelity.margin_difference_with_kick > 0.2);
  CHECK(fast.fidelity.max_margin_difference < fast.fidelity.margin_difference_with_kick);
  CHECK(fast.fidelity.exact_builds < 100);
  CHECK(fast.passed == exact.passed);
  CHECK(fast.worst_rmse_m_s == Approx(exact.worst_rmse_m_s).epsilon(0.05));
  // Where the model does predict the kick (the hobby kit), it is not run on its own.
  const Fixture& h = Hobby();
  CHECK(RunMonteCarlo(h.spec, h.design.chosen.snapped, h.evaluator, 200, 42, 2).fidelity.kick_exact_builds == 0);
}

}  // namespace tachopll
