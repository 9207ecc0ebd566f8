#include "design/work_budget.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "design/topology.hpp"
#include "design/validation.hpp"
#include "sim/encoder.hpp"
#include "sim/experiment.hpp"
#include "sim/small_signal_pll_model.hpp"
#include "spec/input_error.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {
namespace {

// Snapped neighbourhood sets simulated per topology, the disc sweep's points, the validation's
// extra runs (checks, paper runs with their baselines, temperature corners) in design-profile
// equivalents.
constexpr double kDiscPoints = 9.0;
constexpr double kValidationEquivalents = 3.0;
// The search's exact evaluations after its global stage, per topology: BOBYQA's (13 ... 87 of
// its 100 on the samples and the sweep, stop 29) and the E-series screen's (up to 64 distinct
// sets, those that cannot be kept stopped early: 40 ... 50 full evaluations' runs on the
// samples), in full evaluations.
constexpr double kLocalEvaluations = 60.0;
constexpr double kScreenEvaluations = 64.0;
// The Monte Carlo at its linearised fidelity (monte_carlo.cpp): the model's exact runs (one per
// dynamic axis, about 20), the 32 check builds, and the re-runs near the limit (taken as 5 % of
// the builds; a design at the edge of its spec re-runs more, and its estimate is low by that).
constexpr double kModelRuns = 20.0;
constexpr double kCheckedBuilds = 32.0;
constexpr double kRerunFraction = 0.05;

// Exact design-experiment evaluations of `builds` Monte Carlo builds.
double MonteCarloEquivalents(int builds) {
  if (builds < 100) return builds;
  return std::min<double>(builds, kModelRuns + kCheckedBuilds + kRerunFraction * builds);
}

// The loop's settling time constant before the circuit is known: 1/(2π·f_vmax), as a loop that
// follows the motion roughly must (an estimate, not a bound: a slower loop is capped at the
// prepared warm-up, which the estimate then undercounts).
double LoopTau(const Spec& spec) {
  return 1.0 / (2 * kPi * std::max(ComputeFrequencyWindow(spec).f_vmax.value(), 1e-9));
}

// One run of profile p from its start, on the exact simulator: the encoder's and the VCO's edges
// and the ADC's samples. A phase kick is two runs (kicked and not), sampled `dense` times as
// often over the stretch around the kick (Experiment's PreparedProfile::dense and KickDenseSpan,
// ExpectedRunWork).
WorkEstimate ExactRun(const Spec& spec, const Profile& p, double cycles_per_m, double loop_tau) {
  const double duration = p.duration().value();
  double mean = 0.0;
  constexpr int kSteps = 400;
  for (int k = 0; k < kSteps; ++k) mean += p.Speed(Second(duration * (k + 0.5) / kSteps)).value() / kSteps;
  const double v0 = p.Speed(Second(0.0)).value();
  const WarmupPolicy policy;
  const double f0 = v0 * cycles_per_m;
  // A run that starts locked starts as late as its circuit allows (WarmupPolicy::CircuitSeconds);
  // the unlocked start keeps its whole warm-up (Experiment::RunStartS).
  const double warmup = p.id() == ProfileId::kUnlockedStart
                            ? policy.Seconds(f0)
                            : std::min(policy.Seconds(f0), std::max(policy.periods / std::max(f0, 1e-3),
                                                                    WarmupPolicy::kTimeConstants * loop_tau));
  const double fs = spec.adc.sample_rate.value();
  WorkEstimate w;
  // Two edges per cycle from the encoder and two from the VCO.
  w.edges = 4.0 * cycles_per_m * (mean * duration + v0 * warmup);
  w.samples = fs * duration;
  w.runs = 1.0;
  if (p.id() == ProfileId::kPhaseKickMinSpeed) {
    const int cap = std::max(1, static_cast<int>(4e5 / (fs * std::max(duration, 1e-3))));
    const double dense = std::clamp(std::ceil(8 * f0 / fs), 1.0, static_cast<double>(cap));
    // Two runs, each read `dense` times as often over its dense stretch (KickDenseSpan).
    const DenseSpan span = KickDenseSpan(kKickAtFraction * duration, kKickCycles, f0, spec.requirements.max_lag.value());
    const double stretch = std::max(0.0, std::min(span.until_s, duration) - span.from_s) * fs;
    w.edges *= 2.0;
    w.samples = 2.0 * (w.samples + (dense - 1.0) * stretch);
    w.runs = 2.0;
  }
  return w;
}

// The same run where the search scores it on the small-signal model (RunFidelity::kSmallSignal:
// where the model costs less, Experiment::SmallSignalPays): its samples and
// kSmallSignalGridPointWork per grid point, a point per 1/kGridPerE of ln f over SIG's range. The
// kick (whose ringing the model does not hold) and the unlocked start (which it refuses) stay exact.
WorkEstimate SearchRun(const Spec& spec, const Profile& p, double cycles_per_m, double loop_tau) {
  const WorkEstimate exact = ExactRun(spec, p, cycles_per_m, loop_tau);
  if (p.id() == ProfileId::kPhaseKickMinSpeed || p.id() == ProfileId::kUnlockedStart) return exact;
  const double duration = p.duration().value();
  double lo = p.Speed(Second(0.0)).value(), hi = lo;
  constexpr int kSteps = 400;
  for (int k = 0; k <= kSteps; ++k) {
    const double v = p.Speed(Second(duration * k / kSteps)).value();
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  const double span = std::log(std::max(hi, 1e-9) / std::max(lo, 1e-9));
  WorkEstimate model;
  model.runs = 1.0;
  model.samples = spec.adc.sample_rate.value() * duration;
  model.model = kSmallSignalGridPointWork * (1.0 + std::ceil(SmallSignalPllModel::kGridPerE * span));
  // SmallSignalPays weighs the model's samples and grid points against SIG's edges (half of the
  // encoder's and VCO's counted here) and the same samples: the grid points against SIG's edges.
  return model.model < 0.5 * exact.edges ? model : exact;
}

// One evaluation of a design (DesignCost, objective.cpp): every design profile, then (PC2) the
// hold at the lowest speed twice (the 3-state leakage at either sign) and the kick twice (the
// knee's threshold at either end); on the small-signal model where `search` and it pays.
WorkEstimate Evaluation(const Spec& spec, bool pc2, bool search) {
  const std::vector<Profile> profiles = DesignProfiles(spec, ComputeFrequencyWindow(spec));
  const double cycles_per_m = EncoderModel::FromSpec(spec, 1).SigCyclesPerMetre();
  const double tau = LoopTau(spec);
  WorkEstimate total;
  for (const Profile& p : profiles) {
    const WorkEstimate run = search ? SearchRun(spec, p, cycles_per_m, tau) : ExactRun(spec, p, cycles_per_m, tau);
    total = total + run;
    const bool hold = p.id() == ProfileId::kHoldMinSpeed, kick = p.id() == ProfileId::kPhaseKickMinSpeed;
    if ((hold && pc2) || kick) total = total + run + run;
  }
  return total;
}

WorkEstimate Times(WorkEstimate w, double n) {
  w.runs *= n;
  w.edges *= n;
  w.samples *= n;
  w.model *= n;
  return w;
}

}  // namespace

double WorkEstimate::Seconds(int threads) const {
  return (runs * kSecondsPerRun + (edges + model + kSampleEvents * samples) / kEventsPerSecond) / std::max(threads, 1);
}

WorkEstimate EstimateRuns(const Spec& spec, const std::vector<Profile>& profiles) {
  const double cycles_per_m = EncoderModel::FromSpec(spec, 1).SigCyclesPerMetre();
  const double tau = LoopTau(spec);
  WorkEstimate w;
  for (const Profile& p : profiles) w = w + ExactRun(spec, p, cycles_per_m, tau);
  return w;
}

WorkEstimate operator+(WorkEstimate a, const WorkEstimate& b) {
  a.runs += b.runs;
  a.edges += b.edges;
  a.samples += b.samples;
  a.model += b.model;
  return a;
}

WorkEstimate EstimateDesignWork(const Spec& spec, const DesignOptions& options) {
  // Every front end the designer tries is searched on its own SIG (FrontEndsOf), each of its
  // topologies in full: the global stage (on the small-signal model where it pays, the default),
  // then BOBYQA and the E-series screen exactly. A topology cut short (topology_search.hpp's
  // kSmallSignalHopeless) is counted in full; a global stage that falls back to the exact search
  // (kSmallSignalGlobalBound) is not: such a spec runs up to the global stage's evaluations ×
  // (the exact evaluation's work − the model's) longer. The winner is validated once, counted
  // here at the busiest front end's edge rate.
  WorkEstimate total;
  Spec busiest = spec;
  const bool small = options.search_fidelity == RunFidelity::kSmallSignal;
  for (FrontEnd f : FrontEndsOf(spec)) {
    Spec s = spec;
    s.pll.front_end = f;
    for (Topology t : SelectTopologies(s)) {
      const bool pc2 = ComparatorOf(t) == PhaseComparator::kPc2;
      total = total + Times(Evaluation(s, pc2, small), options.global_evaluations) +
              Times(Evaluation(s, pc2, false), kLocalEvaluations + kScreenEvaluations);
    }
    if (Multiplier(f) > Multiplier(busiest.pll.front_end)) busiest = s;
  }
  if (options.validate) {
    total = total + Times(Evaluation(busiest, true, false), kValidationEquivalents + kDiscPoints +
                                                                MonteCarloEquivalents(options.monte_carlo_builds));
  }
  return total;
}

WorkEstimate EstimateVerifyWork(const Spec& spec, int builds) {
  return Times(Evaluation(spec, true, false), 1.0 + kValidationEquivalents + kDiscPoints + MonteCarloEquivalents(builds));
}

WorkEstimate EstimateBaselineWork(const Spec& spec, const std::vector<Profile>& profiles,
                                  const std::vector<int>& holes) {
  WorkEstimate total;
  for (int n : holes) {
    Spec s = spec;
    s.encoder.holes = n;
    WorkEstimate w = EstimateRuns(s, profiles);
    w.edges *= 0.5;  // the encoder's own edges only: no VCO
    w.samples = 0.0;
    total = total + w;
  }
  return total;
}

void CheckWorkBudget(const Spec& spec, const WorkEstimate& work, int threads, const std::string& source,
                     const std::string& command) {
  const double seconds = work.Seconds(threads);
  if (seconds <= kWorkBudgetS) return;
  const double excess = seconds / kWorkBudgetS;
  const std::string figure = fmt::format("{} would simulate about {:.2g} events, ~{:.0f} s on {} cores", command,
                                         work.Events(), seconds, threads);
  const std::string bound = fmt::format("at most ~{:.0f} s of simulation on {} cores", kWorkBudgetS, threads);
  if (work.samples >= work.edges) {
    const double fs = spec.adc.sample_rate.value();
    throw InputError(source, {{"adc.sample_rate_hz", figure + "; the ADC's samples are most of it",
                               fmt::format("{:g}", fs),
                               fmt::format("{} (about {:.3g} Hz or less here)", bound, fs / excess)}});
  }
  throw InputError(source, {{"encoder.holes", figure + "; the encoder's edges are most of it (holes x turns x "
                                                    "speed, over the profiles' durations)",
                             fmt::format("{}", spec.encoder.holes),
                             fmt::format("{} (fewer holes or turns per wheel turn, or shorter profiles)", bound)}});
}

void AddWorkBudgetWarning(CheckReport& report) {
  if (!report.verdict.feasible) return;
  try {
    CheckWorkBudget(report.spec, EstimateDesignWork(report.spec, DesignOptions{}), DesignOptions{}.threads,
                    report.source, "design");
  } catch (const InputError& e) {
    const InputProblem& p = e.problems().front();
    report.verdict.Add(Severity::kWarning, "work-budget",
                       fmt::format("{} ({}: {}; {}): design would refuse it", p.message, p.path, p.got, p.allowed),
                       p.path);
  }
}

}  // namespace tachopll
