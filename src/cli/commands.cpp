#include "cli/commands.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <ostream>

#include "chips/chip_library.hpp"
#include "design/spec_check.hpp"
#include "report/check_output.hpp"
#include "spec/input_error.hpp"
#include "spec/spec_json.hpp"

#ifndef TACHOPLL_VERSION
#define TACHOPLL_VERSION "0.0.0"
#endif

namespace tachopll::cli {
namespace {

constexpr const char* kUsage =
    "usage: tachopll <command> [options]\n"
    "\n"
    "Designs CD4046-family PLL velocity front-ends for encoder wheels.\n"
    "\n"
    "commands:\n"
    "  check SPEC... [--json]   validate specs, derive the frequency window, say whether a design\n"
    "                           can exist and why (exit 0 all feasible, 1 any infeasible, 2 bad input)\n"
    "\n"
    "  tachopll --help | --version | <command> --help\n"
    "\n"
    "design, simulate and compare (PRODUCT.md) are not part of this build yet.\n";

constexpr const char* kCheckUsage =
    "usage: tachopll check SPEC... [--json]\n"
    "\n"
    "Loads and validates each spec (every key: type, range, cross-field rules, unknown keys),\n"
    "derives the frequency window f_vmax < f_c < f_emin with the encoder frequency\n"
    "f_e = n*g*u/(pi*d), applies the chip's limits from datasheets/, and gives the verdict:\n"
    "margins, the binding constraint and computed remedies. One spec prints the full table;\n"
    "several print one summary line each.\n"
    "\n"
    "  --json   print the result as JSON (an array when several specs are given)\n"
    "\n"
    "exit: 0 all feasible, 1 any infeasible, 2 any bad input\n";

ExitStatus Worst(ExitStatus a, ExitStatus b) {
  return static_cast<int>(a) >= static_cast<int>(b) ? a : b;
}

ExitStatus RunCheck(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  bool json_output = false;
  std::vector<std::string> specs;
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") {
      out << kCheckUsage;
      return ExitStatus::kSuccess;
    }
    if (a == "--json") {
      json_output = true;
    } else if (a.size() > 1 && a[0] == '-') {
      throw UsageError(fmt::format("check: unknown option '{}' (allowed: --json, --help)", a));
    } else {
      specs.push_back(a);
    }
  }
  if (specs.empty()) throw UsageError("check: give at least one SPEC file");

  const ChipLibrary& chips = ChipLibrary::Builtin();
  ExitStatus status = ExitStatus::kSuccess;
  nlohmann::json all = nlohmann::json::array();
  for (const std::string& path : specs) {
    // A fleet check reports every file: one bad spec must not hide the verdicts of the others,
    // so input errors are caught here per file rather than once in main.
    try {
      const CheckReport report = CheckSpec(LoadSpecFile(path), path, chips);
      const ExitStatus s = report.verdict.feasible ? ExitStatus::kSuccess : ExitStatus::kFailure;
      status = Worst(status, s);
      if (json_output) {
        all.push_back(CheckJson(report));
      } else if (specs.size() == 1) {
        out << FormatCheckText(report);
      } else {
        out << FormatCheckLine(report) << "\n";
      }
    } catch (const InputError& e) {
      status = ExitStatus::kInvalidInput;
      for (const std::string& line : e.Lines()) err << line << "\n";
      if (json_output) {
        nlohmann::json bad = {{"spec", path}, {"feasible", false}, {"input_error", true}};
        nlohmann::json lines = nlohmann::json::array();
        for (const InputProblem& p : e.problems()) lines.push_back(p.Describe());
        bad["errors"] = lines;
        all.push_back(bad);
      } else if (specs.size() > 1) {
        out << fmt::format("{}: BAD INPUT ({} problem{})\n", path, e.problems().size(),
                           e.problems().size() == 1 ? "" : "s");
      }
    }
  }
  if (json_output) out << (specs.size() == 1 ? all.front() : all).dump(2) << "\n";
  return status;
}

}  // namespace

ExitStatus Run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) throw UsageError("no command given");
  const std::string& command = args.front();
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (command == "--help" || command == "-h" || command == "help") {
    out << kUsage;
    return ExitStatus::kSuccess;
  }
  if (command == "--version") {
    out << "tachopll " << TACHOPLL_VERSION << "\n";
    return ExitStatus::kSuccess;
  }
  if (command == "check") return RunCheck(rest, out, err);
  if (command == "design" || command == "simulate" || command == "compare") {
    throw UsageError(fmt::format("'{}' is not part of this build yet (only 'check' is)", command));
  }
  throw UsageError(fmt::format("unknown command '{}'", command));
}

}  // namespace tachopll::cli
