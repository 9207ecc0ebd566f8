#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "spec/input_error.hpp"

int main(int argc, char** argv) {
  using tachopll::cli::ExitStatus;
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    return static_cast<int>(tachopll::cli::Run(args, std::cout, std::cerr));
  } catch (const tachopll::UsageError& e) {
    std::cerr << "error: " << e.what() << "\n(run 'tachopll --help' for usage)\n";
    return static_cast<int>(ExitStatus::kInvalidInput);
  } catch (const tachopll::InputError& e) {
    for (const std::string& line : e.Lines()) std::cerr << line << "\n";
    return static_cast<int>(ExitStatus::kInvalidInput);
  } catch (const std::exception& e) {
    std::cerr << "error: internal: " << e.what() << "\n";
    return static_cast<int>(ExitStatus::kFailure);
  }
}
