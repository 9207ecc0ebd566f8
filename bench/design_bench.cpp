// Design benchmark: the wall time of a full `tachopll design` computation (check, every topology
// optimised on the exact simulator, E-series snapping, validation, disc sweep, 1000 Monte Carlo
// builds at the multi-fidelity of design/monte_carlo.hpp) on all cores, per stage:
//   1. the sample robots;
//   2. a family derived from the Pioneer 2-DX with the encoder's top frequency f_emax stepped
//      log-evenly from 10 Hz to 200 kHz (holes = f_emax·π·d/(g·v_max); the motor's bandwidth
//      capped at f_emin/5 so that the window stays open), with each design's ratio to the
//      Pioneer's time. A spec the work budget would refuse (design/work_budget.hpp) is reported
//      with its estimate, not run.
// Targets (issue 12): the Pioneer in <= 1.5 s, every spec up to 200 kHz in <= 2x the Pioneer.
// Run by scripts/bench.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "design/designer.hpp"
#include "design/work_budget.hpp"
#include "sim/heap_tuning.hpp"
#include "spec/spec_json.hpp"
#include "window/frequency_window.hpp"

using namespace tachopll;

namespace {

struct Timed {
  DesignResult result;
  double seconds{0.0};
};

Timed Design(const Spec& spec, const std::string& name, int repeats, DesignOptions options = {}) {
  Timed best;
  best.seconds = 1e9;
  for (int i = 0; i < repeats; ++i) {
    DesignResult r = RunDesign(spec, name, ChipLibrary::Builtin(), options);
    if (r.times.total < best.seconds) best = {std::move(r), r.times.total};
  }
  return best;
}

std::string Stages(const StageTimes& t) {
  return fmt::format("optimise {:.2f}, validate {:.2f}, Monte Carlo {:.2f}, disc {:.2f}", t.optimise + t.hand,
                     t.validate, t.tolerance, t.disc);
}

}  // namespace

int main(int argc, char** argv) {
  KeepLargeBlocksInHeap();  // as the CLI runs (src/cli/main.cpp)
  const std::string dir = argc > 1 ? argv[1] : ".";
  fmt::print("tachopll design benchmark ({} hardware threads, {} design threads, 1000 Monte Carlo builds)\n\n",
             std::thread::hardware_concurrency(), DesignOptions{}.threads);
  const Spec pioneer_spec = LoadSpecFile(dir + "/designs/pioneer-2dx.json");
  const Timed pioneer = Design(pioneer_spec, "pioneer-2dx", 3);
  const double base = pioneer.seconds;

  fmt::print("1. Samples (s; the Pioneer best of 3)\n");
  fmt::print("{:<20} {:>9} {:>7} {:>7}  {}\n", "sample", "f_emax", "total", "ratio", "stages (s) / Monte Carlo fidelity");
  for (const char* name : {"pioneer-2dx", "hobby-2wd-20slot", "geared-motor-12ppr", "fast-amr-500line"}) {
    const Spec spec = LoadSpecFile(dir + "/designs/" + name + ".json");
    const Timed t = std::string(name) == "pioneer-2dx" ? pioneer : Design(spec, name, 1);
    const MonteCarloFidelity& f = t.result.tolerance.fidelity;
    fmt::print("{:<20} {:>6.0f} Hz {:>7.2f} {:>6.2f}x  {}; {} ({} exact builds, bound {:.3f}), yield {:.1f} %\n", name,
               ComputeFrequencyWindow(spec).f_emax.value(), t.seconds, t.seconds / base, Stages(t.result.times),
               f.model, f.exact_builds, f.bound, 100 * t.result.tolerance.yield);
  }
  fmt::print("Pioneer target <= 1.5 s: {:.2f} s, {}\n\n", base, base <= 1.5 ? "met" : "MISSED");

  fmt::print("2. Encoder top frequency sweep (the Pioneer with holes and motor bandwidth scaled)\n");
  fmt::print("{:>9} {:>6} {:>8} {:>7} {:>7}  {}\n", "f_emax", "holes", "feasible", "total", "ratio", "stages (s)");
  const double d = pioneer_spec.wheel.diameter.value(), g = pioneer_spec.encoder.turns_per_wheel_turn;
  const double vmax = pioneer_spec.motion.max_speed.value(), vmin = pioneer_spec.motion.min_speed.value();
  double worst_ratio = 0.0;
  bool all_run = true;
  constexpr int kPoints = 9;
  for (int k = 0; k < kPoints; ++k) {
    const double target = 10.0 * std::pow(2e4, static_cast<double>(k) / (kPoints - 1));
    Spec spec = pioneer_spec;
    spec.encoder.holes = std::max(1, static_cast<int>(std::lround(target * M_PI * d / (g * vmax))));
    const double f_emax = spec.encoder.holes * g * vmax / (M_PI * d);
    spec.motor.natural_frequency = Hertz(std::min(spec.motor.natural_frequency.value(), f_emax * vmin / vmax / 5.0));
    const double estimate = EstimateDesignWork(spec, DesignOptions{}).Seconds(DesignOptions{}.threads);
    if (estimate > kWorkBudgetS) {
      fmt::print("{:>6.0f} Hz {:>6} {:>8} {:>7} {:>7}  refused by the work budget: ~{:.0f} s estimated\n", f_emax,
                 spec.encoder.holes, "-", "-", "-", estimate);
      all_run = false;
      continue;
    }
    const Timed t = Design(spec, fmt::format("sweep-{}", k), 1);
    const double ratio = t.seconds / base;
    if (t.result.feasible) worst_ratio = std::max(worst_ratio, ratio);
    const MonteCarloFidelity& f = t.result.tolerance.fidelity;
    fmt::print("{:>6.0f} Hz {:>6} {:>8} {:>7.2f} {:>6.2f}x  {}; {} builds exact{}\n", f_emax, spec.encoder.holes,
               t.result.feasible ? (t.result.meets_spec ? "meets" : "fails") : "no", t.seconds, ratio,
               Stages(t.result.times), f.exact_builds, f.reason.empty() ? "" : " (" + f.reason + ")");
  }
  fmt::print("Slowest feasible design / Pioneer: {:.2f}x (target <= 2x: {}){}\n\n", worst_ratio,
             worst_ratio <= 2.0 && all_run ? "met" : "MISSED",
             all_run ? "" : "; specs refused by the work budget count as missed");

  // 3. The averaged search model against the exact search (the design's default): the optimiser
  // and the E-series screen on the averaged model where it holds and pays, the finalists exact.
  fmt::print("3. Search on the averaged model (sim/averaged_pll_simulator.hpp) vs the exact search, no validation\n");
  fmt::print("{:<20} {:>9} {:>9} {:>10} {:>10} {:>8} {:>9} {:>10}  {}\n", "sample", "t exact", "t avg", "cost exact",
             "cost avg", "cost +%", "avg runs", "exact runs", "parts");
  for (const char* name : {"pioneer-2dx", "geared-motor-12ppr", "fast-amr-500line"}) {
    const Spec spec = LoadSpecFile(dir + "/designs/" + name + ".json");
    DesignOptions exact_options, averaged_options;
    exact_options.validate = averaged_options.validate = false;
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
