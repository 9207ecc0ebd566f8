#include "units/engineering_notation.hpp"

#include <catch2/catch.hpp>
#include <stdexcept>

namespace tachopll {

TEST_CASE("Engineering notation parses the forms BOMs and schematics use") {
  CHECK(ParseEngineering("4k7") == Approx(4700));
  CHECK(ParseEngineering("220k") == Approx(220e3));
  CHECK(ParseEngineering("1u") == Approx(1e-6));
  CHECK(ParseEngineering("100n") == Approx(100e-9));
  CHECK(ParseEngineering("2.2 M\xCE\xA9") == Approx(2.2e6));
  CHECK(ParseEngineering("2M2") == Approx(2.2e6));
  CHECK(ParseEngineering("4R7") == Approx(4.7));
  CHECK(ParseEngineering("470R") == Approx(470));
  CHECK(ParseEngineering("47kohm") == Approx(47e3));
  CHECK(ParseEngineering("100nF") == Approx(100e-9));
  CHECK(ParseEngineering("1\xC2\xB5") == Approx(1e-6));
  CHECK(ParseEngineering("4.7e3") == Approx(4700));
  CHECK(ParseEngineering("  33p ") == Approx(33e-12));
  CHECK(ParseEngineering("10 mV") == Approx(0.01));
  CHECK(ParseEngineering("1meg") == Approx(1e6));
  CHECK(ParseEngineering("6.54 Hz") == Approx(6.54));
}

TEST_CASE("Engineering notation rejects what is not a value, naming the text") {
  for (const char* bad : {"", "k", "4k7k", "abc", "1.2.3", "47 kg", "1e", "--1"}) {
    INFO(bad);
    CHECK_THROWS_AS(ParseEngineering(bad), std::invalid_argument);
  }
  CHECK_THROWS_WITH(ParseEngineering("4x7"), Catch::Contains("\"4x7\""));
}

TEST_CASE("Report values print with an SI prefix") {
  CHECK(FormatSi(47e3, "\xCE\xA9") == "47 k\xCE\xA9");
  CHECK(FormatSi(100e-9, "F") == "100 nF");
  CHECK(FormatSi(6.5378, "Hz") == "6.54 Hz");
  CHECK(FormatSi(2.2e6, "\xCE\xA9") == "2.2 M\xCE\xA9");
  CHECK(FormatSi(999.7, "Hz") == "1 kHz");
  CHECK(FormatSi(0.435, "Hz") == "435 mHz");
  CHECK(FormatSi(1e-6, "F") == "1 \xC2\xB5" "F");
}

TEST_CASE("Part values print the way BOMs write them") {
  CHECK(FormatPartValue(4700, true) == "4k7");
  CHECK(FormatPartValue(220e3, true) == "220k");
  CHECK(FormatPartValue(1e-6, false) == "1u");
  CHECK(FormatPartValue(100e-9, false) == "100n");
  CHECK(FormatPartValue(4.7e-9, false) == "4n7");
  CHECK(FormatPartValue(2.2e6, true) == "2M2");
  CHECK(FormatPartValue(4.7, true) == "4R7");
  CHECK(FormatPartValue(470, true) == "470R");
  CHECK(FormatPartValue(1.02e3, true, 3) == "1k02");
  CHECK(FormatPartValue(10e3, true) == "10k");
}

TEST_CASE("Printed part values parse back to the same value") {
  for (double v : {4.7, 47.0, 470.0, 4.7e3, 1.02e3, 22e3, 220e3, 2.2e6, 33e-12, 4.7e-9, 100e-9,
                   1e-6, 2.2e-6}) {
    INFO(v);
    CHECK(ParseEngineering(FormatPartValue(v, v > 1.0)) == Approx(v));
  }
}

}  // namespace tachopll
