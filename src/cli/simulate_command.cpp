#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <algorithm>
#include <ostream>

#include "cli/command_support.hpp"
#include "report/method_table_output.hpp"
#include "design/work_budget.hpp"
#include "report/file_output.hpp"
#include "report/sim_output.hpp"
#include "sim/experiment.hpp"
#include "sim/run_size.hpp"
#include "sim/scenario.hpp"
#include "spec/input_error.hpp"
#include "spec/json_reader.hpp"
#include "spec/json_structure.hpp"
#include "window/frequency_window.hpp"

namespace tachopll::cli {
namespace {

const std::vector<FlagDoc>& SimulateFlags() {
  static const std::vector<FlagDoc> flags = {
      {FlagSpec::Text("--profile"), "NAME|FILE.csv",
       "square, triangle, chirp, step, ramp, stop, hold-min-speed, hold-max-speed, step-min-speed,\n"
       "                   phase-kick-min-speed, unlocked-start, range-steps, reverse, or a CSV of t_s,speed_m_s"},
      {FlagSpec::Real("--duration", 0.0, 3600.0), "S", "run the profile for S seconds"},
      {FlagSpec::Text("--csv"), "OUT", "write the time series (one row per ADC sample)"},
      SeedFlag("encoder hole errors and jitter (default 1)"),
  };
  return flags;
}

const std::vector<FlagDoc>& CompareFlags() {
  static const std::vector<FlagDoc> flags = {
      {FlagSpec::IntegerList("--holes", 1, 1000000), "LIST", "hole counts for the baselines (default 38,128,512,1024,2048,4096)"},
      {FlagSpec::Real("--window", 0.0, 10.0), "S", "M-method counting window in s (default 1/adc.sample_rate_hz)"},
      {FlagSpec::Switch("--json"), "", "print {\"rows\": [...]} as in PRODUCT.md"},
      SeedFlag("encoder hole errors and jitter (default 1)"),
  };
  return flags;
}

std::vector<Profile> SimulateProfiles(const ParsedFlags& flags, const Spec& spec) {
  const FrequencyWindow w = ComputeFrequencyWindow(spec);
  std::vector<Profile> profiles;
  const std::string name = flags.Has("--profile") ? flags.text.at("--profile") : "";
  if (name.empty()) {
    profiles = StandardProfiles(spec, w);
  } else if (name.size() > 4 && name.substr(name.size() - 4) == ".csv") {
    profiles = {LoadProfileCsv(name)};
    // The PLL measures nothing below the lowest speed: a profile that never reaches it is no run.
    double top = 0.0;
    const Profile& p = profiles.front();
    for (const auto& [t, v] : p.table()) top = std::max(top, v);
    if (top < spec.motion.min_speed.value()) {
      throw InputError(Printable(name, 200), {{"", "the profile never reaches motion.min_speed_m_s: the PLL "
                                                   "measures nothing below it",
                                               fmt::format("top {:g} m/s", top),
                                               fmt::format("speeds reaching {:g} m/s", spec.motion.min_speed.value())}});
    }
  } else if (const auto id = ProfileIdFromString(name)) {
    profiles = {NamedProfile(*id, spec, w)};
  } else {
    throw UsageError(fmt::format("simulate: --profile {}: unknown profile (allowed: {}, or a .csv file)",
                                 Printable(name), AllowedProfileNames()));
  }
  if (flags.Has("--duration")) {
    const double duration = flags.reals.at("--duration");
    const double fs = spec.adc.sample_rate.value();
    if (duration * fs < 2.0) {
      throw UsageError(fmt::format("simulate: --duration {:g}: fewer than two ADC samples at adc.sample_rate_hz "
                                   "{:g} (allowed {:g} < S <= 3600)",
                                   duration, fs, 2.0 / fs));
    }
    for (Profile& p : profiles) p = p.WithDuration(Second(duration));
  }
  return profiles;
}

}  // namespace

std::string SimulateUsage() {
  return Usage("tachopll simulate SPEC_OR_DESIGN [--profile NAME|FILE.csv] [--duration S] [--csv OUT] [--seed N]",
               "Runs the event-driven transient simulation of the front-end: reference profile -> motor\n"
               "response -> encoder -> PLL -> ADC -> calibrated speed, and prints the metrics against the\n"
               "true speed at the ADC instants. A spec is designed first (the optimiser, as `design` does,\n"
               "without the tolerance analysis); a design.json gives the parts. Without --profile it runs\n"
               "square, triangle and chirp.",
               SimulateFlags(), "0 done, 2 bad input, 3 internal error, 4 the CSV could not be written");
}

std::string CompareUsage() {
  return Usage("tachopll compare SPEC_OR_DESIGN [--holes 38,128,512,1024,2048,4096] [--window S] [--json] [--seed N]",
               "The reference paper's experiment: the PLL with the spec's encoder against the M method (and\n"
               "the T method timing the full cycle and the last interval, M/T and a firmware tracking PLL)\n"
               "with encoders of each hole count (the spec's own always included), on the same motion and\n"
               "disc errors, for the square, triangle and chirp profiles; then the table of every method on\n"
               "the robot's disc with its parts, and which to build and why.",
               CompareFlags(), "0 done, 2 bad input, 3 internal error");
}

ExitStatus RunSimulate(const std::vector<std::string>& args, std::ostream& out) {
  const ParsedFlags flags = ParseFlags("simulate", args, Specs(SimulateFlags()));
  if (flags.positionals.size() != 1) throw UsageError("simulate: give one SPEC or design.json");
  const std::string& path = flags.positionals.front();
  const std::string csv = flags.Has("--csv") ? flags.text.at("--csv") : "";
  if (!csv.empty()) CheckOutputFile(csv, "--csv");
  const std::uint64_t seed = flags.Has("--seed") ? flags.integers.at("--seed") : 1;
  const Loaded loaded = LoadSpecOrDesign(path, ChipLibrary::Builtin(), "simulate");
  const std::vector<Profile> profiles = SimulateProfiles(flags, loaded.spec);
  CheckWorkBudget(loaded.spec, EstimateRuns(loaded.spec, profiles), 1, path, "simulate");
  const PllCircuit circuit = BuildCircuit(loaded.spec, loaded.design);
  std::vector<ScenarioResult> runs;
  try {
    const Experiment experiment(loaded.spec, profiles, seed);
    runs = RunScenarios(experiment, circuit, ScenarioOptions{});
  } catch (const RunTooLarge& e) {
    throw UsageError(fmt::format("simulate: {}; shorten it with --duration", e.what()));
  }
  out << FormatDesignParts(loaded.spec, loaded.design) << "\n" << FormatSimulation(loaded.spec, runs);
  if (!csv.empty()) {
    WriteOutputFile(csv, SimulationCsv(runs));
    out << fmt::format("wrote {}\n", Printable(csv, 200));
  }
  return ExitStatus::kSuccess;
}

ExitStatus RunCompare(const std::vector<std::string>& args, std::ostream& out) {
  const ParsedFlags flags = ParseFlags("compare", args, Specs(CompareFlags()));
  if (flags.positionals.size() != 1) throw UsageError("compare: give one SPEC or design.json");
  const std::string& path = flags.positionals.front();
  ScenarioOptions options;
  if (flags.Has("--window")) options.m_window_s = flags.reals.at("--window");
  options.baseline_holes = flags.Has("--holes") ? flags.lists.at("--holes") : std::vector<int>{38, 128, 512, 1024, 2048, 4096};
  const std::uint64_t seed = flags.Has("--seed") ? flags.integers.at("--seed") : 1;
  DesignResult validated;
  const Loaded loaded = LoadSpecOrDesign(path, ChipLibrary::Builtin(), "compare", &validated);
  const std::vector<Profile> profiles = StandardProfiles(loaded.spec, ComputeFrequencyWindow(loaded.spec));
  // The robot's own disc always runs: the method table chooses on it. The default hole counts
  // that a fast encoder would make too large a run are left out (and said); given ones are not.
  std::vector<int>& holes = options.baseline_holes;
  if (std::find(holes.begin(), holes.end(), loaded.spec.encoder.holes) == holes.end()) {
    holes.insert(holes.begin(), loaded.spec.encoder.holes);
  }
  std::vector<int> skipped;
  if (!flags.Has("--holes")) {
    std::erase_if(holes, [&](int n) {
      if (n == loaded.spec.encoder.holes) return false;
      try {
        for (const Profile& p : profiles) CheckRunSize(loaded.spec, p, n);
        return false;
      } catch (const RunTooLarge&) {
        skipped.push_back(n);
        return true;
      }
    });
  }
  CheckWorkBudget(loaded.spec,
                  EstimateRuns(loaded.spec, profiles) + EstimateBaselineWork(loaded.spec, profiles, options.baseline_holes),
                  1, path, "compare");
  const PllCircuit circuit = BuildCircuit(loaded.spec, loaded.design);
  std::vector<ScenarioResult> runs;
  try {
    runs = RunScenarios(Experiment(loaded.spec, profiles, seed), circuit, options);
  } catch (const RunTooLarge& e) {
    throw UsageError(fmt::format("compare: {}; use fewer or smaller --holes", e.what()));
  }
  // The other front ends the designer compared, each its own design on its own SIG, over the
  // same motion and disc.
  ScenarioOptions pll_only = options;
  pll_only.baseline_holes.clear();
  for (const FrontEndOption& f : loaded.front_ends) {
    if (f.chosen || !f.feasible) continue;
    const std::vector<ScenarioResult> other =
        RunScenarios(Experiment(f.spec, profiles, seed), BuildCircuit(f.spec, f.design), pll_only);
    for (size_t i = 0; i < runs.size() && i < other.size(); ++i) {
      MethodResult m = other[i].pll_method;
      m.chosen = false;
      runs[i].other_plls.push_back(std::move(m));
    }
  }
  // The method table on the robot's own disc and the finest encoder, with each front end's board.
  std::map<std::string, int> parts, ics;
  CountFrontEndBoards(validated, parts, ics);
  const MethodTable methods = BuildMethodTable(loaded.spec, runs, parts, ics, options.timer_clock_hz, seed);
  if (flags.Has("--json")) {
    nlohmann::json j = CompareJson(runs);
    j["methods"] = MethodTableJson(methods);
    out << DumpJson(j) << "\n";
  } else {
    out << FormatCompare(loaded.spec, loaded.design, runs) << FormatMethodTable(methods, loaded.spec.encoder.holes);
    if (!skipped.empty()) {
      out << fmt::format("  (default hole counts left out, their runs too large for this encoder's speed: {}; "
                         "give --holes to choose)\n",
                         fmt::join(skipped, ", "));
    }
  }
  return ExitStatus::kSuccess;
}

}  // namespace tachopll::cli
