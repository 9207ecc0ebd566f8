#include "spec/input_error.hpp"

#include <fmt/format.h>

namespace tachopll {
namespace {

std::string Summary(const std::string& source, const std::vector<InputProblem>& problems) {
  if (problems.empty()) return source + ": invalid input";
  return fmt::format("{}: {}", source, problems.front().Describe());
}

}  // namespace

std::string InputProblem::Describe() const {
  std::string line = path.empty() ? message : fmt::format("{}: {}", path, message);
  if (!got.empty() && !allowed.empty()) {
    line += fmt::format(" (got {}; allowed {})", got, allowed);
  } else if (!got.empty()) {
    line += fmt::format(" (got {})", got);
  } else if (!allowed.empty()) {
    line += fmt::format(" (allowed {})", allowed);
  }
  return line;
}

InputError::InputError(std::string source, std::vector<InputProblem> problems)
    : std::runtime_error(Summary(source, problems)),
      source_(std::move(source)),
      problems_(std::move(problems)) {}

std::vector<std::string> InputError::Lines() const {
  std::vector<std::string> lines;
  for (const InputProblem& p : problems_) {
    lines.push_back(fmt::format("error: {}: {}", source_, p.Describe()));
  }
  return lines;
}

}  // namespace tachopll
