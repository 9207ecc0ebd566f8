#include "design/netlist_stimulus.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "sim/encoder.hpp"
#include "sim/experiment.hpp"
#include "spec/json_structure.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {
namespace {

// ngspice's work grows with its steps (~12 µs each) and with the encoder and VCO cycles it
// resolves (~20 ms each, XSPICE flip-flops and breakpoints): the holds are shortened until the
// run has at most this many steps and encoder cycles, so that netlist.cir finishes in well under
// a minute.
constexpr double kMaxSpiceSteps = 1e6;
constexpr double kMaxEncoderCycles = 1500;

// The range-steps profile with holds no longer than the budget allows.
Profile BudgetedSteps(const Spec& spec, double max_step) {
  const FrequencyWindow w = ComputeFrequencyWindow(spec);
  const Profile steps = NamedProfile(ProfileId::kRangeSteps, spec, w);
  const auto& table = steps.table();
  double metres = 0.0;  // the distance the reference covers (the motor's differs little)
  for (size_t i = 1; i < table.size(); ++i) {
    metres += 0.5 * (table[i].second + table[i - 1].second) * (table[i].first - table[i - 1].first);
  }
  // Counted on the disc, not on SIG: a 2x/4x front end keeps the 1x run's length (the motor needs
  // the same time to settle), and ngspice resolves that many more pulses.
  const double cycles = metres * w.f_emax.value() / spec.motion.max_speed.value() / Multiplier(spec.pll.front_end);
  const double k = std::min({1.0, kMaxSpiceSteps * max_step / steps.duration().value(), kMaxEncoderCycles / cycles});
  if (k >= 1.0) return steps;
  std::vector<std::pair<double, double>> points;
  for (const auto& [t, v] : table) points.emplace_back(t * k, v);
  return Profile::Table(steps.name(), points, Second(steps.duration().value() * k), ProfileId::kRangeSteps);
}

}  // namespace

SpiceRun NetlistStimulus(const Spec& spec, const CircuitDesign& d, std::uint64_t seed) {
  const FrequencyWindow w = ComputeFrequencyWindow(spec);
  // A step resolves the fastest VCO period in ≥ 50 points (ngspice notes: 1e-5 s has converged
  // for the slow loops).
  const double max_step = std::min(1e-5, 0.02 / w.f_emax.value());
  // The netlist starts locked, so a short warm-up (a few encoder periods) is enough.
  const WarmupPolicy warmup{5.0, 0.02, 0.5};
  const Experiment experiment(spec, {BudgetedSteps(spec, max_step)}, seed, warmup);
  const PreparedProfile& q = experiment.at(0);
  SpiceRun run;
  // One line: a line break in the spec's name would start a netlist line.
  run.title = fmt::format("{}: {} {} {}, speed steps {} -> {} -> {} m/s", OneLine(spec.name), d.chip->part,
                          ToString(d.comparator), d.filter.kind == LoopFilterKind::kRc ? "RC" : "lag-lead",
                          spec.motion.min_speed.value(), spec.motion.max_speed.value(), spec.motion.min_speed.value());
  run.edges = q.edges;
  if (Multiplier(spec.pll.front_end) > 1) {
    // The netlist builds SIG from the encoder's channels with the board's gates and R10-C10; the
    // simulator's pulse is the nominal τ, the built one differs by its E-series rounding, which
    // PC2 (rising edges only) does not see. The channels are the experiment's own disc (seed).
    run.front_end = DesignSigFrontEnd(spec);
    const EncoderModel encoder = EncoderModel::FromSpec(spec, seed);
    run.a_edges = encoder.Edges(q.motion, Second(q.t_begin), Second(q.t_end));
    if (spec.pll.front_end == FrontEnd::k4x) {
      run.b_edges = encoder.ChannelB().Edges(q.motion, Second(q.t_begin), Second(q.t_end));
    }
    run.sig_source = fmt::format("the {} front end (U5, U4, R10, C10 as on the board) on encoder channel{} {} from the "
                                 "motor and encoder model: a pulse at every edge, {:.4g} ms wide (ln 2 R10 C10)",
                                 ToString(spec.pll.front_end), spec.pll.front_end == FrontEnd::k4x ? "s" : "", spec.pll.front_end == FrontEnd::k4x ? "A and B" : "A",
                                 1e3 * run.front_end.pulse_s);
  }
  run.t_begin = q.t_begin;
  run.t_end = q.t_end;
  run.profile = q.profile;
  const PllCircuit circuit = BuildCircuit(spec, d);
  run.initial_vco_in = circuit.vco.InputFor(q.initial_frequency_hz);
  run.initial_theta = LockedStartTheta(circuit, run.edges, run.t_begin, q.initial_frequency_hz);
  run.max_step = max_step;
  run.output_file = "netlist.out";
  return run;
}

}  // namespace tachopll
