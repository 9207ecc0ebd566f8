#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "design/circuit_design.hpp"
#include "design/evaluator.hpp"
#include "design/variation.hpp"

namespace tachopll {

/// The tolerance analysis of a design: `builds` boards, each drawn as a real batch would come:
/// every part uniform in its tolerance band with its technology's tempco (resistors ±ppm,
/// capacitors by dielectric), the chip's VCO spread, tempco, knee and bow uniform in the
/// datasheet's bounds, the supply in its tolerance, the temperature uniform in the spec's range,
/// the PC2 leakage uniform up to its maximum at that temperature (either sign), and the disc's
/// hole errors a fresh draw. Each board is trimmed (if it has a trimmer) and calibrated at the
/// calibration temperature as on the bench, then scored on the design experiment at its own
/// temperature. Seeded per build (seed, index), spread over `threads`: same inputs, same answer.
/// At which fidelity the builds were simulated (design.json tolerance.fidelity).
struct MonteCarloFidelity {
  /// "linearised": LinearisedBuildModel predicted every build, the check builds and every build
  /// predicted within `bound` of failing were re-run exactly and counted on their exact figures;
  /// "exact": every build ran on the event-driven simulator (`reason` says why).
  std::string model{"exact"};
  std::string reason;
  int model_runs{0};                  ///< exact runs the model took (each on every profile)
  int checked_builds{0};              ///< builds re-run to measure the disagreement
  int exact_builds{0};                ///< builds counted on their own exact run
  double max_margin_difference{0.0};  ///< largest |exact − predicted| requirement margin, check builds
  double max_rel_difference{0.0};     ///< largest |exact − predicted|/exact worst RMSE, check builds
  double bound{0.0};                  ///< the stated bound: 1.5 × max_margin_difference, ≥ 0.02
  /// Builds whose phase-kick profile ran exactly (on their own disc) and the rest was predicted,
  /// not re-run in full: where the kick's ringing figures widened the disagreement and running
  /// the kick alone was less work (then max_margin_difference and bound are those of the margin
  /// without the kick's ringing terms, SmoothRequirementMargin, and margin_difference_with_kick
  /// is the whole margin's, ringing included); 0 otherwise.
  int kick_exact_builds{0};
  double margin_difference_with_kick{0.0};
};

struct MonteCarloResult {
  int builds{0};
  int passed{0};
  double yield{0.0};
  double worst_rmse_m_s{0.0};      ///< largest RMSE over builds and profiles
  double p95_rmse_m_s{0.0};
  double worst_lag_s{0.0};
  int unlocked_builds{0};
  int constraint_builds{0};        ///< builds whose own parts break a design constraint
  double worst_phase_margin_rad{0.0};  ///< PC1: smallest margin from the XOR limits
  std::vector<double> rmse_per_build;  ///< max over the profiles, per build
  std::vector<double> temperature_per_build;  ///< °C, per build
  std::vector<std::string> includes;   ///< what the draws cover (design.json tolerance.includes)
  /// Why builds fail: "<code> on <profile>" (or a constraint's code) → number of builds, by the
  /// first failure of each build.
  std::map<std::string, int> failures;
  MonteCarloFidelity fidelity;
};

/// One quantity a build draws, uniform in [lo, hi]: a part's factor or tempco, the chip's spread,
/// tempco, knee or bow, the supply, the temperature, the leakage or C2's insulation fraction.
/// `dynamic`: it moves the loop's dynamics, not only its static transfer (the tempcos move only
/// the static transfer, through the temperature; LinearisedBuildModel linearises the dynamic ones).
struct BuildAxis {
  std::string name;  ///< "R3.factor", "C2.tempco", "chip.spread", "temperature", ...
  double lo{0.0}, hi{0.0};
  bool dynamic{true};
};

/// The axes of a design's builds in the order DrawBuild draws them (the parts in ForEachPart
/// order, factor then tempco; the trimmer's; then the chip's, the supply, the temperature, the
/// leakages).
std::vector<BuildAxis> BuildAxes(const Spec& spec, const CircuitDesign& design);

/// The build at coordinates `x` (one per BuildAxes entry).
BuildVariation VariationAt(const std::vector<BuildAxis>& axes, const std::vector<double>& x);

/// The coordinates of build `i` (deterministic in seed and i), uniform in each axis.
std::vector<double> DrawCoordinates(const std::vector<BuildAxis>& axes, std::uint64_t seed, int i);

/// What build `i` draws (deterministic in seed and i).
BuildVariation DrawBuild(const Spec& spec, const CircuitDesign& design, std::uint64_t seed, int i);

/// A built board as it runs: its parts at the build's temperature with the calibration taken at
/// the calibration temperature, and the current into C2 while PC2 floats (A, negative
/// discharging: the 3-state leakage of either sign less C2's insulation leakage).
struct RunningBoard {
  CircuitDesign design;
  double c2_leakage_a{0.0};
};
RunningBoard BoardOf(const Spec& spec, const CircuitDesign& design, const BuildVariation& v);

/// Build `v` of the design, trimmed and calibrated at the calibration temperature, at its own
/// temperature, as the simulator sees it.
PllCircuit BuildOf(const Spec& spec, const CircuitDesign& design, const BuildVariation& v);

/// How builds are simulated: kAuto uses LinearisedBuildModel from 100 builds on (MonteCarloFidelity);
/// kExact runs every build on the event-driven simulator.
enum class BuildFidelity { kAuto, kExact };

MonteCarloResult RunMonteCarlo(const Spec& spec, const CircuitDesign& design,
                               const Evaluator& evaluator, int builds, std::uint64_t seed,
                               int threads, BuildFidelity fidelity = BuildFidelity::kAuto);

}  // namespace tachopll
