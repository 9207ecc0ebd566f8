#include "cli/command_support.hpp"

#include <fmt/format.h>

#include "design/design_file.hpp"
#include "design/front_end.hpp"
#include "design/spec_check.hpp"
#include "design/work_budget.hpp"
#include "spec/input_error.hpp"
#include "spec/json_reader.hpp"
#include "spec/spec_json.hpp"

namespace tachopll::cli {

std::string Usage(const std::string& synopsis, const std::string& about, const std::vector<FlagDoc>& flags,
                  const std::string& exit_line) {
  std::string out = fmt::format("usage: {}\n\n{}\n", synopsis, about);
  if (!flags.empty()) out += "\n";
  for (const FlagDoc& d : flags) {
    const std::string head = d.argument.empty() ? d.flag.name : d.flag.name + " " + d.argument;
    const std::string values =
        d.flag.kind == FlagSpec::Kind::kSwitch || d.flag.kind == FlagSpec::Kind::kText ? "" : " (" + DescribeValue(d.flag) + ")";
    out += fmt::format("  {:<16} {}{}\n", head, d.description, values);
  }
  if (!exit_line.empty()) out += "\nexit: " + exit_line + "\n";
  return out;
}

std::vector<FlagSpec> Specs(const std::vector<FlagDoc>& docs) {
  std::vector<FlagSpec> out;
  for (const FlagDoc& d : docs) out.push_back(d.flag);
  return out;
}

ExitStatus Worst(ExitStatus a, ExitStatus b) { return static_cast<int>(a) >= static_cast<int>(b) ? a : b; }

FlagDoc SeedFlag(const std::string& description) {
  return {FlagSpec::Integer("--seed", 0, (std::uint64_t{1} << 63) - 1), "N", description};
}

Loaded LoadSpecOrDesign(const std::string& path, const ChipLibrary& chips, const std::string& command,
                        DesignResult* validated) {
  const nlohmann::json doc = ParseJsonText(ReadInputFile(path, 64u << 20, "spec or design JSON file"), path);
  // A validated result (compare's method table counts each front end's board) takes the design
  // pipeline's validation with one Monte Carlo build; the figures compared are compare's own runs.
  DesignOptions full;
  full.monte_carlo_builds = 1;
  if (IsDesignDocument(doc)) {
    LoadedDesign d = LoadDesignDocument(doc, path, chips);
    if (validated != nullptr) {
      CheckWorkBudget(d.spec, EstimateDesignWork(d.spec, full), full.threads, path, command);
      *validated = EvaluateDesign(d.spec, path, chips, d.design, full);
    }
    return {d.spec, d.design, false, {}};
  }
  const CheckReport report = CheckSpec(ParseSpecDocument(doc, path), path, chips);
  if (!report.verdict.feasible) {
    std::vector<InputProblem> problems;
    for (const Finding& f : report.verdict.findings) {
      if (f.severity == Severity::kInfeasible) problems.push_back({"", "infeasible: " + f.message, "", ""});
    }
    throw InputError(path, problems);
  }
  if (validated != nullptr) {
    CheckWorkBudget(report.spec, EstimateDesignWork(report.spec, full), full.threads, path, command);
    *validated = RunDesign(report.spec, path, chips, full);
    if (validated->feasible) {
      return {validated->check.spec, validated->chosen.snapped, true, validated->front_ends};
    }
  }
  DesignOptions options;
  options.monte_carlo_builds = 0;
  options.validate = false;
  CheckWorkBudget(report.spec, EstimateDesignWork(report.spec, options), options.threads, path, command);
  SpecDesign designed = DesignForSpec(report.spec, *report.chip);
  return {designed.spec, designed.design, true, designed.options};
}

}  // namespace tachopll::cli
