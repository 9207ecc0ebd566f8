#pragma once

#include <cstdint>
#include <string>

#include "design/circuit_design.hpp"
#include "design/standstill.hpp"
#include "spec/spec.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {

/// The signed reading of a two-channel encoder (issue 14): U7's second flip-flop stores B at A's
/// falling edges (sim/direction_detector.hpp), DIR (J3) is high forward, and the host reads
/// +speed or −speed while MOVING is high, zero while it is low. Checked on the exact `reverse`
/// run (forward → stop → backward → stop → forward) with the standstill detector's nominal timing.
struct DirectionCheck {
  bool present{false};        ///< a two-channel encoder with the standstill detector
  std::string message;
  double duration_s{0.0};
  /// Time with MOVING high and the signed reading's sign opposite the wheel's (|u| ≥ 1 % of the
  /// lowest speed): must be 0.
  double wrong_sign_s{0.0};
  /// The largest |reading| − |u| with the right sign while MOVING (m/s; ≤ kPeakExcessLimitMps).
  double peak_excess_m_s{0.0};
  double rmse_signed_m_s{0.0};    ///< the host's signed reading (zeros while MOVING is low) against u
  double rmse_unsigned_m_s{0.0};  ///< the same without DIR (the magnitude alone, gated)
  bool meets{false};
};

DirectionCheck CheckDirection(const Spec& spec, const CircuitDesign& design, const FrequencyWindow& w,
                              const StandstillDesign& standstill, std::uint64_t seed);

}  // namespace tachopll
