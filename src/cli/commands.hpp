#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace tachopll::cli {

/// Exit statuses of the tachopll command line (PRODUCT.md).
enum class ExitStatus { kSuccess = 0, kFailure = 1, kInvalidInput = 2 };

/// Runs one tachopll command. `args` excludes the program name. Output goes to `out`, problems
/// to `err`. Bad input in one of several specs is reported and the others still run.
/// @throws UsageError for a malformed command line, InputError for a bad spec.
ExitStatus Run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace tachopll::cli
