// libFuzzer target: the CSV profile reader must give a Profile or an InputError for any bytes,
// and a profile it accepts must be evaluable everywhere.
#include <cstdint>
#include <string>

#include "sim/profile.hpp"
#include "spec/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tachopll::Profile p = tachopll::ParseProfileCsv(text, "fuzz.csv");
    for (int k = -2; k <= 12; ++k) {
      (void)p.Speed(tachopll::Second(p.duration().value() * k / 10.0));
      (void)p.SpeedBefore(tachopll::Second(p.duration().value() * k / 10.0));
    }
  } catch (const tachopll::InputError&) {
  }
  return 0;
}
