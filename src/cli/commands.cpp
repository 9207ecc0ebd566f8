#include "cli/commands.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <ostream>

#include "cli/command_support.hpp"
#include "spec/input_error.hpp"
#include "spec/json_reader.hpp"
#include "spec/json_structure.hpp"

#ifndef TACHOPLL_VERSION
#define TACHOPLL_VERSION "0.0.0"
#endif

namespace tachopll::cli {

std::string CheckUsage();
std::string DesignUsage();
std::string SimulateUsage();
std::string CompareUsage();
std::string VerifyUsage();

namespace {

constexpr const char* kUsage =
    "usage: tachopll <command> [options]\n"
    "\n"
    "Designs CD4046-family PLL velocity front-ends for encoder wheels.\n"
    "\n"
    "commands:\n"
    "  check SPEC... [--json] [--map OUT.svg]\n"
    "                           validate specs, derive the frequency window, say whether a design\n"
    "                           can exist and why (--map: the feasibility maps of one spec)\n"
    "  design SPEC [--out DIR] [--seed N] [--builds N]\n"
    "                           optimise the parts, snap to E-series, validate by simulation and\n"
    "                           tolerance analysis, write design.json, report.md, report.html,\n"
    "                           bom.csv, netlist.cir, design.kicad_sch, design.net and the SVG\n"
    "                           figures (all or nothing)\n"
    "  simulate SPEC_OR_DESIGN [--profile NAME|FILE.csv] [--duration S] [--csv OUT] [--seed N]\n"
    "                           transient simulation of a design (a spec is designed first)\n"
    "  compare SPEC_OR_DESIGN [--holes 38,128,...] [--window S] [--json] [--seed N]\n"
    "                           the reference paper's experiment: the PLL against the M, T, M/T\n"
    "                           methods and a tracking PLL at each hole count; which to build\n"
    "  verify DESIGN.json... [--json]\n"
    "                           re-simulate committed designs with the current models (robot CI)\n"
    "\n"
    "  tachopll --help | --version | <command> --help\n"
    "\n"
    "exit: 0 success (feasible, meets the spec), 1 infeasible or fails its spec, 2 bad input,\n"
    "      3 internal error (a defect: please report it), 4 an output could not be written\n";

bool WantsHelp(const std::vector<std::string>& args) {
  return std::any_of(args.begin(), args.end(), [](const std::string& a) { return a == "--help" || a == "-h"; });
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
  struct Command {
    const char* name;
    std::string (*usage)();
  };
  static const Command kCommands[] = {{"check", CheckUsage},       {"design", DesignUsage}, {"simulate", SimulateUsage},
                                      {"compare", CompareUsage}, {"verify", VerifyUsage}};
  for (const Command& c : kCommands) {
    if (command != c.name) continue;
    if (WantsHelp(rest)) {
      out << c.usage();
      return ExitStatus::kSuccess;
    }
    if (command == "check") return RunCheck(rest, out, err);
    if (command == "design") return RunDesignCommand(rest, out);
    if (command == "simulate") return RunSimulate(rest, out);
    if (command == "compare") return RunCompare(rest, out);
    return RunVerify(rest, out, err);
  }
  std::vector<std::string> names;
  for (const Command& c : kCommands) names.push_back(c.name);
  const std::string near = Closest(command, names);
  throw UsageError(fmt::format("unknown command '{}'{}", Printable(command),
                               near.empty() ? "" : fmt::format(" (did you mean {}?)", near)));
}

}  // namespace tachopll::cli
