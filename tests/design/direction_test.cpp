#include "design/direction.hpp"

#include <catch2/catch.hpp>

#include "design/design_file.hpp"
#include "design/standstill.hpp"
#include "test_support.hpp"

namespace tachopll {

TEST_CASE("Direction on the two-channel sample: the signed reading follows the wheel through the reverse run") {
  const LoadedDesign l = LoadDesignFile(test::SourcePath("reports/quadrature-2wd/design.json"), ChipLibrary::Builtin());
  const FrequencyWindow w = ComputeFrequencyWindow(l.spec);
  const StandstillDesign s = DesignStandstill(l.spec, l.design, w, 42);
  const DirectionCheck d = CheckDirection(l.spec, l.design, w, s, 42);
  REQUIRE(d.present);
  // Never the wrong sign while MOVING is up; never more than 0.05 m/s above the wheel.
  CHECK(d.wrong_sign_s == 0.0);
  CHECK(d.peak_excess_m_s <= kPeakExcessLimitMps);
  CHECK(d.meets);
  // DIR does its job: the magnitude alone is far off on the backward leg (measured RMSE 0.26 m/s
  // against 0.05 m/s signed).
  CHECK(d.rmse_unsigned_m_s > 3 * d.rmse_signed_m_s);
  // A one-channel encoder has no direction.
  Spec one = l.spec;
  one.encoder.channels = 1;
  CHECK_FALSE(CheckDirection(one, l.design, w, s, 42).present);
}

}  // namespace tachopll
