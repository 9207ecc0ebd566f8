#pragma once

#include <cstdint>
#include <vector>

#include "design/bring_up.hpp"
#include "design/calibration.hpp"
#include "design/candidate.hpp"
#include "design/disc_sensitivity.hpp"
#include "design/method_choice.hpp"
#include "design/monte_carlo.hpp"
#include "design/netlist_stimulus.hpp"
#include "design/spec_check.hpp"
#include "design/direction.hpp"
#include "design/standstill.hpp"
#include "design/validation.hpp"
#include "spec/finding.hpp"
#include "spec/spec_json.hpp"

namespace tachopll {

/// How `tachopll design` searches.
struct DesignOptions {
  std::uint64_t seed{42};        ///< encoder hole errors and jitter, Monte Carlo draws
  int monte_carlo_builds{1000};
  int threads{2};
  int global_evaluations{100};   ///< per topology (GN_DIRECT_L: deterministic, draws no numbers)
  int local_evaluations{100};    ///< per topology (LN_BOBYQA)
  /// The optimiser's model. kSmallSignal (the default): the global stage on the small-signal
  /// model where it pays, the local stage and the E-series screen exact, the whole search exact
  /// where the two disagree at the global optimum beyond kSmallSignalGlobalBound. kAveraged: the
  /// optimiser and the screen averaged where it holds and pays (the finalists re-scored exactly).
  /// kExact: exact throughout (the reference for the benchmarks).
  RunFidelity search_fidelity{RunFidelity::kSmallSignal};
  double min_yield{0.95};        ///< a design meets the spec when nominal passes and yield ≥ this
  bool validate{true};           ///< false: stop after choosing the parts (no validation,
                                 ///< tolerance analysis or netlist)
};

/// Wall time of each stage, s (for the benchmark: never written to an output, which must not
/// depend on the machine).
struct StageTimes {
  double check{0}, optimise{0}, hand{0}, validate{0}, tolerance{0}, disc{0}, total{0};
};

/// One SIG front end the designer tried (pll.front_end "auto"): its best design's figures.
struct FrontEndOption {
  FrontEnd front_end{FrontEnd::k1x};
  bool feasible{false};
  double cost{0.0};                    ///< the chosen design's objective (NaN: infeasible)
  std::vector<ProfileScore> scores;    ///< the chosen design's design-profile scores
  std::string topology;
  bool chosen{false};
  /// Its best topology was over kSmallSignalHopeless × a front end's searched before on both
  /// models after the global stage, so it was not searched further (its cost: the global
  /// optimum's nearest E-series set, not a polished design).
  bool cut_short{false};
  Spec spec;                           ///< the spec with this front end
  CircuitDesign design;                ///< its chosen parts (when feasible)
};

/// Everything `tachopll design` decides and measures, stage by stage.
struct DesignResult {
  CheckReport check;                 ///< validate: the window and the chip verdict
  bool feasible{false};
  std::vector<Finding> findings;     ///< the check's, then the design's (verdict.hpp's order)
  std::vector<Candidate> candidates; ///< optimise: every topology's best, cheapest first
  Candidate hand;                    ///< the datasheet-procedure design, scored the same way
  Candidate chosen;                  ///< pick: the winner
  bool hand_kept{false};             ///< the hand design scored better than the optimiser's
  std::vector<Alternative> alternatives;
  Validation validation;             ///< validate: design experiment, checks, paper runs
  MonteCarloResult tolerance;        ///< tolerance analysis
  DiscSensitivity disc;              ///< the design on discs of growing hole error
  bool nominal_pass{false};
  bool meets_spec{false};
  CalibrationCheck calibration;          ///< the calibration scheme and its static error
  std::vector<Component> components;     ///< chosen parts with their ideal values
  SpiceRun netlist;                      ///< the stimulus of netlist.cir
  BringUpBands bring_up;                 ///< what the bench reads at bring-up, with its Monte Carlo range
  StandstillDesign standstill;           ///< the standstill detector and its stop run
  DirectionCheck direction;              ///< a two-channel encoder's signed reading on the reverse run
  StageTimes times;                      ///< wall time per stage
  /// The front ends compared (one row, the spec's, unless pll.front_end is "auto"); the check's
  /// spec carries the chosen one.
  std::vector<FrontEndOption> front_ends;
  /// Every PLL front end and microcontroller method on the paper's profiles, and which to build
  /// (validated designs only).
  MethodTable methods;
};

/// The front ends a spec lets the designer try: the one it names; with "auto" 1×, 2× (unless
/// the spec asks for PC1) and 4× (with two channels).
std::vector<FrontEnd> FrontEndsOf(const Spec& spec);

/// The design pipeline, in stages that each return data (Ceres Solver::Solve style):
/// check the spec → select topologies → optimise each (log-space NLopt: DIRECT-L then BOBYQA)
/// and snap it jointly to the E-series → score the datasheet procedure → pick the winner →
/// validate (design experiment, ramp, paper profiles with baselines) → tolerance analysis →
/// verdict. @throws InputError for bad input (as CheckSpec).
DesignResult RunDesign(const Spec& spec, const std::string& source, const ChipLibrary& chips,
                       const DesignOptions& options);

/// The same stages after the optimisation, on given parts (`tachopll verify`): check the spec,
/// score `parts` as the optimiser would have, validate, disc sweep, tolerance analysis, verdict.
/// The calibration is redone on the current chip model with the parts' number of points (a
/// board is calibrated on the bench). @throws InputError for bad input (as CheckSpec).
DesignResult EvaluateDesign(const Spec& spec, const std::string& source, const ChipLibrary& chips,
                            const CircuitDesign& parts, const DesignOptions& options);

/// The profiles a design is optimised and toleranced on: square, triangle and chirp (the spec's
/// or the defaults), steady holds at the lowest speed (2 s: the sampled PC2 loop and the XOR's
/// phase limit are tested where they are weakest) and at the highest (1 s: the ripple and the
/// VCO's top), and the low-speed dynamics: steps between the lowest speed and twice it, and a
/// quarter-cycle phase kick while the lowest speed holds (ringing and slips where the loop's gain
/// is lowest).
std::vector<Profile> DesignProfiles(const Spec& spec, const FrequencyWindow& window);

}  // namespace tachopll
