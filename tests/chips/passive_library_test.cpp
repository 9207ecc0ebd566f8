// datasheets/passives.json as the designer reads it: which dielectric a capacitor of each role
// gets, by value, mounting and supply (known answers from the vendors' ranges in that file).
#include <catch2/catch.hpp>

#include "chips/passive_library.hpp"
#include "spec/input_error.hpp"

namespace tachopll {

TEST_CASE("Passives: the VCO timing capacitor is C0G where it is sold, film above") {
  const PassiveLibrary& lib = PassiveLibrary::Builtin();
  // KEMET C0G reaches 0.1 µF through-hole and SMD; above it PPS (SMD, to 0.22 µF) or PP (THT).
  CHECK(lib.DielectricFor("timing", 47e-9, false, 12.6)->name == "C0G");
  CHECK(lib.DielectricFor("timing", 220e-9, false, 12.6)->name == "PP film");
  CHECK(lib.DielectricFor("timing", 220e-9, true, 5.25)->name == "PPS film");
  // No SMD polypropylene, and PPS stops at 0.22 µF: a 1 µF SMD timing capacitor has no dielectric.
  CHECK(lib.DielectricFor("timing", 1e-6, true, 5.25) == nullptr);
}

TEST_CASE("Passives: the loop capacitor is C0G or film, and no class-2 ceramic appears anywhere") {
  const PassiveLibrary& lib = PassiveLibrary::Builtin();
  CHECK(lib.DielectricFor("loop", 47e-9, false, 12.6)->name == "C0G");
  CHECK(lib.DielectricFor("loop", 10e-6, false, 12.6)->name == "PET film");  // WIMA MKS 2, 5 mm pitch
  CHECK(lib.DielectricFor("loop", 22e-6, false, 12.6)->name == "PP film");   // WIMA MKP 4 to 33 µF
  CHECK(lib.DielectricFor("loop", 4.7e-6, true, 12.6)->name == "PET film");  // WIMA SMD-PET to 6.8 µF
  CHECK(lib.DielectricFor("loop", 10e-6, true, 12.6) == nullptr);
  CHECK(lib.MaxValue("loop", true, 12.6) == Approx(6.8e-6));
  CHECK(lib.Find("X7R") == nullptr);
}

TEST_CASE("Passives: a capacitor is rated for 1.25 x the highest supply") {
  const PassiveLibrary& lib = PassiveLibrary::Builtin();
  // ECHU X PPS is sold from 16 V: fine at 5 V + 5 % (1.25 × 5.25 = 6.6 V), not at 15 V + 5 %
  // (19.7 V), and no other SMD dielectric of the timing role reaches 0.22 µF.
  CHECK(lib.DielectricFor("timing", 220e-9, true, 5.25)->rating_v == 16.0);
  CHECK(lib.DielectricFor("timing", 220e-9, true, 15.75) == nullptr);
  // C0G and PET (50 V) carry an 18 V chip.
  CHECK(lib.DielectricFor("timing", 47e-9, false, 18.9)->name == "C0G");
  CHECK(lib.DielectricFor("loop", 10e-6, false, 18.9)->name == "PET film");
}

TEST_CASE("Passives: a WIMA film capacitor is snapped to E6, the stock series, and C0G to any series") {
  const PassiveLibrary& lib = PassiveLibrary::Builtin();
  // WIMA MKS 2 (rev 11.13): "0.01 uF to 10 uF (E12-values on request)" (datasheets/passives.json,
  // WIMA-E6). An E12 loop capacitor of 8.2 µF rounds up to 10 µF, 1.8 µF down to 1.5 µF.
  CHECK(lib.StockSeries("loop", 8.2e-6, false, 12.6, ESeries::kE12) == ESeries::kE6);
  CHECK(lib.SnapCapacitor("loop", 7.9e-6, true, 1e-10, 1e-3, false, 12.6, ESeries::kE12) == Approx(10e-6));
  CHECK(lib.SnapCapacitor("loop", 1.9e-6, false, 1e-10, 1e-3, false, 12.6, ESeries::kE12) == Approx(1.5e-6));
  // The spec's series stands where it is coarser already, and for C0G at every step.
  CHECK(lib.StockSeries("loop", 8.2e-6, false, 12.6, ESeries::kE6) == ESeries::kE6);
  CHECK(lib.SnapCapacitor("loop", 80e-9, true, 1e-10, 1e-3, false, 12.6, ESeries::kE12) == Approx(82e-9));  // C0G
  CHECK(lib.SnapCapacitor("timing", 80e-9, true, 1e-10, 1e-3, false, 12.6, ESeries::kE24) == Approx(82e-9));
  // Across the C0G/film border: 125 nF down lands on 120 nF (PP, an E12 step made to order),
  // so it goes to E6's 100 nF, which is C0G; up lands on 150 nF, an E6 value.
  CHECK(lib.SnapCapacitor("post", 125e-9, false, 1e-10, 1e-3, false, 12.6, ESeries::kE12) == Approx(100e-9));
  CHECK(lib.SnapCapacitor("post", 125e-9, true, 1e-10, 1e-3, false, 12.6, ESeries::kE12) == Approx(150e-9));
  CHECK(lib.SnapCapacitor("post", 105e-9, true, 1e-10, 1e-3, false, 12.6, ESeries::kE24) == Approx(150e-9));
  // The range bound is kept in the stock series too.
  CHECK(lib.SnapCapacitor("loop", 9.5e-6, true, 1e-10, 9e-6, false, 12.6, ESeries::kE12) == Approx(6.8e-6));
}

TEST_CASE("Passives: a malformed table names the file and the key") {
  CHECK_THROWS_WITH(PassiveLibrary::Parse("bad.json", R"({"kind": "passives"})"), Catch::Contains("datasheets/bad.json"));
  CHECK_THROWS_WITH(PassiveLibrary::Parse("bad.json", R"({"kind": "passives"})"), Catch::Contains("sources: required key is missing"));
}

}  // namespace tachopll
