#include "design/monte_carlo.hpp"

#include <algorithm>
#include <cmath>


#include "design/parallel_for.hpp"
#include "sim/random.hpp"

namespace tachopll {

bool MeetsRequirements(const Spec& spec, const std::vector<ProfileScore>& scores) {
  for (const ProfileScore& s : scores) {
    if (!s.locked) return false;
    if (s.metrics.rmse_m_s > spec.requirements.max_error.value()) return false;
    if (!s.steady && s.metrics.lag_s > spec.requirements.max_lag.value()) return false;
  }
  return true;
}

MonteCarloResult RunMonteCarlo(const Spec& spec, const CircuitDesign& design,
                               const Evaluator& evaluator, int builds, std::uint64_t seed,
                               int threads) {
  struct Build {
    bool pass{false};
    double rmse{0.0}, lag{0.0}, margin{0.0};
    bool locked{true};
  };
  std::vector<Build> results(static_cast<size_t>(builds));
  const double rtol = spec.parts.resistor_tolerance, ctol = spec.parts.capacitor_tolerance;
  const double spread = design.chip->part_to_part_spread;
  const double leak_max =
      design.chip->phase_comparators.at(design.comparator).tristate_leakage.value();
  ParallelFor(builds, threads, [&](int i) {
    {
      NormalSource rng(seed * 1000003ull + static_cast<std::uint64_t>(i));
      auto within = [&](double tol) { return 1.0 + tol * (2.0 * rng.Uniform() - 1.0); };
      CircuitDesign b = design;
      b.vco.r1 = b.vco.r1 * within(rtol);
      if (std::isfinite(b.vco.r2.value())) b.vco.r2 = b.vco.r2 * within(rtol);
      // The chip's spread scales its VCO frequency: applied as a factor on C1's effect.
      b.vco.c1 = b.vco.c1 * within(ctol) / within(spread);
      b.filter.r3 = b.filter.r3 * within(rtol);
      b.filter.r4 = b.filter.r4 * within(rtol);
      b.filter.c2 = b.filter.c2 * within(ctol);
      for (PostFilterStage& p : b.filter.post) {
        p.r = p.r * within(rtol);
        p.c = p.c * within(ctol);
      }
      b.vdd = spec.pll.supply * within(spec.pll.supply_tolerance);
      Spec s = spec;
      s.pll.supply = b.vdd;
      b.calibration = TwoPointCalibration(s, b);
      PllCircuit c = BuildCircuit(s, b);
      c.pc2_leakage = Ampere(leak_max * (2.0 * rng.Uniform() - 1.0));
      const std::vector<ProfileScore> scores = evaluator.Score(c);
      Build& out = results[static_cast<size_t>(i)];
      out.pass = MeetsRequirements(spec, scores);
      out.margin = 1e9;
      for (const ProfileScore& sc : scores) {
        out.rmse = std::max(out.rmse, sc.metrics.rmse_m_s);
        if (!sc.steady) out.lag = std::max(out.lag, sc.metrics.lag_s);
        out.locked = out.locked && sc.locked;
        out.margin = std::min(out.margin, sc.min_phase_margin_rad);
      }
    }
  });

  MonteCarloResult mc;
  mc.builds = builds;
  mc.worst_phase_margin_rad = 1e9;
  for (const Build& b : results) {
    mc.passed += b.pass;
    mc.worst_rmse_m_s = std::max(mc.worst_rmse_m_s, b.rmse);
    mc.worst_lag_s = std::max(mc.worst_lag_s, b.lag);
    mc.unlocked_builds += !b.locked;
    mc.worst_phase_margin_rad = std::min(mc.worst_phase_margin_rad, b.margin);
    mc.rmse_per_build.push_back(b.rmse);
  }
  if (builds == 0) mc.worst_phase_margin_rad = 0;
  mc.yield = builds ? static_cast<double>(mc.passed) / builds : 0.0;
  std::vector<double> sorted = mc.rmse_per_build;
  std::sort(sorted.begin(), sorted.end());
  if (!sorted.empty()) mc.p95_rmse_m_s = sorted[static_cast<size_t>(0.95 * (sorted.size() - 1))];
  return mc;
}

}  // namespace tachopll
