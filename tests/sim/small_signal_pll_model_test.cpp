// The small-signal model (sim/small_signal_pll_model.hpp) against the exact simulator on the
// fast AMR's committed design, whose loop (f_u ≈ 300 Hz, bench/fidelity_bench section 1) runs
// well below SIG (1.6 … 15.9 kHz, its 1× front end): its
// locked state, its dynamics on the paper's profiles, a loop that cannot be stable, and the
// search that runs its global stage on it.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "design/design_file.hpp"
#include "design/designer.hpp"
#include "design/nlopt_minimizer.hpp"
#include "design/topology.hpp"
#include "design/topology_search.hpp"
#include "report/report_markdown.hpp"
#include "sim/experiment.hpp"
#include "sim/small_signal_pll_model.hpp"
#include "test_support.hpp"
#include "window/frequency_window.hpp"

using namespace tachopll;

namespace {

struct FastAmr {
  LoadedDesign loaded;
  FrequencyWindow w;
  Experiment ex;
  PllCircuit circuit;
  FastAmr()
      : loaded(LoadDesignFile(test::SourcePath("reports/fast-amr-500line/design.json"), ChipLibrary::Builtin())),
        w(ComputeFrequencyWindow(loaded.spec)),
        ex(loaded.spec, DesignProfiles(loaded.spec, w), 1),
        circuit(BuildCircuit(loaded.spec, loaded.design)) {}
  size_t Index(ProfileId id) const { return *ex.Find(id); }
};

double Mean(const std::vector<double>& x) { return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size()); }

}  // namespace

TEST_CASE("The small-signal model holds the locked reading of the exact simulator at the top speed") {
  // Locked at a constant SIG frequency the model sits at its equilibrium Ax + Bf + e = 0: V̄ the
  // VCO law's input for f, so the calibrated reading is the exact run's mean (which differs only
  // by the ripple and the disc's pattern, both averaging out) to within a fraction of an LSB.
  const FastAmr a;
  const size_t i = a.Index(ProfileId::kHoldMaxSpeed);
  const Experiment::Run exact = a.ex.RunProfile(a.circuit, i);
  const std::optional<Experiment::Run> small = a.ex.RunProfileSmallSignal(a.circuit, i);
  REQUIRE(small);
  REQUIRE(small->pll.samples.size() == exact.pll.samples.size());
  const std::vector<double> ss = Speeds(small->pll);
  // One LSB in m/s: the calibration's slope times VREF/2^bits.
  const double lsb = a.circuit.adc.vref.value() / std::ldexp(1.0, a.circuit.adc.bits);
  const double lsb_m_s = std::abs(a.circuit.calibration.Speed(2.0 * lsb) - a.circuit.calibration.Speed(lsb));
  CHECK(std::abs(Mean(ss) - Mean(Speeds(exact.pll))) < 0.5 * lsb_m_s);
  CHECK(std::abs(Mean(ss) - a.loaded.spec.motion.max_speed.value()) < 2 * a.loaded.spec.requirements.max_error.value());
  CHECK(small->score.cycle_slips == 0);
}

TEST_CASE("The small-signal model follows the exact simulator's reading through the square and the triangle") {
  // bench/fidelity_bench section 2 (on the design committed at stop 28): the RMSE within 10 %
  // (3.7 % and 5.7 %), the lags within 0.1 ms (1.48 ms on the square, 0.01-0.02 ms on the
  // triangle). This loop runs far below SIG, so the comparator's sampling delay hardly matters
  // here; the next test is the one that needs it.
  const FastAmr a;
  for (ProfileId id : {ProfileId::kSquare, ProfileId::kTriangle}) {
    const size_t i = a.Index(id);
    INFO(a.ex.at(i).profile.name());
    const ProfileScore exact = a.ex.RunAndScore(a.circuit, i);
    const std::optional<Experiment::Run> small = a.ex.RunProfileSmallSignal(a.circuit, i);
    REQUIRE(small);
    CHECK(small->score.metrics.rmse_m_s == Approx(exact.metrics.rmse_m_s).epsilon(0.1));
    CHECK(std::abs(small->score.metrics.lag_s - exact.metrics.lag_s) < 1e-4);  // 0.1 ms
    // The phase error of the square's transitions (the disc's peak included) within 30 %; the
    // triangle's is mostly the disc's hole pattern, which the model carries only as a spectrum.
    if (id == ProfileId::kSquare) CHECK(small->score.max_phase_error_cycles == Approx(exact.max_phase_error_cycles).epsilon(0.3));
    // It pays here: 20 s at up to 32 kHz of SIG against 20 000 samples.
    CHECK(a.ex.SmallSignalPays(a.circuit, i));
  }
}

TEST_CASE("A PC2 loop without R4 runs away on the small-signal model") {
  // R4 = 0: C2 integrates the pulses and the VCO integrates V, a double integrator with the
  // comparator's delay in the loop, which no gain makes stable. The run counts the most slips.
  // (Without the delay the double integrator would only be marginal and not run away: tried.)
  FastAmr a;
  a.circuit.filter.r4 = Ohm(0.0);
  const std::optional<Experiment::Run> small = a.ex.RunProfileSmallSignal(a.circuit, a.Index(ProfileId::kSquare));
  REQUIRE(small);
  CHECK(small->score.cycle_slips == 20);
  CHECK_FALSE(small->score.locked);
}

TEST_CASE("A kick's runs are read densely only around the kick, on both models, and the kick stays exact") {
  // The fast AMR: a 2 s hold at 1592 Hz, the kick at 0.5 s; max_lag_s 0.05, so the settle limit is
  // max(10 periods, 2 x 0.05 s) = 0.1 s and the dense stretch ends 2 x 0.1 s + the kick's quarter
  // period + two periods after the kick, about 0.70 s, instead of running to 2 s.
  const FastAmr a;
  const size_t i = a.Index(ProfileId::kPhaseKickMinSpeed);
  const PreparedProfile& q = a.ex.at(i);
  const double period = 1.0 / q.initial_frequency_hz;
  CHECK(q.dense_until_s == Approx(q.kick_s + 0.2 + 2.25 * period));
  CHECK(q.dense_from_s == Approx(q.kick_s - 4 * period));
  const Experiment::Run exact = a.ex.RunProfile(a.circuit, i);
  const std::optional<Experiment::Run> small = a.ex.RunProfileSmallSignal(a.circuit, i);
  REQUIRE(small);
  for (const Experiment::Run* r : {&exact, &*small}) {
    // The score's record is the ADC's instants; the dense runs end their stretch at dense_until_s.
    REQUIRE(r->pll.samples.size() == q.t.size());
    for (size_t j = 0; j < q.t.size(); ++j) REQUIRE(r->pll.samples[j].t == Approx(q.t[j]).margin(1e-12));
    const PllRunResult& k = r->kicked_dense;
    REQUIRE(k.dense_end < k.samples.size());
    // The first ADC instant at or after dense_until_s ends the stretch.
    const double ts = 1.0 / a.loaded.spec.adc.sample_rate.value();
    CHECK(k.samples[k.dense_end].t >= q.dense_until_s);
    CHECK(k.samples[k.dense_end].t - ts < q.dense_until_s);
    CHECK(k.samples[k.dense_end + 1].t - k.samples[k.dense_end].t == Approx(ts));
    CHECK(k.samples[k.dense_end - 1].t - k.samples[k.dense_end - 2].t == Approx(ts / q.dense));
    CHECK(k.samples.size() == r->plain_dense.samples.size());
    // Every ADC instant, and dense − 1 more in each ADC period of the stretch.
    CHECK(static_cast<double>(k.samples.size()) == q.t.size() + (q.dense - 1) * q.dense_instants);
  }
  // The response is read to the stretch's end less the kick's shift (its unkicked reference at
  // t + shift must lie in the stretch, which ends at the ADC instant on or after dense_until_s),
  // so the report's read time is that, to an ADC period.
  const double adc_period = 1.0 / a.loaded.spec.adc.sample_rate.value();
  CHECK(exact.score.ringing.read_s <= q.dense_until_s - q.kick_s - q.KickShiftS() + adc_period);
  CHECK(exact.score.ringing.read_s >= q.dense_until_s - q.kick_s - q.KickShiftS() - adc_period);
  CHECK(exact.score.ringing.read_s < q.t_end - q.kick_s);
  // The work the scheduler and the Monte Carlo count: two runs of the edges from the start, the
  // ADC's instants and the stretch's extra samples.
  const double start = a.ex.RunStartS(a.circuit, i);
  const auto first = std::lower_bound(q.edges.begin(), q.edges.end(), start,
                                      [](const EncoderEdge& e, double t) { return e.t < t; });
  const double edges = static_cast<double>(q.edges.end() - first);
  CHECK(ExpectedRunWork(q, start) ==
        Approx(2.0 * (edges + static_cast<double>(q.t.size()) + (q.dense - 1) * q.dense_instants)));
  // The model cut at dense_until_s reads what it reads run densely to the end, at every instant
  // both have (its step back to the ADC's stride is the same map as `dense` dense steps).
  PllCircuit dense = a.circuit;
  dense.adc.sample_rate = Hertz(a.circuit.adc.sample_rate.value() * q.dense);
  const SmallSignalPllModel model(dense, a.ex.sig_duty());
  PllRunOptions o;
  o.t_end = Second(q.t_end);
  o.initial_frequency_hz = q.initial_frequency_hz;
  o.sparse_stride = q.dense;
  o.dense_from_s = q.dense_from_s;
  o.dense_until_s = q.dense_until_s;
  const double cpm = EncoderModel::FromSpec(a.loaded.spec, 1).SigCyclesPerMetre();
  const SmallSignalRun cut = model.Run(q.motion, cpm, o, q.kick_s, q.kick_cycles, q.score_from_s, &q.disc_noise);
  o.dense_until_s = std::numeric_limits<double>::infinity();
  const SmallSignalRun whole = model.Run(q.motion, cpm, o, q.kick_s, q.kick_cycles, q.score_from_s, &q.disc_noise);
  REQUIRE(cut.pll.samples.size() < whole.pll.samples.size());
  size_t w = 0, shared = 0;
  for (const PllSample& s : cut.pll.samples) {
    while (w < whole.pll.samples.size() && whole.pll.samples[w].t < s.t - 1e-12) ++w;
    REQUIRE(w < whole.pll.samples.size());
    REQUIRE(whole.pll.samples[w].t == Approx(s.t).margin(1e-12));
    CHECK(s.vco_in == Approx(whole.pll.samples[w].vco_in).epsilon(1e-9));
    ++shared;
  }
  CHECK(shared == cut.pll.samples.size());
  CHECK(exact.kicked_dense.samples.size() == small->kicked_dense.samples.size());
  // The model's ringing is not the exact run's (bench/fidelity_bench section 2): the kick is
  // never scored on it, however cheap its run.
  CHECK_FALSE(a.ex.SmallSignalPays(a.circuit, i));
  CHECK_FALSE(a.ex.RunAndScore(a.circuit, i, RunFidelity::kSmallSignal).small_signal);
}

TEST_CASE("The small-signal model refuses an unlocked start") {
  const FastAmr a;
  const Experiment ex(a.loaded.spec, {NamedProfile(ProfileId::kUnlockedStart, a.loaded.spec, a.w)}, 1);
  CHECK_FALSE(ex.RunProfileSmallSignal(a.circuit, 0));
  CHECK_FALSE(ex.SmallSignalPays(a.circuit, 0));
}

TEST_CASE("The search with its global stage on the small-signal model designs the geared motor no worse") {
  // Measured (stop 28, bench/fidelity_bench section 3): cost 0.0013010 against the exact
  // search's 0.0013398, 1619 exact runs against 2311 (GN_DIRECT_L's 100 candidates scored mostly
  // on the small-signal model, BOBYQA and the E-series screen exactly). The check: no worse,
  // fewer exact runs, and no fallback.
  const Spec spec = LoadSpecFile(test::SourcePath("designs/geared-motor-12ppr.json"));
  DesignOptions exact, small;
  exact.validate = small.validate = false;
  exact.search_fidelity = RunFidelity::kExact;
  small.search_fidelity = RunFidelity::kSmallSignal;
  const DesignResult e = RunDesign(spec, "geared", ChipLibrary::Builtin(), exact);
  const DesignResult s = RunDesign(spec, "geared", ChipLibrary::Builtin(), small);
  REQUIRE(e.chosen.topology == s.chosen.topology);
  CHECK(s.chosen.cost <= e.chosen.cost * (1 + 1e-9));
  CHECK(s.chosen.fidelity.small_signal);
  CHECK_FALSE(s.chosen.fidelity.global_fallback);
  CHECK(s.chosen.fidelity.small_signal_runs > 0);
  CHECK(s.chosen.fidelity.exact_runs < e.chosen.fidelity.exact_runs);
}

TEST_CASE("A topology far behind the best so far is not searched past the global stage, and the winner is the same") {
  // The hobby kit's PC1 loops cost about 100x its PC2 design (reports/hobby-2wd-20slot: 0.31 and
  // 0.38 against 0.0031). On the exact search they take DIRECT-L's and BOBYQA's evaluations and a
  // 32-set E-series screen each; on the default search they stop after the global stage (the
  // paper's PC1 + RC, over 100x, after kHopelessProbe evaluations: none within 100x), are scored
  // on the set nearest the global optimum, and the chosen design is the exact search's, to the bit.
  const Spec spec = LoadSpecFile(test::SourcePath("designs/hobby-2wd-20slot.json"));
  DesignOptions exact, small;
  exact.validate = small.validate = false;
  exact.search_fidelity = RunFidelity::kExact;
  const DesignResult e = RunDesign(spec, "hobby", ChipLibrary::Builtin(), exact);
  const DesignResult s = RunDesign(spec, "hobby", ChipLibrary::Builtin(), small);
  REQUIRE(s.chosen.topology == Topology::kPc2LagLeadPost);
  CHECK(s.chosen.cost == e.chosen.cost);
  CHECK(s.chosen.snapped.SameParts(e.chosen.snapped, spec));
  CHECK_FALSE(s.chosen.fidelity.hopeless);
  REQUIRE(s.candidates.size() == e.candidates.size());
  int cut = 0;
  for (const Candidate& c : s.candidates) {
    // The candidates are listed best first, so the two searches may list the losers in another order.
    const auto same = std::find_if(e.candidates.begin(), e.candidates.end(),
                                   [&](const Candidate& x) { return x.topology == c.topology; });
    REQUIRE(same != e.candidates.end());
    if (ComparatorOf(c.topology) == PhaseComparator::kPc2) continue;
    ++cut;
    CHECK(c.fidelity.hopeless);
    CHECK(c.cost > kSmallSignalHopeless * s.chosen.cost);
    CHECK(c.summary.evaluations == 1);  // exact: the global optimum's alone
    CHECK(c.fidelity.exact_runs < same->fidelity.exact_runs);
    CHECK_THAT(c.summary.message, Catch::Contains("not searched past the global stage"));
    if (c.topology == Topology::kPc1Rc) {
      CHECK(c.summary.termination == TerminationType::kGaveUp);
      CHECK_THAT(c.summary.message, Catch::Contains(fmt::format("stopped early after {} evaluations", kHopelessProbe)));
    }
  }
  CHECK(cut == 2);
}

TEST_CASE("A front end far behind the one searched before it is not searched past the global stage") {
  // The Pioneer with 1772 holes (bench/design_bench's 4.9 kHz sweep point: f_emax 4878 Hz; its
  // cap on the motor's bandwidth, f_emin/5 = 122 Hz, leaves the Pioneer's 1 Hz). Its 2x front
  // end's best costs over 200x the 1x design's (0.76 against 0.0033 on the full search, stop 28);
  // it is left after its global stage.
  Spec spec = LoadSpecFile(test::SourcePath("designs/pioneer-2dx.json"));
  spec.encoder.holes = 1772;
  DesignOptions o;
  o.validate = false;
  const DesignResult r = RunDesign(spec, "sweep", ChipLibrary::Builtin(), o);
  REQUIRE(r.front_ends.size() == 2);
  const FrontEndOption& one = r.front_ends[0];
  const FrontEndOption& two = r.front_ends[1];
  REQUIRE(one.front_end == FrontEnd::k1x);
  CHECK(one.chosen);
  CHECK_FALSE(one.cut_short);
  CHECK(two.cut_short);
  CHECK(two.cost > kSmallSignalHopeless * one.cost);
  const std::string md = ReportMarkdown(r);
  CHECK_THAT(md, Catch::Contains("(global stage only)") &&
                     Catch::Contains("The 2x front end was not searched past the optimiser's global stage"));
}

TEST_CASE("The disc's phase noise: a sinusoidal hole error's variance lands in its band, its reference edge's offset is kept") {
  // Rising edge k at t_k = (k + a·sin(2πν₀k))/f on a constant speed: d_k = k − θ(t_k) =
  // −a·sin(2πν₀k), variance a²/2 (Parseval), all of it at ν₀ = 1/16 (a pattern of 16 holes).
  const Spec spec = LoadSpecFile(test::SourcePath("designs/fast-amr-500line.json"));
  const Profile hold = Profile::Step(MetresPerSecond(1.0), MetresPerSecond(1.0), Second(0.5), Second(1.0));
  const MotorTrajectory motion =
      MotorTrajectory::Simulate(spec.motor, hold, Second(-0.1), Second(1.0), Second(1e-3));
  const double cpm = 1000.0, f = motion.Speed(Second(0.0)).value() * cpm, a = 0.02, nu0 = 1.0 / 16.0;
  const double theta0 = motion.Position(Second(0.0)).value() * cpm;
  std::vector<EncoderEdge> edges;
  for (int k = 0; k < 600; ++k) {
    const double t = (k - theta0 + a * std::sin(2 * 3.14159265358979323846 * nu0 * k)) / f;
    edges.push_back({t, true});
    edges.push_back({t + 0.5 / f, false});
  }
  const DiscPhaseNoise n = DiscPhaseNoise::FromEdges(edges, motion, cpm, 0.0, 0.0);
  REQUIRE_FALSE(n.empty());
  // Counted from rising edge k (edges[2k]), the reference is that edge and the window starts
  // there: |d_k| = a·|sin(2πk/16)| over the RMS a/√2, 0 at a multiple of 8 and √2 four edges on.
  size_t k1 = 8;
  while (edges[2 * k1].t < 0.0) k1 += 8;
  CHECK(DiscPhaseNoise::FromEdges(edges, motion, cpm, 0.0, edges[2 * k1].t).reference_factor ==
        Approx(0.0).margin(0.05));  // the fitted line's residual there (0.036)
  CHECK(DiscPhaseNoise::FromEdges(edges, motion, cpm, 0.0, edges[2 * (k1 + 4)].t).reference_factor ==
        Approx(std::sqrt(2.0)).epsilon(0.02));
  double total = 0.0, at = 0.0;
  for (size_t b = 0; b < n.nu.size(); ++b) {
    total += n.power[b];
    if (std::abs(n.nu[b] - nu0) < 0.01) at += n.power[b];
  }
  CHECK(total == Approx(a * a / 2).epsilon(0.02));
  CHECK(at > 0.9 * total);
  CHECK(n.peak_factor == Approx(std::sqrt(2.0)).epsilon(0.02));  // a sine's peak over its RMS
  // A perfect disc carries none.
  std::vector<EncoderEdge> perfect;
  for (int k = 0; k < 600; ++k) perfect.push_back({(k - theta0) / f, true});
  CHECK(DiscPhaseNoise::FromEdges(perfect, motion, cpm, 0.0, 0.0).empty());
}
