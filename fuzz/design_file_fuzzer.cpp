// libFuzzer target: a design.json (as `simulate` reads it) gives a design or an InputError.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "chips/chip_library.hpp"
#include "design/design_file.hpp"
#include "spec/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/tachopll_fuzz_design_" + std::to_string(::getpid()) + ".json";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)tachopll::LoadDesignFile(path, tachopll::ChipLibrary::Builtin());
  } catch (const tachopll::InputError&) {
  }
  return 0;
}
