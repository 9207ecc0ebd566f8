#include "design/work_budget.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "design/topology.hpp"
#include "design/validation.hpp"
#include "sim/encoder.hpp"
#include "sim/experiment.hpp"
#include "spec/input_error.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {
namespace {

// The runs behind one evaluation of a design beyond the design profiles themselves: the hold with
// the leakage at both signs and the kick at both threshold ends (each kick runs twice).
constexpr double kCornerRunsPerEvaluation = 6.0;
// Snapped neighbourhood sets simulated per topology, the disc sweep's points, the validation's
// extra runs (checks, paper runs with their baselines, temperature corners) in design-profile
// equivalents.
constexpr double kSnapSets = 128.0;
constexpr double kDiscPoints = 9.0;
constexpr double kValidationEquivalents = 3.0;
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

}  // namespace

double WorkEstimate::Seconds(int threads) const {
  return (runs * kSecondsPerRun + Events() / kEventsPerSecond) / std::max(threads, 1);
}

WorkEstimate EstimateRuns(const Spec& spec, const std::vector<Profile>& profiles) {
  const double cycles_per_m = EncoderModel::FromSpec(spec, 1).SigCyclesPerMetre();
  // A run that starts locked starts as late as its circuit allows (WarmupPolicy::CircuitSeconds).
  // The circuit is not known yet: its loop is taken to settle in 1/(2π·f_vmax), as a loop that
  // follows the motion roughly must (an estimate, not a bound: a slower loop is capped at the
  // prepared warm-up, which the estimate then undercounts).
  const double loop_tau = 1.0 / (2 * kPi * std::max(ComputeFrequencyWindow(spec).f_vmax.value(), 1e-9));
  WorkEstimate w;
  for (const Profile& p : profiles) {
    const double duration = p.duration().value();
    double mean = 0.0;
    constexpr int kSteps = 400;
    for (int k = 0; k < kSteps; ++k) mean += p.Speed(Second(duration * (k + 0.5) / kSteps)).value() / kSteps;
    const double v0 = p.Speed(Second(0.0)).value();
    const WarmupPolicy policy;
    const double f0 = v0 * cycles_per_m;
    // The unlocked start keeps its whole warm-up (Experiment::RunStartS).
    const double warmup = p.id() == ProfileId::kUnlockedStart
                              ? policy.Seconds(f0)
                              : std::min(policy.Seconds(f0), std::max(policy.periods / std::max(f0, 1e-3),
                                                                      WarmupPolicy::kTimeConstants * loop_tau));
    // Two edges per cycle from the encoder and two from the VCO.
    w.edges += 4.0 * cycles_per_m * (mean * duration + v0 * warmup);
    w.samples += spec.adc.sample_rate.value() * duration;
    w.runs += 1.0;
  }
  return w;
}

namespace {

// `evaluations` evaluations of a design on the design profiles (with their corner runs).
WorkEstimate Evaluations(const Spec& spec, double evaluations) {
  const std::vector<Profile> profiles = DesignProfiles(spec, ComputeFrequencyWindow(spec));
  const WorkEstimate one = EstimateRuns(spec, profiles);
  // One evaluation: every design profile, plus the corner runs (each about one profile's work).
  const double factor = evaluations * (1.0 + kCornerRunsPerEvaluation / std::max<double>(profiles.size(), 1.0));
  WorkEstimate total;
  total.runs = one.runs * factor;
  total.edges = one.edges * factor;
  total.samples = one.samples * factor;
  return total;
}

}  // namespace

WorkEstimate operator+(WorkEstimate a, const WorkEstimate& b) {
  a.runs += b.runs;
  a.edges += b.edges;
  a.samples += b.samples;
  return a;
}

WorkEstimate EstimateDesignWork(const Spec& spec, const DesignOptions& options) {
  // Every front end the designer tries is searched on its own SIG (FrontEndsOf); the winner is
  // validated once, counted here at the busiest front end's edge rate.
  WorkEstimate total;
  Spec busiest = spec;
  for (FrontEnd f : FrontEndsOf(spec)) {
    Spec s = spec;
    s.pll.front_end = f;
    const double topologies = std::max<double>(SelectTopologies(s).size(), 1.0);
    total = total + Evaluations(s, topologies * (options.global_evaluations + options.local_evaluations + kSnapSets));
    if (Multiplier(f) > Multiplier(busiest.pll.front_end)) busiest = s;
  }
  if (options.validate) {
    total = total + Evaluations(busiest, kValidationEquivalents + kDiscPoints +
                                             MonteCarloEquivalents(options.monte_carlo_builds));
  }
  return total;
}

WorkEstimate EstimateVerifyWork(const Spec& spec, int builds) {
  return Evaluations(spec, 1.0 + kValidationEquivalents + kDiscPoints + MonteCarloEquivalents(builds));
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
