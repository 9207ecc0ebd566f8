#include "design/nlopt_minimizer.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

namespace tachopll {

TEST_CASE("Known minima: Rosenbrock and a shifted quadratic (NLopt test/testfuncs.h style)") {
  // Rosenbrock: f = (1 − x)² + 100(y − x²)², minimum 0 at (1, 1).
  const Objective rosenbrock = [](const std::vector<double>& x) {
    return std::pow(1 - x[0], 2) + 100 * std::pow(x[1] - x[0] * x[0], 2);
  };
  MinimizerOptions o;
  const MinimizationSummary r = Minimize(rosenbrock, {-1.2, 1.0}, {-2, -2}, {2, 2}, o);
  CHECK(r.x[0] == Approx(1.0).margin(1e-4));
  CHECK(r.x[1] == Approx(1.0).margin(1e-4));
  CHECK(r.final_cost < 1e-8);
  CHECK(r.final_cost <= r.initial_cost);
  CHECK(r.termination != TerminationType::kFailure);
  CHECK_THAT(r.BriefReport(), Catch::Contains("LN_BOBYQA"));

  // Quadratic with its minimum on a bound: the box holds.
  const Objective q = [](const std::vector<double>& x) { return std::pow(x[0] - 5.0, 2); };
  const MinimizationSummary b = Minimize(q, {0.0}, {-1.0}, {3.0}, o);
  CHECK(b.x[0] == Approx(3.0).margin(1e-6));
}

TEST_CASE("Seeded runs are deterministic") {
  const Objective f = [](const std::vector<double>& x) {
    return std::sin(3 * x[0]) + std::cos(2 * x[1]) + 0.1 * (x[0] * x[0] + x[1] * x[1]);
  };
  MinimizerOptions o;
  o.seed = 7;
  const MinimizationSummary a = Minimize(f, {0.5, 0.5}, {-3, -3}, {3, 3}, o);
  const MinimizationSummary b = Minimize(f, {0.5, 0.5}, {-3, -3}, {3, 3}, o);
  CHECK(a.x == b.x);
  CHECK(a.evaluations == b.evaluations);
}

TEST_CASE("An exception in the objective stops the run and reaches the caller") {
  int calls = 0;
  const Objective bad = [&calls](const std::vector<double>& x) -> double {
    if (++calls > 3) throw std::runtime_error("objective failed");
    return x[0] * x[0];
  };
  MinimizerOptions o;
  o.global_algorithm = "";
  CHECK_THROWS_WITH(Minimize(bad, {0.0}, {-1.0}, {1.0}, o), "objective failed");
}

TEST_CASE("A stage gives up after its probe when no cost comes within the bar, and runs on when one does") {
  // f = 10 + (x − 1)²: its minimum, 10, never comes within a bar of 5, so DIRECT-L stops after
  // give_up_after evaluations (x0's counted) with the best point it has, and no local stage runs.
  const Objective above = [](const std::vector<double>& x) { return 10.0 + std::pow(x[0] - 1.0, 2); };
  int calls = 0;
  const Objective counted = [&](const std::vector<double>& x) {
    ++calls;
    return above(x);
  };
  MinimizerOptions o;
  o.global_algorithm = "GN_DIRECT_L";
  o.seed_each_stage = false;
  o.global_max_evaluations = 100;
  o.give_up_after = 12;
  o.give_up_above = 5.0;
  const MinimizationSummary g = Minimize(counted, {0.0}, {-3.0}, {3.0}, o);
  CHECK(g.termination == TerminationType::kGaveUp);
  CHECK(g.evaluations == 12);
  CHECK(calls == 12);
  CHECK(g.final_cost >= 10.0);
  CHECK(g.final_cost == Approx(above(g.x)));
  CHECK_THAT(g.BriefReport(), Catch::Contains("STOPPED EARLY") && Catch::Contains("stopped early after 12 evaluations"));
  CHECK_THAT(g.message, !Catch::Contains("LN_BOBYQA"));

  // The same function under a bar of 10.5: x0 (f = 11) is above it, DIRECT-L's first thirds
  // (x = ±2/3: f = 10.11, 12.8) come under it before the 12th evaluation, so the search runs to
  // its own end and BOBYQA polishes the minimum at x = 1.
  o.give_up_above = 10.5;
  const MinimizationSummary r = Minimize(above, {0.0}, {-3.0}, {3.0}, o);
  CHECK(r.termination != TerminationType::kGaveUp);
  CHECK(r.x[0] == Approx(1.0).margin(1e-3));
  CHECK(r.evaluations > 12);
}

}  // namespace tachopll
