#pragma once

#include <string>

#include "design/designer.hpp"

namespace tachopll {

/// The report's bench sections (markdown), each from the design's own figures:
/// where VCO_IN sits over the corners and how to trim R1 at bring-up;
std::string OperatingPointSection(const DesignResult& r);
/// the reading at the ends of the temperature range, calibrated at the calibration temperature;
std::string TemperatureSection(const DesignResult& r);
/// the loop where it is weakest: the step and the phase kick at the lowest speed against the
/// mid-range step;
std::string LowSpeedSection(const DesignResult& r);
/// the standstill detector (MOVING to the host) and its stop run;
std::string StandstillSection(const DesignResult& r);
/// the design on discs of growing hole-position error.
std::string DiscSection(const DesignResult& r);

}  // namespace tachopll
