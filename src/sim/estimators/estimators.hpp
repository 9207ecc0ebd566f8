#pragma once

#include <vector>

#include "sim/encoder.hpp"

namespace tachopll {

/// Digital velocity estimators on the same encoder edges, evaluated at the ADC instants
/// (velocity.md §3). `cycles_per_metre` = n·g/(π·d). All return m/s, one value per sample time.

/// M method: rising edges counted in windows [j·W, (j+1)·W) (half-open), v = count/(W·cpm),
/// reported at the end of each window; a sample between window ends shows the latest one.
std::vector<double> MMethod(const std::vector<EncoderEdge>& edges, const std::vector<double>& times,
                            double cycles_per_metre, double window_s);

/// T method, timing both edges, full cycle: every edge's timestamp (captured by a timer of
/// `clock_hz`, i.e. floored to its tick) minus that of the previous edge of the same direction is
/// one period, v = 1/(P·cpm): the disc's duty error cancels. The latest period holds until the
/// next edge; when no edge has come for longer than that period, v is capped at 1/(elapsed·cpm)
/// (the speed cannot be higher than that).
std::vector<double> TMethod(const std::vector<EncoderEdge>& edges, const std::vector<double>& times,
                            double cycles_per_metre, double clock_hz);

/// T method, timing both edges, last interval: every edge's timestamp minus that of the edge
/// before it (either direction) is half a period, v = 1/(2·Δt·cpm). It updates as often as the
/// full-cycle timing but takes the disc's duty as ½: a duty D gives alternate readings off by
/// 1/(2D) and 1/(2(1 − D)) (+11 % and −9 % at 45 %). Capped as TMethod when no edge has come for
/// longer than Δt: v ≤ 1/(2·elapsed·cpm).
std::vector<double> TMethodLastInterval(const std::vector<EncoderEdge>& edges,
                                        const std::vector<double>& times, double cycles_per_metre,
                                        double clock_hz);

/// M/T method (Ohmae 1982): at sample k, m rising edges between the last rising edge before
/// sample k − 1 and the last before sample k, over the time T_d between those two edges (timer
/// ticks): v = m/(T_d·cpm). No edge in the period: the previous value, capped as in TMethod.
std::vector<double> MtMethod(const std::vector<EncoderEdge>& edges,
                             const std::vector<double>& times, double cycles_per_metre,
                             double clock_hz);

/// The tracking PLL of motor-control firmware (ODrive encoder.cpp): counts are both edges
/// (2 per hole); per sample T_s: p += T_s·v; e = count − ⌊p⌋; p += T_s·kp·e; v += T_s·ki·e, with
/// kp = 2·b, ki = b² (critically damped; V̂/V = b²/(s + b)², −3 dB at 0.644·b), and v snapped to
/// 0 below 0.5·T_s·ki. `bandwidth_rad_s` = b; it must satisfy T_s·kp < 1.
std::vector<double> TrackingPll(const std::vector<EncoderEdge>& edges,
                                const std::vector<double>& times, double cycles_per_metre,
                                double bandwidth_rad_s, double initial_speed);

}  // namespace tachopll
