// libFuzzer target: the spec loader must turn any bytes into a Spec or an InputError, nothing else
// (no crash, no other exception, no sanitizer report). scripts/fuzz runs it.
#include <cstdint>
#include <string>

#include "chips/chip_library.hpp"
#include "design/spec_check.hpp"
#include "spec/input_error.hpp"
#include "spec/spec_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tachopll::Spec spec = tachopll::ParseSpec(text, "fuzz.json");
    // A spec that loads must also check without crashing.
    tachopll::CheckSpec(spec, "fuzz.json", tachopll::ChipLibrary::Builtin());
  } catch (const tachopll::InputError&) {
  }
  return 0;
}
