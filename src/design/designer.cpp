#include "design/designer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "design/calibration.hpp"
#include "design/complete_design.hpp"
#include "design/hand_design.hpp"
#include "design/selection.hpp"
#include "design/topology_search.hpp"
#include "design/verdict.hpp"
#include "sim/run_size.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {

std::vector<Profile> DesignProfiles(const Spec& spec, const FrequencyWindow& w) {
  std::vector<Profile> p = StandardProfiles(spec, w);
  for (ProfileId id : {ProfileId::kHoldMinSpeed, ProfileId::kHoldMaxSpeed, ProfileId::kStepMinSpeed,
                       ProfileId::kPhaseKickMinSpeed}) {
    p.push_back(NamedProfile(id, spec, w));
  }
  return p;
}

namespace {

// Seconds since `t0`, and restarts it.
double Lap(std::chrono::steady_clock::time_point& t0) {
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - t0).count();
  t0 = now;
  return s;
}

struct SearchOutcome {
  std::vector<Candidate> candidates;
  std::vector<Alternative> pool;
};

// Optimises every topology, one after the other, each on all the threads: a candidate's runs go
// side by side (DesignCost), and so do the E-series sets. One thread per topology left a core
// idle: three topologies on two cores, or a 1x front end's two or three beside a 2x front end's
// one.
SearchOutcome OptimiseTopologies(const DesignContext& c, const std::vector<Topology>& topologies,
                                 const DesignOptions& options, double cost_to_beat) {
  const SearchBudget budget{options.global_evaluations, options.local_evaluations, options.seed,
                           options.search_fidelity};
  std::vector<Candidate> found(topologies.size());
  std::vector<std::vector<Alternative>> pools(topologies.size());
  // PC2's first: it won on every sample, and a PC1 topology far behind it is then not searched
  // past its global stage (kSmallSignalHopeless). The candidates keep the topologies' order.
  std::vector<size_t> order(topologies.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_partition(order.begin(), order.end(),
                        [&](size_t k) { return ComparatorOf(topologies[k]) == PhaseComparator::kPc2; });
  // The bar a topology is hopeless against: the best design of no violation found so far, here or
  // on a front end searched before (`cost_to_beat`).
  double best = cost_to_beat;
  for (size_t k : order) {
    found[k] = OptimiseTopology(c, topologies[k], budget, pools[k], std::max(1, options.threads), best);
    if (std::isfinite(found[k].cost) && found[k].violations.empty()) best = std::min(best, found[k].cost);
  }
  SearchOutcome out;
  for (size_t i = 0; i < topologies.size(); ++i) {
    out.candidates.push_back(found[i]);
    out.pool.insert(out.pool.end(), pools[i].begin(), pools[i].end());
  }
  return out;
}

// The datasheet procedure for each comparator the topologies use, scored the same way; the
// cheapest is the floor the optimiser is compared with.
Candidate HandCandidate(const DesignContext& c, const std::vector<Topology>& topologies) {
  Candidate best;
  bool first = true;
  for (Topology t : topologies) {
    if (t == Topology::kPc1RcPost) continue;  // the procedure has no PC1 post-filter variant
    CircuitDesign d = HandDesign(c.spec, c.chip, ComparatorOf(t), FilterOf(t));
    CompleteDesign(c, d);  // the same trim, readout scaling and calibration as the optimiser's
    const Candidate hand = ScoreDesign(c, d, t);
    if (first || hand.cost < best.cost) best = hand;
    first = false;
  }
  return best;
}

std::vector<Component> ComponentsWithIdeals(const Spec& spec, const Candidate& chosen) {
  std::vector<Component> components = chosen.snapped.Components(spec);
  for (Component& comp : components) {
    for (const Component& id : chosen.ideal.Components(spec)) {
      // A row that knows its own ideal keeps it (RV1: the span needed, not the value sold).
      if (id.ref == comp.ref) comp.ideal = id.ideal > 0 ? id.ideal : id.value;
    }
  }
  return components;
}

Finding NoTopology() {
  return {Severity::kInfeasible, "no-topology", "pll.loop_filter", NAN, NAN, "",
          "pll.phase_comparator and pll.loop_filter name no topology tachopll designs (PC1 with "
          "rc, PC2 with lag-lead)"};
}

// Validate → tolerance analysis → verdict, on the chosen design.
void Finish(const DesignContext& c, const DesignOptions& options, DesignResult& r) {
  auto t0 = std::chrono::steady_clock::now();
  r.validation = ValidateDesign(c, r.chosen, options.seed, options.threads);
  r.times.validate = Lap(t0);
  r.tolerance = RunMonteCarlo(c.spec, r.chosen.snapped, c.evaluator, options.monte_carlo_builds,
                              options.seed, options.threads);
  r.times.tolerance = Lap(t0);
  r.disc = SweepDiscError(c.spec, r.chosen.snapped, options.seed, options.threads);
  r.times.disc = Lap(t0);
  Verdict verdict = JudgeDesign(c.spec, r.chosen, r.validation, r.tolerance, options.min_yield);
  r.nominal_pass = verdict.nominal_pass;
  r.meets_spec = verdict.meets_spec;
  r.findings.insert(r.findings.end(), verdict.findings.begin(), verdict.findings.end());
  r.calibration = CheckCalibration(c.spec, r.chosen.snapped, CalibrationPointCount(r.chosen.snapped.calibration));
  r.netlist = NetlistStimulus(c.spec, r.chosen.snapped, options.seed);
  r.bring_up = ComputeBringUpBands(c.spec, r.chosen.snapped, c.w, options.monte_carlo_builds, options.seed);
  r.standstill = DesignStandstill(c.spec, r.chosen.snapped, c.w, options.seed);
  if (!r.standstill.meets) {
    r.findings.push_back(MakeFinding(Severity::kWarning, "standstill", "", NAN, NAN, "", r.standstill.message));
  }
  r.direction = CheckDirection(c.spec, r.chosen.snapped, c.w, r.standstill, options.seed);
  if (r.direction.present && !r.direction.meets) {
    r.findings.push_back(MakeFinding(Severity::kWarning, "direction", "", NAN, NAN, "", r.direction.message));
  }
  r.times.validate += Lap(t0);
}

}  // namespace

namespace {

// The topology of a design's comparator, filter and post-filter.
Topology TopologyOfDesign(const CircuitDesign& d) {
  if (d.comparator == PhaseComparator::kPc2) return Topology::kPc2LagLeadPost;
  return d.filter.post.empty() ? Topology::kPc1Rc : Topology::kPc1RcPost;
}

}  // namespace

DesignResult EvaluateDesign(const Spec& spec, const std::string& source, const ChipLibrary& chips,
                            const CircuitDesign& parts, const DesignOptions& options) {
  DesignResult r;
  r.check = CheckSpec(spec, source, chips);
  r.feasible = r.check.verdict.feasible;
  r.findings = r.check.verdict.findings;
  if (!r.feasible) return r;
  const FrequencyWindow& w = r.check.window;
  const Evaluator evaluator(Experiment(spec, DesignProfiles(spec, w), options.seed));
  const DesignContext c{spec,
                        *r.check.chip,
                        w,
                        evaluator,
                        spec.pll.supply,
                        ParseESeries(spec.parts.resistor_series).value_or(ESeries::kE24),
                        ParseESeries(spec.parts.capacitor_series).value_or(ESeries::kE12),
                        parts.trim.present(),
                        ConditionsFor(spec, *r.check.chip, parts.trim.present())};
  CircuitDesign d = parts;
  d.calibration = CalibrateAt(spec, d, CalibrationSpeeds(spec, CalibrationPointCount(parts.calibration)));
  r.chosen = ScoreDesign(c, d, TopologyOfDesign(d));
  r.hand = r.chosen;
  r.candidates = {r.chosen};
  r.components = d.Components(spec);
  if (options.validate) {
    Finish(c, options, r);
    r.methods = MethodTableFor(r, options.seed);
  }
  return r;
}

namespace {

// The validation's baselines run the paper's profiles on the spec's encoder and on a 4096-count
// reference (FineEncoderHoles), at the spec's front end: a run too large for the reference is
// refused before the search, not after it (a 1 mm wheel: 149 M edges on the square, found 12 s in).
void CheckBaselineRunSizes(const Spec& spec) {
  const int fine = FineEncoderHoles(spec);
  for (const Profile& p : DesignProfiles(spec, ComputeFrequencyWindow(spec))) {
    if (!IsPaperProfile(p.id())) continue;
    const RunSize size = EstimateRunSize(spec, p, fine);
    if (size.encoder_edges > kMaxRunEdges || size.adc_samples > kMaxRunSamples) {
      throw RunTooLarge(p.name() + " baseline (the validation's M method on a " + std::to_string(fine) +
                            "-count reference encoder)",
                        p.duration().value(), fine, size);
    }
  }
}

// `cost_to_beat`: the best cost of a front end searched before (OptimiseTopologies).
DesignResult RunDesignFor(const Spec& spec, const std::string& source, const ChipLibrary& chips,
                          const DesignOptions& options,
                          double cost_to_beat = std::numeric_limits<double>::infinity()) {
  const auto start = std::chrono::steady_clock::now();
  auto t0 = start;
  DesignResult r;
  r.check = CheckSpec(spec, source, chips);
  r.feasible = r.check.verdict.feasible;
  r.findings = r.check.verdict.findings;
  r.times.check = Lap(t0);
  if (!r.feasible) return r;
  CheckBaselineRunSizes(spec);
  const std::vector<Topology> topologies = SelectTopologies(spec);
  if (topologies.empty()) {
    r.findings.push_back(NoTopology());
    r.feasible = false;
    return r;
  }
  const FrequencyWindow& w = r.check.window;
  const Evaluator evaluator(Experiment(spec, DesignProfiles(spec, w), options.seed));
  const DesignContext c{spec,
                        *r.check.chip,
                        w,
                        evaluator,
                        spec.pll.supply,
                        ParseESeries(spec.parts.resistor_series).value_or(ESeries::kE24),
                        ParseESeries(spec.parts.capacitor_series).value_or(ESeries::kE12),
                        r.check.trimmed,
                        ConditionsFor(spec, *r.check.chip, r.check.trimmed)};
  SearchOutcome search = OptimiseTopologies(c, topologies, options, cost_to_beat);
  r.times.optimise = Lap(t0);
  r.hand = HandCandidate(c, topologies);
  r.times.hand = Lap(t0);
  Selection selection = PickWinner(spec, search.candidates, r.hand, std::move(search.pool));
  r.candidates = std::move(search.candidates);
  r.chosen = std::move(selection.chosen);
  r.hand_kept = selection.hand_kept;
  r.alternatives = std::move(selection.alternatives);
  r.components = ComponentsWithIdeals(spec, r.chosen);
  if (r.hand_kept) {
    r.findings.push_back({Severity::kNote, "hand-design-kept", "", NAN, NAN, "",
                          "the datasheet-procedure design scored better than the optimiser's; it is kept"});
  }
  if (options.validate) Finish(c, options, r);
  r.times.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

// Validation, tolerance analysis and verdict of a design found with options.validate false.
void FinishFound(const DesignOptions& options, DesignResult& r) {
  const Spec& spec = r.check.spec;
  const FrequencyWindow& w = r.check.window;
  const Evaluator evaluator(Experiment(spec, DesignProfiles(spec, w), options.seed));
  const DesignContext c{spec,
                        *r.check.chip,
                        w,
                        evaluator,
                        spec.pll.supply,
                        ParseESeries(spec.parts.resistor_series).value_or(ESeries::kE24),
                        ParseESeries(spec.parts.capacitor_series).value_or(ESeries::kE12),
                        r.check.trimmed,
                        ConditionsFor(spec, *r.check.chip, r.check.trimmed)};
  Finish(c, options, r);
}

FrontEndOption OptionOf(const DesignResult& r) {
  FrontEndOption o;
  o.front_end = r.check.spec.pll.front_end;
  o.feasible = r.feasible && r.chosen.violations.empty();
  o.cost = r.feasible ? r.chosen.cost : NAN;
  o.scores = r.chosen.scores;
  o.topology = r.feasible ? ToString(r.chosen.topology) : "";
  o.cut_short = r.feasible && r.chosen.fidelity.hopeless;
  o.spec = r.check.spec;
  o.design = r.chosen.snapped;
  return o;
}

}  // namespace

std::vector<FrontEnd> FrontEndsOf(const Spec& spec) {
  if (spec.pll.front_end != FrontEnd::kAuto) return {spec.pll.front_end};
  std::vector<FrontEnd> out{FrontEnd::k1x};
  if (spec.pll.phase_comparator != PhaseComparator::kPc1) {
    out.push_back(FrontEnd::k2x);
    if (spec.encoder.channels == 2) out.push_back(FrontEnd::k4x);
  }
  return out;
}

DesignResult RunDesign(const Spec& spec, const std::string& source, const ChipLibrary& chips,
                       const DesignOptions& options) {
  const std::vector<FrontEnd> fronts = FrontEndsOf(spec);
  const auto start = std::chrono::steady_clock::now();
  if (fronts.size() == 1) {
    Spec one = spec;
    one.pll.front_end = fronts.front();
    DesignResult r = RunDesignFor(one, source, chips, options);
    r.front_ends = {OptionOf(r)};
    r.front_ends.front().chosen = true;
    if (options.validate && r.feasible) {
      r.methods = MethodTableFor(r, options.seed);
      // The method table is part of the design's time, as on the multi-front-end path below.
      r.times.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return r;
  }
  // Each front end designed on its own SIG (its window, VCO and loop), scored on the same
  // profiles and disc; the cheapest feasible one is validated. Ties go to fewer parts (1×).
  auto t0 = start;
  // The front ends search one after the other, each on all the threads (OptimiseTopologies): the
  // 1x front end has up to three topologies and the 2x/4x ones one, so a thread per front end
  // left a core idle for most of the search.
  DesignOptions search = options;
  search.validate = false;
  // A front end's topology far behind the best of the front ends before it on both models is not
  // searched further (kSmallSignalHopeless): the 2x front end of a fast encoder, hundreds of times
  // the 1x design's cost, took a third of its search.
  std::vector<DesignResult> found(fronts.size());
  double cost_to_beat = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < fronts.size(); ++i) {
    Spec s = spec;
    s.pll.front_end = fronts[i];
    found[i] = RunDesignFor(s, source, chips, search, cost_to_beat);
    if (OptionOf(found[i]).feasible) cost_to_beat = std::min(cost_to_beat, found[i].chosen.cost);
  }
  size_t best = 0;
  bool any = false;
  for (size_t i = 0; i < found.size(); ++i) {
    if (OptionOf(found[i]).feasible && (!any || found[i].chosen.cost < found[best].chosen.cost)) {
      best = i;
      any = true;
    }
  }
  DesignResult r = std::move(found[best]);
  r.times.optimise = Lap(t0) - r.times.check - r.times.hand;  // all front ends' searches
  for (size_t i = 0; i < found.size(); ++i) {
    r.front_ends.push_back(i == best ? OptionOf(r) : OptionOf(found[i]));
    r.front_ends.back().chosen = i == best;
  }
  if (options.validate && r.feasible) {
    FinishFound(options, r);
    r.methods = MethodTableFor(r, options.seed);
  }
  r.times.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace tachopll
