#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "design/circuit_design.hpp"
#include "design/evaluator.hpp"
#include "design/loop_analysis.hpp"
#include "design/monte_carlo.hpp"
#include "design/nlopt_minimizer.hpp"
#include "design/spec_check.hpp"
#include "sim/profile.hpp"

namespace tachopll {

/// How `tachopll design` searches.
struct DesignOptions {
  std::uint64_t seed{42};
  int monte_carlo_builds{1000};
  int threads{2};
  int global_evaluations{100};  ///< per topology (GN_CRS2_LM, seeded)
  int local_evaluations{100};   ///< per topology (LN_BOBYQA)
  double min_yield{0.95};       ///< a design meets the spec when nominal passes and yield ≥ this
};

/// A topology the designer considers.
enum class Topology {
  kPc1Rc,         ///< the paper's: XOR + first-order RC
  kPc1RcPost,     ///< XOR + RC, plus a buffered RC post-filter
  kPc2LagLeadPost,  ///< PC2 + lag-lead, plus a buffered RC post-filter (against the R4 pulses)
};
std::string TopologyName(Topology t);

/// One topology's best design and how it scored.
struct Candidate {
  Topology topology{Topology::kPc1Rc};
  CircuitDesign ideal;     ///< the continuous optimum
  CircuitDesign snapped;   ///< the best E-series set in its neighbourhood
  double ideal_cost{0.0}, cost{0.0};
  std::vector<ProfileScore> scores;  ///< snapped, nominal
  MinimizationSummary summary;
  LoopFigures loop;
  std::vector<std::string> violations;  ///< constraints the snapped design misses
};

/// Everything `tachopll design` decides and measures.
struct DesignResult {
  CheckReport check;
  bool feasible{false};
  std::vector<std::string> reasons;  ///< why infeasible or failing, and warnings
  Candidate chosen;
  std::vector<Candidate> candidates;  ///< every topology's best, chosen first
  std::vector<std::pair<CircuitDesign, double>> alternatives;  ///< runner-up E-series sets, cost
  Candidate hand;                       ///< the datasheet-procedure design, same scoring
  MonteCarloResult tolerance;
  /// The chosen design on the check outside the optimisation: the ramp at the spec's
  /// acceleration limits (lock held at max accel/decel).
  std::vector<ProfileScore> extra_scores;
  bool nominal_pass{false};
  bool meets_spec{false};
  double calibration_residual_m_s{0.0};  ///< worst static error after two-point calibration
  std::vector<Component> components;     ///< chosen parts with their ideal values
  std::string tradeoff;                  ///< the trade-off the objective made, in words
};

/// Checks, optimises each topology (log-space NLopt: global then local, seeded), snaps to the
/// E-series jointly, compares with the datasheet-procedure design (the result is never worse),
/// validates the winner and runs the tolerance analysis.
/// @throws InputError for bad input (as CheckSpec).
DesignResult RunDesign(const Spec& spec, const std::string& source, const ChipLibrary& chips,
                       const DesignOptions& options);

/// The profiles a design is optimised and toleranced on: square, triangle and chirp (the spec's
/// or the defaults), plus steady holds at the lowest speed (2 s: the sampled PC2 loop and the
/// XOR's phase limit are tested where they are weakest) and at the highest (1 s: the ripple and
/// the VCO's top).
std::vector<Profile> DesignProfiles(const Spec& spec, const FrequencyWindow& window);

/// The worst static error of the two-point calibration over the speed range (m/s).
double CalibrationResidual(const Spec& spec, const CircuitDesign& design);

}  // namespace tachopll
