#include "design/monte_carlo.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "chips/passive_library.hpp"
#include "design/calibration.hpp"
#include "design/constraints.hpp"
#include "design/linearised_build_model.hpp"
#include "design/parallel_for.hpp"
#include "design/requirements.hpp"
#include "sim/random.hpp"

namespace tachopll {
namespace {

struct Build {
  bool pass{false};
  std::string why;  // the first failure ("" when it passes)
  double rmse{0.0}, lag{0.0}, margin{0.0}, temperature{0.0};
  double requirement_margin{0.0};  // RequirementMargin of its scores
  double smooth_margin{0.0};       // SmoothRequirementMargin: without the kick's ringing terms
  double kick_margin{1.0};         // the least KickMargin of its profiles
  bool locked{true}, constraints_ok{true};
  bool exact{false};       // simulated itself (not predicted by the linearised model)
  bool kick_exact{false};  // its phase-kick profile simulated itself, the rest predicted
};

// The tempco range of a part (relative per °C): ±ppm for resistors, the dielectric's for
// capacitors (by the role their reference designator has: C1 timing, C2 loop, others post).
std::pair<double, double> TempcoRange(const Spec& spec, const std::string& ref, bool resistor, double value) {
  const PassiveLibrary& lib = PassiveLibrary::Builtin();
  if (resistor) {
    const double tc = (ref == "RV1" ? lib.Trimmer().tempco_ppm : lib.Resistors(spec.parts.smd).tempco_ppm) * 1e-6;
    return {-tc, tc};
  }
  const Dielectric* d = lib.DielectricFor(PassiveLibrary::RoleOf(ref), value, spec.parts.smd, spec.SupplyMaxV());
  if (d == nullptr) return {0.0, 0.0};
  return {d->tempco_min_ppm * 1e-6, d->tempco_max_ppm * 1e-6};
}

}  // namespace

std::vector<BuildAxis> BuildAxes(const Spec& spec, const CircuitDesign& design) {
  std::vector<BuildAxis> axes;
  const auto band = [](double tol) { return std::pair{1.0 - tol, 1.0 + tol}; };
  CircuitDesign d = design;
  d.ForEachPart([&](const std::string& ref, bool resistor, double& value) {
    const auto [flo, fhi] = band(resistor ? spec.parts.resistor_tolerance : spec.parts.capacitor_tolerance);
    axes.push_back({ref + ".factor", flo, fhi, true});
    const auto [tlo, thi] = TempcoRange(spec, ref, resistor, value);
    axes.push_back({ref + ".tempco", tlo, thi, false});
  });
  if (design.trim.present()) {
    const auto [flo, fhi] = band(spec.parts.resistor_tolerance);
    axes.push_back({"R1.factor", flo, fhi, true});
    const auto [tlo, thi] = TempcoRange(spec, "R1", true, 0.0);
    axes.push_back({"R1.tempco", tlo, thi, false});
    const auto [plo, phi] = band(PassiveLibrary::Builtin().Trimmer().tolerance);
    axes.push_back({"RV1.factor", plo, phi, true});
  }
  const ChipModel& chip = *design.chip;
  const double vdd = design.vdd.value();
  axes.push_back({"chip.spread", 1.0 - chip.spread_slow, 1.0 + chip.spread_fast, true});
  axes.push_back({"chip.tempco", chip.tempco_min(vdd), chip.tempco_max(vdd), false});
  axes.push_back({"chip.threshold", chip.threshold_shift_min_v, chip.threshold_shift_max_v, true});
  axes.push_back({"chip.bow", -chip.linearity(vdd), chip.linearity(vdd), true});
  const auto [slo, shi] = band(spec.pll.supply_tolerance);
  axes.push_back({"supply", slo, shi, true});
  axes.push_back({"temperature", spec.environment.temperature_min_c, spec.environment.temperature_max_c, true});
  axes.push_back({"leakage", -1.0, 1.0, true});
  axes.push_back({"c2.insulation", 0.0, 1.0, true});
  return axes;
}

BuildVariation VariationAt(const std::vector<BuildAxis>& axes, const std::vector<double>& x) {
  BuildVariation v;
  for (size_t k = 0; k < axes.size(); ++k) {
    const std::string& name = axes[k].name;
    const size_t dot = name.find('.');
    const std::string head = name.substr(0, dot), tail = dot == std::string::npos ? "" : name.substr(dot + 1);
    if (head == "chip") {
      (tail == "spread" ? v.chip_spread : tail == "tempco" ? v.chip_tempco_per_c
                        : tail == "threshold" ? v.threshold_shift_v : v.bow) = x[k];
    } else if (name == "supply") {
      v.supply = x[k];
    } else if (name == "temperature") {
      v.temperature_c = x[k];
    } else if (name == "leakage") {
      v.leakage_fraction = x[k];
    } else if (name == "c2.insulation") {
      v.c2_insulation_fraction = x[k];
    } else {
      (tail == "factor" ? v.parts[head].factor : v.parts[head].tempco_per_c) = x[k];
    }
  }
  return v;
}

std::vector<double> DrawCoordinates(const std::vector<BuildAxis>& axes, std::uint64_t seed, int i) {
  NormalSource rng(seed * 1000003ull + static_cast<std::uint64_t>(i));
  std::vector<double> x;
  x.reserve(axes.size());
  for (const BuildAxis& a : axes) x.push_back(a.lo + (a.hi - a.lo) * rng.Uniform());
  return x;
}

BuildVariation DrawBuild(const Spec& spec, const CircuitDesign& design, std::uint64_t seed, int i) {
  const std::vector<BuildAxis> axes = BuildAxes(spec, design);
  return VariationAt(axes, DrawCoordinates(axes, seed, i));
}

RunningBoard BoardOf(const Spec& spec, const CircuitDesign& design, const BuildVariation& v) {
  // Brought up and calibrated at the calibration temperature with the design's calibration
  // scheme (its number of points), then run where the draw put it.
  CircuitDesign board = AtCalibration(design, v);
  board.calibration = CalibrateAt(spec, board, CalibrationSpeeds(spec, CalibrationPointCount(design.calibration)));
  RunningBoard out{AtTemperature(board, v, spec.environment.calibration_c), 0.0};
  const double leak = design.chip->Comparator(design.comparator).LeakageAt(v.temperature_c).value();
  // C2's insulation leaks C·V/(R_is·C) at most (the datasheet's minimum R_is·C), taken at VDD:
  // always towards 0 V, beside the comparator's 3-state leakage of either sign.
  const Dielectric* c2 = PassiveLibrary::Builtin().DielectricFor("loop", out.design.filter.c2.value(),
                                                                  spec.parts.smd, spec.SupplyMaxV());
  const double insulation = c2 != nullptr ? out.design.filter.c2.value() * out.design.vdd.value() / c2->insulation_s : 0.0;
  out.c2_leakage_a = leak * v.leakage_fraction - insulation * v.c2_insulation_fraction;
  return out;
}

PllCircuit BuildOf(const Spec& spec, const CircuitDesign& design, const BuildVariation& v) {
  const RunningBoard b = BoardOf(spec, design, v);
  PllCircuit c = BuildCircuit(spec, b.design);
  c.pc2_leakage = Ampere(b.c2_leakage_a);
  return c;
}

namespace {

// Below this many builds every build runs exactly (the model's own runs would cost as much).
constexpr int kMinModelBuilds = 100;
// The builds re-run exactly to measure the model's disagreement: the lowest predicted margins
// and as many drawn at random from the rest.
constexpr int kWorstChecked = 16;
constexpr int kRandomChecked = 16;
// The stated bound is the largest disagreement seen, times this, and at least kMinBound; builds
// whose predicted margin lies within it are re-run exactly. Beyond kMaxBound the model is not
// used (every build runs exactly).
constexpr double kBoundSafety = 1.5;
constexpr double kMinBound = 0.02;
constexpr double kMaxBound = 0.5;

Build FromScores(const Spec& spec, const std::vector<ProfileScore>& scores) {
  Build out;
  out.why = FirstFailure(spec, scores);
  out.pass = out.why.empty();
  out.margin = 1e9;
  out.requirement_margin = RequirementMargin(spec, scores);
  out.smooth_margin = SmoothRequirementMargin(spec, scores);
  for (const ProfileScore& sc : scores) out.kick_margin = std::min(out.kick_margin, KickMargin(spec, sc.ringing));
  for (const ProfileScore& sc : scores) {
    out.rmse = std::max(out.rmse, sc.metrics.rmse_m_s);
    if (!sc.steady) out.lag = std::max(out.lag, sc.metrics.lag_s);
    out.locked = out.locked && sc.locked;
    out.margin = std::min(out.margin, sc.min_phase_margin_rad);
  }
  return out;
}

// The static constraints of the build's own parts (exact at every fidelity), folded into its
// verdict.
void ApplyConstraints(const Spec& spec, const FrequencyWindow& w, const CircuitDesign& design,
                      const BuildVariation& v, Build& out) {
  CircuitDesign board = AtTemperature(AtCalibration(design, v), v, spec.environment.calibration_c);
  const std::vector<Finding> broken = BuildViolations(spec, w, board);
  out.constraints_ok = broken.empty();
  if (!broken.empty() && out.why.empty()) out.why = broken.front().code;
  out.pass = out.why.empty();
  out.temperature = v.temperature_c;
}

MonteCarloResult Summarise(const std::vector<Build>& results) {
  MonteCarloResult mc;
  mc.builds = static_cast<int>(results.size());
  mc.worst_phase_margin_rad = 1e9;
  for (const Build& b : results) {
    mc.passed += b.pass;
    mc.worst_rmse_m_s = std::max(mc.worst_rmse_m_s, b.rmse);
    mc.worst_lag_s = std::max(mc.worst_lag_s, b.lag);
    mc.unlocked_builds += !b.locked;
    mc.constraint_builds += !b.constraints_ok;
    mc.worst_phase_margin_rad = std::min(mc.worst_phase_margin_rad, b.margin);
    mc.rmse_per_build.push_back(b.rmse);
    mc.temperature_per_build.push_back(b.temperature);
    if (!b.why.empty()) ++mc.failures[b.why];
  }
  if (mc.builds == 0) mc.worst_phase_margin_rad = 0;
  mc.yield = mc.builds ? static_cast<double>(mc.passed) / mc.builds : 0.0;
  std::vector<double> sorted = mc.rmse_per_build;
  std::sort(sorted.begin(), sorted.end());
  if (!sorted.empty()) mc.p95_rmse_m_s = sorted[static_cast<size_t>(0.95 * (sorted.size() - 1))];
  mc.includes = {"parts", "chip_spread", "supply", "leakage", "temperature", "dielectric"};
  return mc;
}

// Build i's disc: its encoder's hole errors and jitter, a fresh draw per build.
std::uint64_t DiscOf(std::uint64_t seed, int i) { return seed * 7919ull + static_cast<std::uint64_t>(i) + 1; }

// The builds the model is checked on: the kWorstChecked lowest predicted margins (ties by index)
// and kRandomChecked others drawn with the seed.
std::vector<int> CheckedBuilds(const std::vector<Build>& predicted, std::uint64_t seed) {
  const int n = static_cast<int>(predicted.size());
  std::vector<int> order(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<size_t>(i)] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return predicted[static_cast<size_t>(a)].requirement_margin < predicted[static_cast<size_t>(b)].requirement_margin;
  });
  std::vector<int> chosen(order.begin(), order.begin() + std::min(n, kWorstChecked));
  std::vector<int> rest(order.begin() + std::min(n, kWorstChecked), order.end());
  std::sort(rest.begin(), rest.end());
  NormalSource rng(seed * 2654435761ull + 17);
  for (int k = 0; k < kRandomChecked && !rest.empty(); ++k) {
    const size_t j = std::min(rest.size() - 1, static_cast<size_t>(rng.Uniform() * static_cast<double>(rest.size())));
    chosen.push_back(rest[j]);
    rest.erase(rest.begin() + static_cast<long>(j));
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

}  // namespace

MonteCarloResult RunMonteCarlo(const Spec& spec, const CircuitDesign& design,
                               const Evaluator& evaluator, int builds, std::uint64_t seed,
                               int threads, BuildFidelity wanted) {
  const FrequencyWindow w = ComputeFrequencyWindow(spec);
  const std::vector<BuildAxis> axes = BuildAxes(spec, design);
  std::vector<std::vector<double>> xs;
  for (int i = 0; i < builds; ++i) xs.push_back(DrawCoordinates(axes, seed, i));
  // Build i exactly: the event-driven simulator on its own disc (its hole errors a fresh draw).
  const auto exact = [&](int i) {
    const BuildVariation v = VariationAt(axes, xs[static_cast<size_t>(i)]);
    Build out = FromScores(spec, evaluator.Score(BuildOf(spec, design, v), DiscOf(seed, i)));
    ApplyConstraints(spec, w, design, v, out);
    out.exact = true;
    return out;
  };
  std::vector<Build> results(static_cast<size_t>(builds));
  MonteCarloFidelity fidelity;
  const auto all_exact = [&](const std::string& why) {
    ParallelFor(builds, threads, [&](int i) { results[static_cast<size_t>(i)] = exact(i); });
    fidelity.model = "exact";
    fidelity.reason = why;
  };
  std::optional<LinearisedBuildModel> model;
  if (wanted == BuildFidelity::kExact) {
    all_exact("asked for");
  } else if (builds < kMinModelBuilds) {
    all_exact(fmt::format("fewer than {} builds", kMinModelBuilds));
  } else {
    model.emplace(spec, design, evaluator, axes, threads);
    fidelity.model_runs = model->exact_runs();
    if (!model->valid()) all_exact("a part's extreme changes the reference run's lock or slips: not linearisable");
  }
  if (model && model->valid()) {
    std::vector<Build> predicted(static_cast<size_t>(builds));
    ParallelFor(builds, threads, [&](int i) {
      Build b = FromScores(spec, model->Predict(xs[static_cast<size_t>(i)]));
      ApplyConstraints(spec, w, design, VariationAt(axes, xs[static_cast<size_t>(i)]), b);
      predicted[static_cast<size_t>(i)] = b;
    });
    results = predicted;
    // Measure the disagreement on the worst and on random builds, then re-run every build whose
    // predicted margin lies within the stated bound of the requirement (either side): the others
    // pass or fail by more than the model's measured error.
    const std::vector<int> checked = CheckedBuilds(predicted, seed);
    fidelity.checked_builds = static_cast<int>(checked.size());
    std::vector<Build> checks(checked.size());
    ParallelFor(static_cast<int>(checked.size()), threads,
                [&](int k) { checks[static_cast<size_t>(k)] = exact(checked[static_cast<size_t>(k)]); });
    double smooth_difference = 0.0;
    const auto compare = [&](int i, const Build& e) {
      const Build& p = predicted[static_cast<size_t>(i)];
      fidelity.max_margin_difference =
          std::max(fidelity.max_margin_difference, std::abs(e.requirement_margin - p.requirement_margin));
      smooth_difference = std::max(smooth_difference, std::abs(e.smooth_margin - p.smooth_margin));
      if (e.rmse > 0) fidelity.max_rel_difference = std::max(fidelity.max_rel_difference, std::abs(e.rmse - p.rmse) / e.rmse);
      results[static_cast<size_t>(i)] = e;
    };
    for (size_t k = 0; k < checked.size(); ++k) compare(checked[k], checks[k]);
    fidelity.bound = std::max(kMinBound, kBoundSafety * fidelity.max_margin_difference);
    double smooth_bound = std::max(kMinBound, kBoundSafety * smooth_difference);
    const Experiment& ex = evaluator.experiment();
    const std::optional<size_t> kick = ex.Find(ProfileId::kPhaseKickMinSpeed);
    // The kick path: the kick's ringing figures (damping, settling time) jump where a swing
    // crosses the measure's thresholds, and move with the disc, so no linearisation predicts
    // them. Where they are what widens the bound, the kick profile can run exactly on its own, on
    // the build's own disc, for every build that could pass, and the build is judged on its exact
    // kick and its predicted other profiles: its margin's error is then the other figures', and
    // only a build whose kick passes and whose other figures lie within their bound of a limit is
    // re-run in full. It is taken where that is less work (edges and samples) than re-running the
    // builds within the whole margin's bound (every build, past kMaxBound).
    bool kick_path = false;
    if (kick && smooth_bound <= kMaxBound && smooth_bound < fidelity.bound) {
      double build_work = 0.0;
      for (size_t p = 0; p < ex.size(); ++p) build_work += ExpectedRunWork(ex.at(p), ex.at(p).t_begin);
      const double kick_work = ExpectedRunWork(ex.at(*kick), ex.at(*kick).t_begin);
      double whole = fidelity.bound <= kMaxBound ? 0.0 : builds * build_work;
      double with_kick = kWorstChecked * build_work;  // the extra check builds below
      for (int i = 0; i < builds; ++i) {
        const Build& p = predicted[static_cast<size_t>(i)];
        if (results[static_cast<size_t>(i)].exact) continue;
        if (fidelity.bound <= kMaxBound && std::abs(p.requirement_margin) <= fidelity.bound) whole += build_work;
        if (p.smooth_margin >= -smooth_bound) with_kick += kick_work;
        if (std::abs(p.smooth_margin) <= smooth_bound) with_kick += build_work;
      }
      kick_path = with_kick < whole;
    }
    bool usable = fidelity.bound <= kMaxBound;
    if (kick_path) {
      // The check builds were the worst by the whole margin, which the kick's figures set here:
      // the other figures are checked on their own worst too.
      std::vector<int> by_smooth;
      for (int i = 0; i < builds; ++i) {
        if (!results[static_cast<size_t>(i)].exact) by_smooth.push_back(i);
      }
      std::stable_sort(by_smooth.begin(), by_smooth.end(), [&](int a, int b) {
        return predicted[static_cast<size_t>(a)].smooth_margin < predicted[static_cast<size_t>(b)].smooth_margin;
      });
      by_smooth.resize(std::min<size_t>(by_smooth.size(), kWorstChecked));
      std::vector<Build> more(by_smooth.size());
      ParallelFor(static_cast<int>(by_smooth.size()), threads,
                  [&](int k) { more[static_cast<size_t>(k)] = exact(by_smooth[static_cast<size_t>(k)]); });
      for (size_t k = 0; k < by_smooth.size(); ++k) compare(by_smooth[k], more[k]);
      fidelity.checked_builds += static_cast<int>(by_smooth.size());
      smooth_bound = std::max(kMinBound, kBoundSafety * smooth_difference);
      if (smooth_bound <= kMaxBound) {
        std::vector<int> todo;
        for (int i = 0; i < builds; ++i) {
          if (!results[static_cast<size_t>(i)].exact && predicted[static_cast<size_t>(i)].smooth_margin >= -smooth_bound) {
            todo.push_back(i);
          }
        }
        std::vector<Build> merged(todo.size());
        ParallelFor(static_cast<int>(todo.size()), threads, [&](int k) {
          const int i = todo[static_cast<size_t>(k)];
          const std::vector<double>& x = xs[static_cast<size_t>(i)];
          const BuildVariation v = VariationAt(axes, x);
          std::vector<ProfileScore> scores = model->Predict(x);
          scores.at(*kick) = ex.RunAndScore(BuildOf(spec, design, v), *kick, DiscOf(seed, i));
          Build b = FromScores(spec, scores);
          ApplyConstraints(spec, w, design, v, b);
          b.kick_exact = true;
          merged[static_cast<size_t>(k)] = b;
        });
        for (size_t k = 0; k < todo.size(); ++k) results[static_cast<size_t>(todo[k])] = merged[k];
        fidelity.margin_difference_with_kick = fidelity.max_margin_difference;
        fidelity.max_margin_difference = smooth_difference;
        fidelity.bound = smooth_bound;
        usable = true;
      } else {
        usable = false;
      }
    }
    if (!usable) {
      all_exact(fmt::format("the linearised model disagreed by {:.2f} in requirement margin (the fraction of a limit left, e.g. 1 − RMSE/max_error) on its check builds{}", fidelity.max_margin_difference,
                            kick_path ? fmt::format(", by {:.2f} without the phase kick's ringing", smooth_difference) : ""));
    } else {
      std::vector<int> rerun;
      for (int i = 0; i < builds; ++i) {
        const Build& r = results[static_cast<size_t>(i)];
        if (r.exact) continue;
        const bool near = r.kick_exact ? r.kick_margin >= 0 && std::abs(r.smooth_margin) <= fidelity.bound
                                       : std::abs(predicted[static_cast<size_t>(i)].requirement_margin) <= fidelity.bound;
        if (near) rerun.push_back(i);
      }
      std::vector<Build> again(rerun.size());
      ParallelFor(static_cast<int>(rerun.size()), threads,
                  [&](int k) { again[static_cast<size_t>(k)] = exact(rerun[static_cast<size_t>(k)]); });
      for (size_t k = 0; k < rerun.size(); ++k) results[static_cast<size_t>(rerun[k])] = again[k];
      fidelity.model = "linearised";
    }
  }
  MonteCarloResult mc = Summarise(results);
  for (const Build& b : results) {
    fidelity.exact_builds += b.exact;
    fidelity.kick_exact_builds += b.kick_exact && !b.exact;
  }
  mc.fidelity = fidelity;
  if (evaluator.experiment().ImperfectDisc()) mc.includes.push_back("disc");
  return mc;
}

}  // namespace tachopll
