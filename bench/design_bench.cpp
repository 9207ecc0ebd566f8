// Design benchmark: the wall time of a full `tachopll design` computation (check, every topology
// optimised on the exact simulator, E-series snapping, validation, disc sweep, 1000 Monte Carlo
// builds at the multi-fidelity of design/monte_carlo.hpp, the method table) on all cores, per
// stage, plus the rendering of the files it writes (report, plots, feasibility maps, BOM, netlist,
// KiCad files); ratios and targets are on the sum, what the user waits for, with the work budget's
// estimate beside it:
//   1. the sample robots, and issue 12's 42 kHz example (the fast AMR behind 20:1 on 0.15 m wheels);
//   2. a family derived from the Pioneer 2-DX with the encoder's top frequency f_emax stepped
//      log-evenly from 10 Hz to 200 kHz (holes = f_emax·π·d/(g·v_max); the motor's bandwidth
//      capped at f_emin/5 so that the window stays open), with each design's ratio to the
//      Pioneer's time. A spec the work budget would refuse (design/work_budget.hpp) is reported
//      with its estimate; the first within 1.5x of the budget is run past it too;
//   3. the exact runs at each sweep point: how many exact evaluations fit in the target, and the
//      time of issue 12's scheme (finalists, winner, worst Monte Carlo builds) with no search;
//   4. the search on the averaged model against the exact search.
// Targets (issue 12): the Pioneer in <= 1.5 s, every spec up to 200 kHz in <= 2x the Pioneer.
// Run by scripts/bench.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "design/complete_design.hpp"
#include "design/designer.hpp"
#include "design/hand_design.hpp"
#include "design/objective.hpp"
#include "design/spec_check.hpp"
#include "design/topology_search.hpp"
#include "design/work_budget.hpp"
#include "report/design_files.hpp"
#include "sim/heap_tuning.hpp"
#include "spec/spec_json.hpp"
#include "window/frequency_window.hpp"

using namespace tachopll;

namespace {

struct Timed {
  DesignResult result;
  double seconds{0.0};  ///< RunDesign: check, search, validation, Monte Carlo, disc, method table
  double files_s{0.0};  ///< DesignFiles: the report, its plots and maps, BOM, netlist, KiCad files
  double Command() const { return seconds + files_s; }
};

// The best of `repeats` designs; with `spec_json`, the files `tachopll design` writes are rendered
// too (not written), so that Command() is what the user waits for less the process start.
Timed Design(const Spec& spec, const std::string& name, int repeats, DesignOptions options = {},
             const nlohmann::json* spec_json = nullptr) {
  Timed best;
  best.seconds = 1e9;
  for (int i = 0; i < repeats; ++i) {
    DesignResult r = RunDesign(spec, name, ChipLibrary::Builtin(), options);
    double files_s = 0.0;
    if (spec_json) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto files = DesignFiles(r, *spec_json, name);
      files_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    if (r.times.total + files_s < best.Command()) best = {std::move(r), r.times.total, files_s};
  }
  return best;
}

std::string Stages(const StageTimes& t) {
  return fmt::format("optimise {:.2f}, validate {:.2f}, Monte Carlo {:.2f}, disc {:.2f}", t.optimise + t.hand,
                     t.validate, t.tolerance, t.disc);
}

// The sweep's spec k of kSweepPoints: the Pioneer with f_emax = 10 Hz·(2e4)^(k/(kSweepPoints − 1))
// (holes rounded) and the motor's bandwidth capped at f_emin/5.
constexpr int kSweepPoints = 9;
struct SweepSpec {
  Spec spec;
  nlohmann::json json;
  double f_emax{0.0};
};
SweepSpec SweepPoint(const LoadedSpec& pioneer, int k) {
  SweepSpec out{pioneer.spec, pioneer.json, 0.0};
  Spec& spec = out.spec;
  const double d = spec.wheel.diameter.value(), g = spec.encoder.turns_per_wheel_turn;
  const double vmax = spec.motion.max_speed.value(), vmin = spec.motion.min_speed.value();
  const double target = 10.0 * std::pow(2e4, static_cast<double>(k) / (kSweepPoints - 1));
  spec.encoder.holes = std::max(1, static_cast<int>(std::lround(target * M_PI * d / (g * vmax))));
  out.f_emax = spec.encoder.holes * g * vmax / (M_PI * d);
  spec.motor.natural_frequency = Hertz(std::min(spec.motor.natural_frequency.value(), out.f_emax * vmin / vmax / 5.0));
  out.json["encoder"]["holes"] = spec.encoder.holes;
  out.json["motor"]["natural_frequency_hz"] = spec.motor.natural_frequency.value();
  return out;
}

// The wall time (best of `repeats`) of one exact evaluation of a design as the search scores a
// candidate (DesignCost: every design profile plus the corner runs) on one thread, for the
// datasheet-procedure PC2 design (HandDesign, completed as the optimiser's) on the 1x front end,
// the fewest SIG edges a design of the spec can see.
double ExactEvaluationSeconds(Spec spec, int repeats) {
  spec.pll.front_end = FrontEnd::k1x;
  const CheckReport check = CheckSpec(spec, "sweep", ChipLibrary::Builtin());
  const DesignOptions options;
  const Evaluator evaluator(Experiment(spec, DesignProfiles(spec, check.window), options.seed));
  const DesignContext c{spec,
                        *check.chip,
                        check.window,
                        evaluator,
                        spec.pll.supply,
                        ParseESeries(spec.parts.resistor_series).value_or(ESeries::kE24),
                        ParseESeries(spec.parts.capacitor_series).value_or(ESeries::kE12),
                        check.trimmed,
                        ConditionsFor(spec, *check.chip, check.trimmed)};
  CircuitDesign d = HandDesign(spec, *check.chip, PhaseComparator::kPc2, LoopFilterKind::kLagLead);
  CompleteDesign(c, d);
  double best = 1e9;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    DesignCost(c, d, nullptr, RunFidelity::kExact, nullptr, 1);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  KeepLargeBlocksInHeap();  // as the CLI runs (src/cli/main.cpp)
  const std::string dir = argc > 1 ? argv[1] : ".";
  fmt::print("tachopll design benchmark ({} hardware threads, {} design threads, 1000 Monte Carlo builds)\n\n",
             std::thread::hardware_concurrency(), DesignOptions{}.threads);
  const LoadedSpec pioneer_loaded = LoadSpec(dir + "/designs/pioneer-2dx.json");
  const Spec& pioneer_spec = pioneer_loaded.spec;
  const Timed pioneer = Design(pioneer_spec, "pioneer-2dx", 3, {}, &pioneer_loaded.json);
  const double base = pioneer.Command();
  // The work budget's estimate (design/work_budget.hpp) beside the measured command: the budget
  // refuses a spec on this estimate, so its error is part of what the sweep shows.
  const auto estimate_of = [](const Spec& spec) {
    return EstimateDesignWork(spec, DesignOptions{}).Seconds(DesignOptions{}.threads);
  };

  fmt::print("1. Samples (s; the Pioneer best of 3). design: RunDesign (search, validation, Monte Carlo, disc,\n"
             "   method table); files: the report, plots, maps, BOM, netlist and KiCad files rendered;\n"
             "   command = design + files, what `tachopll design` takes less its start and writes; ratio on it\n");
  fmt::print("{:<20} {:>9} {:>7} {:>6} {:>8} {:>7} {:>9}  {}\n", "sample", "f_emax", "design", "files", "command",
             "ratio", "estimate", "stages (s) / Monte Carlo fidelity");
  for (const char* name : {"pioneer-2dx", "hobby-2wd-20slot", "geared-motor-12ppr", "fast-amr-500line", "quadrature-2wd"}) {
    const LoadedSpec loaded = LoadSpec(dir + "/designs/" + name + ".json");
    const Spec& spec = loaded.spec;
    const Timed t = std::string(name) == "pioneer-2dx" ? pioneer : Design(spec, name, 1, {}, &loaded.json);
    const MonteCarloFidelity& f = t.result.tolerance.fidelity;
    fmt::print("{:<20} {:>6.0f} Hz {:>7.2f} {:>6.2f} {:>8.2f} {:>6.2f}x {:>7.1f} s  {}; {} ({} exact builds{}, bound "
               "{:.3f}), yield {:.1f} %\n",
               name, ComputeFrequencyWindow(spec).f_emax.value(), t.seconds, t.files_s, t.Command(),
               t.Command() / base, estimate_of(spec), Stages(t.result.times), f.model, f.exact_builds,
               f.kick_exact_builds > 0 ? fmt::format(", {} kicks exact", f.kick_exact_builds) : "", f.bound,
               100 * t.result.tolerance.yield);
  }
  {
    // Issue 12's own example, which did not finish in 120 s when it was filed: a 500-line encoder
    // behind a 20:1 gearbox on a 0.15 m wheel, 42 kHz at 2 m/s (the fast AMR's spec otherwise).
    LoadedSpec loaded = LoadSpec(dir + "/designs/fast-amr-500line.json");
    loaded.json["wheel"]["diameter_m"] = 0.15;
    loaded.json["encoder"]["turns_per_wheel_turn"] = 20.0;
    const Spec spec = ParseSpecDocument(loaded.json, "issue-12-example");
    const double estimate = estimate_of(spec);
    if (estimate > kWorkBudgetS) {
      fmt::print("{:<20} {:>6.0f} Hz refused by the work budget ({:.0f} s estimated)\n", "issue-12 example",
                 ComputeFrequencyWindow(spec).f_emax.value(), estimate);
    } else {
      const Timed t = Design(spec, "issue-12-example", 1, {}, &loaded.json);
      const MonteCarloFidelity& f = t.result.tolerance.fidelity;
      fmt::print("{:<20} {:>6.0f} Hz {:>7.2f} {:>6.2f} {:>8.2f} {:>6.2f}x {:>7.1f} s  {}; {} ({} exact builds), "
                 "yield {:.1f} %, {}\n",
                 "issue-12 example", ComputeFrequencyWindow(spec).f_emax.value(), t.seconds, t.files_s, t.Command(),
                 t.Command() / base, estimate, Stages(t.result.times), f.model, f.exact_builds,
                 100 * t.result.tolerance.yield, t.result.meets_spec ? "meets its spec" : "FAILS its spec");
    }
  }
  fmt::print("Pioneer target <= 1.5 s: command {:.2f} s (design {:.2f} s), {}\n\n", base, pioneer.seconds,
             base <= 1.5 ? "met" : "MISSED");

  fmt::print("2. Encoder top frequency sweep (the Pioneer with holes and motor bandwidth scaled)\n");
  fmt::print("{:>9} {:>6} {:>8} {:>7} {:>6} {:>8} {:>7} {:>9}  {}\n", "f_emax", "holes", "feasible", "design", "files",
             "command", "ratio", "estimate", "stages (s)");
  double worst_ratio = 0.0;
  bool all_run = true, ran_past_budget = false;
  for (int k = 0; k < kSweepPoints; ++k) {
    const SweepSpec point = SweepPoint(pioneer_loaded, k);
    const Spec& spec = point.spec;
    const nlohmann::json& json = point.json;
    const double f_emax = point.f_emax;
    const double estimate = estimate_of(spec);
    // A spec the budget refuses is reported with its estimate; the first one within
    // kPastBudgetFactor of the budget is also run past it, to show what the refusal saves the
    // user (and how far the estimate is off where it matters).
    constexpr double kPastBudgetFactor = 1.5;
    const bool refused = estimate > kWorkBudgetS;
    if (refused) {
      all_run = false;
      if (ran_past_budget || estimate > kPastBudgetFactor * kWorkBudgetS) {
        fmt::print("{:>6.0f} Hz {:>6} {:>8} {:>7} {:>6} {:>8} {:>7} {:>7.0f} s  refused by the work budget\n", f_emax,
                   spec.encoder.holes, "-", "-", "-", "-", "-", estimate);
        continue;
      }
      ran_past_budget = true;
    }
    const Timed t = Design(spec, fmt::format("sweep-{}", k), 1, {}, &json);
    const double ratio = t.Command() / base;
    if (t.result.feasible && !refused) worst_ratio = std::max(worst_ratio, ratio);
    const MonteCarloFidelity& f = t.result.tolerance.fidelity;
    fmt::print("{:>6.0f} Hz {:>6} {:>8} {:>7.2f} {:>6.2f} {:>8.2f} {:>6.2f}x {:>7.1f} s  {}; {} builds exact{}{}\n", f_emax,
               spec.encoder.holes, t.result.feasible ? (t.result.meets_spec ? "meets" : "fails") : "no", t.seconds,
               t.files_s, t.Command(), ratio, estimate, Stages(t.result.times), f.exact_builds,
               f.kick_exact_builds > 0 ? fmt::format(", {} on the kick alone", f.kick_exact_builds) : "",
               (f.reason.empty() ? "" : " (" + f.reason + ")") +
                   (refused ? "; refused by the work budget, run past it here" : ""));
  }
  fmt::print("Slowest feasible design / Pioneer: {:.2f}x (target <= 2x: {}){}\n\n", worst_ratio,
             worst_ratio <= 2.0 && all_run ? "met" : "MISSED",
             all_run ? "" : "; specs refused by the work budget count as missed");

  // 3. What the 2x target leaves for exact runs. Issue 12 asks the exact simulator to validate the
  // search's finalists, the winner and the Monte Carlo's worst builds. Counted in evaluations of
  // the design profiles (a Monte Carlo build runs them without DesignCost's corner runs, a few
  // per cent of the events at high rates), on two cores used perfectly (half the one-thread
  // time), with no search, no validation beyond them and no files: at the plurals'
  // fewest (2 finalists, the winner, 2 worst builds) a floor under any scheme the text
  // allows, and at this code's counts (kSearchFinalists of one topology, the winner, the 16
  // worst builds the Monte Carlo checks: monte_carlo.cpp kWorstChecked) the least it can cost.
  constexpr double kBarestEvaluations = 2.0 + 1.0 + 2.0;
  constexpr double kBuiltEvaluations = kSearchFinalists + 1.0 + 16.0;
  fmt::print("3. The exact runs against the target: one exact evaluation of a design on one thread (DesignCost: the\n"
             "   design profiles and corner runs of the datasheet-procedure PC2 design on the 1x front end, best\n"
             "   of 3), how many fit in 2x the Pioneer's command ({:.2f} s) on two cores used perfectly, and the\n"
             "   time of the issue's scheme at its barest ({:.0f}: 2 finalists, the winner, 2 worst Monte Carlo builds)\n"
             "   and as built here ({:.0f}: {} finalists, the winner, 16 worst builds), without any search\n",
             2 * base, kBarestEvaluations, kBuiltEvaluations, kSearchFinalists);
  fmt::print("{:>9} {:>10} {:>12} {:>16} {:>16}\n", "f_emax", "1 eval (s)", "evals in 2x", "barest (s)", "as built (s)");
  double barest_from = 0.0, built_from = 0.0;
  for (int k = 0; k < kSweepPoints; ++k) {
    const SweepSpec point = SweepPoint(pioneer_loaded, k);
    const double t = ExactEvaluationSeconds(point.spec, 3);
    const double barest_s = kBarestEvaluations * t / 2, built_s = kBuiltEvaluations * t / 2;
    if (barest_s > 2 * base && barest_from == 0.0) barest_from = point.f_emax;
    if (built_s > 2 * base && built_from == 0.0) built_from = point.f_emax;
    fmt::print("{:>6.0f} Hz {:>10.4f} {:>12.0f} {:>8.2f} {:>6.2f}x {:>8.2f} {:>6.2f}x\n", point.f_emax, t,
               2 * base / (t / 2), barest_s, barest_s / base, built_s, built_s / base);
  }
  const auto from = [](double f) { return f > 0.0 ? fmt::format("from {:.0f} Hz up", f) : std::string("nowhere"); };
  fmt::print("Above 2x the Pioneer with no search at all: the barest scheme {}, the scheme as built {}\n\n",
             from(barest_from), from(built_from));

  // 4. The averaged search model against the exact search (the reference): the optimiser
  // and the E-series screen on the averaged model where it holds and pays, the finalists exact.
  fmt::print("4. Search on the averaged model (sim/averaged_pll_simulator.hpp) vs the exact search, no validation\n");
  fmt::print("{:<20} {:>9} {:>9} {:>10} {:>10} {:>8} {:>9} {:>10}  {}\n", "sample", "t exact", "t avg", "cost exact",
             "cost avg", "cost +%", "avg runs", "exact runs", "parts");
  for (const char* name : {"pioneer-2dx", "geared-motor-12ppr", "fast-amr-500line"}) {
    const Spec spec = LoadSpecFile(dir + "/designs/" + name + ".json");
    DesignOptions exact_options, averaged_options;
    exact_options.validate = averaged_options.validate = false;
    exact_options.search_fidelity = RunFidelity::kExact;
    averaged_options.search_fidelity = RunFidelity::kAveraged;
    const Timed e = Design(spec, name, 1, exact_options), a = Design(spec, name, 1, averaged_options);
    int averaged_runs = 0, exact_runs = 0;
    for (const Candidate& c : a.result.candidates) {
      averaged_runs += c.fidelity.averaged_runs;
      exact_runs += c.fidelity.exact_runs;
    }
    fmt::print("{:<20} {:>7.2f} s {:>7.2f} s {:>10.6f} {:>10.6f} {:>7.1f}% {:>9} {:>10}  {}\n", name, e.seconds,
               a.seconds, e.result.chosen.cost, a.result.chosen.cost,
               100 * (a.result.chosen.cost / e.result.chosen.cost - 1), averaged_runs, exact_runs,
               a.result.chosen.snapped.SameParts(e.result.chosen.snapped, spec) ? "same" : "different");
  }
  return 0;
}
