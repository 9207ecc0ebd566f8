#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/scenario.hpp"
#include "spec/spec.hpp"

namespace tachopll {

struct DesignResult;

/// One way to read the wheel's speed, scored on the paper's profiles (issue 14, "the method for
/// the spec"): an analog PLL behind one SIG front end, or a microcontroller method on the same
/// disc (or on a finer encoder, for reference), with what it costs to build.
struct MethodRow {
  std::string method;     ///< "PLL", "T" (full cycle), "T-last", "MT", "M", "tracking-PLL"
  std::string front_end;  ///< PLL rows: "1x", "2x", "4x"
  int holes{0};
  bool chosen{false};     ///< PLL rows: the front end the design built
  bool same_disc{true};   ///< the robot's own disc (false: a finer encoder, a reference only)
  bool locked{true};
  std::vector<double> rel_error;  ///< Σ|e|/Σ|v| per profile, in MethodTable::profiles' order
  std::vector<double> rmse_m_s;   ///< per profile
  double score{0.0};      ///< mean of rel_error over the profiles (the ranking)
  int parts{0};           ///< placed parts the method needs between the encoder and the host
  int ics{0};             ///< of which ICs
  std::string cost_class; ///< "analog board", "firmware: capture timer", "finer encoder", …
  std::string needs;      ///< what the host must offer (an ADC channel, a capture input, …)
};

/// Every method side by side and which to build (design.json `methods`, report section "Which
/// method to build", the end of `compare`).
struct MethodTable {
  std::vector<std::string> profiles;  ///< "square", "triangle", "chirp"
  std::vector<MethodRow> rows;        ///< PLL rows first (the built one first), then the rest
  std::string recommended;            ///< the row to build, e.g. "PLL 2x" or "T (full cycle)"
  bool capture_wins{false};           ///< a microcontroller method is the one to build
  double edge_rate_hz{0.0};           ///< both edges of A at the top speed: 2·f_emax (the capture's interrupts)
  std::string reason;                 ///< why, in a sentence or three
  std::uint64_t seed{0};              ///< the disc's error draw the runs used
};

/// The margin by which the PLL must beat the best microcontroller method on the same disc
/// before the board is worth its parts, its calibration and an ADC channel: the capture's score
/// must exceed (1 + this) × the PLL's (tachopll's choice). The figures move with the draw of the
/// disc's errors (the hobby kit's T method: 1.05 % with seed 1, 1.22 % with seed 42), so a verdict
/// near the margin is a tie either way.
inline constexpr double kPllMustWinBy = 0.10;

/// Edges per second above which a capture interrupt per edge stops being free on a small
/// microcontroller (a 1–2 µs handler: 5–10 % of its time at 50 k/s); above it the table says a
/// DMA capture or a hardware period counter is needed.
inline constexpr double kCaptureInterruptLimitHz = 5e4;

/// The recommendation: the best method on the robot's own disc by score, the last-interval T
/// method excepted (shown, never recommended: it rests on the duty being exactly ½).
/// Builds the table from the paper's runs (each with the built PLL in pll_method, the other
/// front ends in other_plls and the baselines), `pll_parts` and `pll_ics` keyed by front end
/// ("2x"), and the spec (the disc's hole count, the top encoder frequency, the timer clock).
MethodTable BuildMethodTable(const Spec& spec, const std::vector<ScenarioResult>& runs,
                             const std::map<std::string, int>& pll_parts,
                             const std::map<std::string, int>& pll_ics, double timer_clock_hz,
                             std::uint64_t seed);

/// The table of a validated design: the paper runs of its validation, the other front ends from
/// their design-profile scores (the same profiles, disc and seed), each front end's board counted
/// by BuildBoard.
MethodTable MethodTableFor(const DesignResult& r, std::uint64_t seed);

/// The placed parts and ICs of each feasible front end's board (keys "1x", "2x", "4x").
void CountFrontEndBoards(const DesignResult& r, std::map<std::string, int>& parts,
                         std::map<std::string, int>& ics);

/// The row's name as the tables print it: "PLL 2x", "T (full cycle)", "T (last interval)", "M/T",
/// "M", "tracking PLL".
std::string MethodLabel(const MethodRow& row);

}  // namespace tachopll
