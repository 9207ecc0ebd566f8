#pragma once

// What the command implementations share (not part of the library's interface).

#include <iosfwd>
#include <string>
#include <vector>

#include "chips/chip_library.hpp"
#include "cli/commands.hpp"
#include "cli/flags.hpp"
#include "design/circuit_design.hpp"
#include "design/designer.hpp"
#include "spec/spec.hpp"

namespace tachopll::cli {

/// One option of a command with its help line.
struct FlagDoc {
  FlagSpec flag;
  std::string argument;     ///< "DIR", "N", "" for a switch
  std::string description;  ///< what it does (its accepted values are added from `flag`)
};

/// A command's usage text: `synopsis`, `about`, then one line per option with its values.
std::string Usage(const std::string& synopsis, const std::string& about, const std::vector<FlagDoc>& flags,
                  const std::string& exit_line);
/// The specs of `docs`.
std::vector<FlagSpec> Specs(const std::vector<FlagDoc>& docs);

ExitStatus Worst(ExitStatus a, ExitStatus b);

/// The seed option's range: 0 … 2^63 − 1.
FlagDoc SeedFlag(const std::string& description);

/// A spec or a design.json, read once: a document with "components" is a design (its parts); a
/// spec is checked and designed first (the optimiser, without the tolerance analysis), within
/// the work budget.
struct Loaded {
  Spec spec;
  CircuitDesign design;
  bool from_spec{false};
  std::vector<FrontEndOption> front_ends;  ///< from a spec: every front end the designer tried
};
/// Reads a spec (designs it) or a design.json. With `validated`, the design is also validated
/// as `design` validates it (one Monte Carlo build) and the whole result stored there.
Loaded LoadSpecOrDesign(const std::string& path, const ChipLibrary& chips, const std::string& command,
                        DesignResult* validated = nullptr);

ExitStatus RunCheck(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
ExitStatus RunDesignCommand(const std::vector<std::string>& args, std::ostream& out);
ExitStatus RunSimulate(const std::vector<std::string>& args, std::ostream& out);
ExitStatus RunCompare(const std::vector<std::string>& args, std::ostream& out);
ExitStatus RunVerify(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace tachopll::cli
