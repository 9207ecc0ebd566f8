#pragma once

#include <vector>

#include "sim/encoder.hpp"

namespace tachopll {

/// The standstill detector's timing: two monostables (CD4538B, PW = R_X·C_X) and a D flip-flop
/// (CD4013B) on SIG's rising edges.
struct StandstillTiming {
  double timeout_s{0.0};  ///< T_a: half A's pulse, retriggered by every SIG rising edge
  double holdoff_s{0.0};  ///< T_b: half B's pulse, triggered when the rate check passes again
  /// false: no flip-flop, MOVING = Q_a AND NOT Q_b with Q_b triggered by Q_a rising (a bare
  /// edge timeout, for comparison: the first edge after a stop already counts as moving).
  bool rate_check{true};
};

/// What the detector tells the host at each instant.
struct StandstillFlags {
  std::vector<bool> moving;  ///< MOVING at each requested instant
  /// The instants MOVING changes, in order (its falls and rises).
  std::vector<double> falls, rises;
};

/// The standstill detector (a logic model of the circuit, exact at the edge instants).
///
///   Q_a  (monostable A, retriggerable): high on [r, r + T_a) after each SIG rising edge r, so it
///        stays high while edges come faster than 1/T_a and falls T_a after the last one.
///   Q_ff (D flip-flop, clocked by SIG's rising edge, D = Q_a): Q_a just before the edge, i.e.
///        whether the last interval between rising edges was shorter than T_a: the speed is back
///        above the threshold, not just one edge after a stop. (Q_a retriggers only after the
///        4538's propagation delay, hundreds of ns, beyond the 4013's hold time.)
///   Q_b  (monostable B, triggered by Q_ff rising): high on [t, t + T_b): the loop's settling.
///   MOVING = Q_a AND Q_ff AND NOT Q_b  (a diode AND to the host's logic supply).
///
/// Semantics: at an edge instant the new state holds (right-continuous, like PllSimulator), so
/// MOVING(t) uses the rising edges at or before t. At t_begin the wheel has been turning: Q_a and
/// Q_ff high, Q_b low, as if a rising edge had come at t_begin.
StandstillFlags DetectStandstill(const std::vector<EncoderEdge>& edges, double t_begin,
                                 const std::vector<double>& times, const StandstillTiming& timing);

/// The longest interval between consecutive SIG rising edges in [t0, t1] (s; 0 with fewer than
/// two).
double LongestRiseInterval(const std::vector<EncoderEdge>& edges, double t0, double t1);

}  // namespace tachopll
