#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "sim/heap_tuning.hpp"
#include "spec/input_error.hpp"

// Parses nothing itself: runs one command and maps what it throws to the documented exit codes.
int main(int argc, char** argv) {
  using tachopll::cli::ExitStatus;
  tachopll::KeepLargeBlocksInHeap();
  const std::vector<std::string> args(argv + 1, argv + argc);
  ExitStatus status = ExitStatus::kSuccess;
  try {
    status = tachopll::cli::Run(args, std::cout, std::cerr);
  } catch (const tachopll::UsageError& e) {
    std::cerr << "error: " << e.what() << "\n(run 'tachopll --help' for usage)\n";
    status = ExitStatus::kInvalidInput;
  } catch (const tachopll::InputError& e) {
    for (const std::string& line : e.Lines()) std::cerr << line << "\n";
    status = ExitStatus::kInvalidInput;
  } catch (const tachopll::IoError& e) {
    std::cerr << "error: " << e.what() << "\n";
    status = ExitStatus::kIoError;
  } catch (const std::exception& e) {
    std::cerr << "error: internal: " << e.what()
              << " (a defect in tachopll: please report it with the command and its input)\n";
    status = ExitStatus::kInternalError;
  }
  // A full disk or a closed pipe on stdout loses the output: that is an I/O failure, not success.
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "error: cannot write to standard output\n";
    return static_cast<int>(ExitStatus::kIoError);
  }
  return static_cast<int>(status);
}
