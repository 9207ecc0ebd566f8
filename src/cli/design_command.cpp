#include <fmt/format.h>

#include <filesystem>
#include <ostream>

#include "cli/command_support.hpp"
#include "design/designer.hpp"
#include "design/work_budget.hpp"
#include "report/design_files.hpp"
#include "report/design_summary.hpp"
#include "report/file_output.hpp"
#include "sim/run_size.hpp"
#include "spec/input_error.hpp"
#include "spec/json_structure.hpp"
#include "spec/spec_json.hpp"

namespace tachopll::cli {
namespace {

const std::vector<FlagDoc>& DesignFlags() {
  static const std::vector<FlagDoc> flags = {
      {FlagSpec::Text("--out"), "DIR", "output directory (default reports/<spec file stem>/)"},
      SeedFlag("encoder errors and Monte Carlo draws (default 42)"),
      {FlagSpec::Integer("--builds", 1, 100000), "N", "Monte Carlo builds (default 1000)"},
  };
  return flags;
}

}  // namespace

std::string DesignUsage() {
  return Usage("tachopll design SPEC [--out DIR] [--seed N] [--builds N]",
               "Checks the spec, optimises R1, C1, the loop filter (and a post-filter) for each topology\n"
               "(PC1 + RC as in the paper, PC1 + RC + post-filter, PC2 + lag-lead + post-filter) with NLopt\n"
               "in log-space (DIRECT-L then BOBYQA) against the transient simulation of the design\n"
               "profiles, snaps every part jointly to the spec's E-series, compares with the datasheet\n"
               "procedure, validates, runs a Monte Carlo tolerance analysis and writes design.json,\n"
               "report.md, report.html, bom.csv, netlist.cir, design.kicad_sch, design.net, schematic.svg and\n"
               "the plots into DIR, all or nothing\n"
               "(a staging directory beside DIR is swapped in whole; a lock keeps two runs apart).",
               DesignFlags(),
               "0 the design meets the spec, 1 infeasible or fails validation, 2 bad input,\n"
               "      3 internal error, 4 the outputs could not be written");
}

ExitStatus RunDesignCommand(const std::vector<std::string>& args, std::ostream& out) {
  const ParsedFlags flags = ParseFlags("design", args, Specs(DesignFlags()));
  if (flags.positionals.size() != 1) throw UsageError("design: give one SPEC");
  const std::string& path = flags.positionals.front();
  DesignOptions options;
  if (flags.Has("--seed")) options.seed = flags.integers.at("--seed");
  if (flags.Has("--builds")) options.monte_carlo_builds = static_cast<int>(flags.integers.at("--builds"));
  const std::string out_dir =
      flags.Has("--out") ? flags.text.at("--out") : "reports/" + std::filesystem::path(path).stem().string();

  const LoadedSpec loaded = LoadSpec(path);
  // The work is bounded, and the output directory checked, locked and staged, before any work.
  CheckWorkBudget(loaded.spec, EstimateDesignWork(loaded.spec, options), options.threads, path, "design");
  OutputDirectory dir(out_dir);
  DesignResult result;
  try {
    result = RunDesign(loaded.spec, path, ChipLibrary::Builtin(), options);
  } catch (const RunTooLarge& e) {
    throw InputError(path, {{"profiles", e.what(), "", "shorter profiles in the spec"}});
  }
  const std::string title = loaded.spec.name.empty() ? Printable(path, 200) : loaded.spec.name;
  for (const auto& [name, content] : DesignFiles(result, loaded.json, title)) dir.Write(name, content);
  dir.Publish();
  out << DesignSummary(result, Printable(dir.dir(), 200));
  return result.meets_spec ? ExitStatus::kSuccess : ExitStatus::kFailure;
}

}  // namespace tachopll::cli
