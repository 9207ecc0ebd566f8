// SlowestSettlingTimeS (sim/loop_settling.hpp) by hand, and the warm-up it sets
// (WarmupPolicy::CircuitSeconds): a run started that late scores as one started seconds earlier.
#include <catch2/catch.hpp>

#include <cmath>

#include "design/design_file.hpp"
#include "design/designer.hpp"
#include "sim/experiment.hpp"
#include "sim/loop_settling.hpp"
#include "sim_test_support.hpp"
#include "window/frequency_window.hpp"

using namespace tachopll;
using namespace tachopll::test;

TEST_CASE("an underdamped PC1 RC loop settles in 2·R3·C2 whatever its gain") {
  // KnownAnswerCircuit: K = (VDD/π)·2π·16.346 Hz/V = 163.46 /s, τ = R3·C2 = 0.07958 s.
  // τ·s² + s + K = 0: 1 − 4·τ·K = −51.0 < 0, so both roots decay at 1/(2τ): 1/σ = 2τ = 0.15916 s.
  const PllCircuit c = KnownAnswerCircuit();
  CHECK(SlowestSettlingTimeS(c, 50.0) == Approx(2 * 100e3 * 795.8e-9).epsilon(1e-12));
  CHECK(SlowestSettlingTimeS(c, 20.0) == Approx(0.15916).epsilon(1e-4));
}

TEST_CASE("an overdamped PC1 lag-lead loop settles at its slow root") {
  // R3 = R4 = 10 kΩ, C2 = 10 µF: τ1 = τ2 = 0.1 s, τ_sum = 0.2 s, K = 163.46 /s.
  // 0.2·s² + (1 + 16.346)·s + 163.46 = 0: disc = 17.346² − 4·0.2·163.46 = 170.11, √ = 13.043;
  // slow root σ = 2·163.46/(17.346 + 13.043) = 10.758 /s → 0.09296 s (the other at 75.97 /s).
  PllCircuit c = KnownAnswerCircuit();
  c.filter.kind = LoopFilterKind::kLagLead;
  c.filter.r3 = Ohm(10e3);
  c.filter.r4 = Ohm(10e3);
  c.filter.c2 = Farad(10e-6);
  CHECK(SlowestSettlingTimeS(c, 50.0) == Approx(0.09296).epsilon(1e-3));
}

TEST_CASE("a PC2 lag-lead loop settles at K_i·K_v·R4/2 with the smaller pump current") {
  // KnownAnswerPc2Circuit at 50 Hz: V = (50 − 4.904)/16.346 = 2.7588 V, the smaller of V and
  // VDD − V is 2.2412 V, R = 68 k + 27 k = 95 kΩ: K = K_i·K_v = 2.2412·16.346/95000 = 3.856e-4;
  // C2·s² + K·R4·C2·s + K = 0 is underdamped (disc = 7.90e-10 − 4.16e-9 < 0), σ = K·R4/2:
  // 1/σ = 2·95000/(2.2412·16.346·27000) = 0.19208 s.
  const PllCircuit c = KnownAnswerPc2Circuit();
  CHECK(SlowestSettlingTimeS(c, 50.0) == Approx(0.19208).epsilon(1e-4));
  // Lower on the law V falls: the pump-down current V/R is the smaller one, and the loop slower.
  CHECK(SlowestSettlingTimeS(c, 20.0) > SlowestSettlingTimeS(c, 50.0));
}

TEST_CASE("an overdamped PC2 loop settles at the slow root of the larger pump current") {
  // Linear VCO 16.346 Hz/V from 4.904 Hz on 5 V; R3 = 1 kΩ, R4 = 100 kΩ, C2 = 10 µF (τ2 = 1 s).
  // At 20 Hz V = 0.92453 V: down (V) and up (VDD − V = 4.07547 V) currents per rad over
  // 2π·101 kΩ, K = drive·16.346/101000: 1.4962e-4 and 6.5957e-4 /s.
  // C2·s² + K·R4·C2·s + K = 0, b = K·1 s: down  b = 1.4962e-4, disc = b² − 4e-5·b = −5.76e-9 < 0:
  // 1/σ = 2a/b = 2e-5/1.4962e-4 = 0.13367 s; up b = 6.5957e-4: disc = 4.350e-7 − 2.638e-8 > 0,
  // slow root 2k/(b + √disc) = 1.31914e-3/(6.5957e-4 + 6.3952e-4) = 1.0155 /s: 0.98477 s, the
  // slower (the smaller current alone would say 0.134 s).
  PllCircuit c = KnownAnswerPc2Circuit();
  c.filter.r3 = Ohm(1e3);
  c.filter.r4 = Ohm(100e3);
  c.filter.c2 = Farad(10e-6);
  CHECK(SlowestSettlingTimeS(c, 20.0) == Approx(0.98477).epsilon(1e-3));
}

TEST_CASE("the post-filter sections add their time constants to the loop's") {
  // A cascade's slowest tail is bounded by the sum, also for a double pole (sections of equal τ).
  PllCircuit c = KnownAnswerCircuit();
  c.filter.post.push_back({Ohm(1e6), Farad(1e-6)});  // 1 s
  c.filter.post.push_back({Ohm(1e6), Farad(1e-6)});  // 1 s again
  CHECK(SlowestSettlingTimeS(c, 50.0) == Approx(2 * 100e3 * 795.8e-9 + 2.0));
}

TEST_CASE("a loop without damping or gain has no settling bound") {
  PllCircuit rc = KnownAnswerPc2Circuit();
  rc.filter.kind = LoopFilterKind::kRc;  // PC2 into C2 through R3 alone: no zero, no damping
  CHECK(std::isinf(SlowestSettlingTimeS(rc, 50.0)));
  // Beyond the VCO's reach VCO_IN sits at VDD, where PC2 has no current left to pump up.
  CHECK(std::isinf(SlowestSettlingTimeS(KnownAnswerPc2Circuit(), 1e6)));
  // No bound: the run keeps the experiment's whole warm-up.
  CHECK(std::isinf(WarmupPolicy{}.CircuitSeconds(rc, 50.0)));
}

namespace {

// Every profile of a committed design's experiment, prepared over a 4 s warm-up: the score of the
// run from the circuit's own warm-up (Experiment::RunProfile) against the run from −4 s.
void CheckWarmupOnDesign(const std::string& name, double& shortest_fraction) {
  const LoadedDesign loaded = LoadDesignFile(SourcePath("reports/" + name + "/design.json"), ChipLibrary::Builtin());
  const FrequencyWindow w = ComputeFrequencyWindow(loaded.spec);
  const Experiment ex(loaded.spec, DesignProfiles(loaded.spec, w), 1, WarmupPolicy{30.0, 4.0, 10.0});
  const PllCircuit circuit = BuildCircuit(loaded.spec, loaded.design);
  shortest_fraction = 1.0;
  for (size_t i = 0; i < ex.size(); ++i) {
    const PreparedProfile& q = ex.at(i);
    if (q.kick_s >= 0) continue;  // scored from its dense runs; the same start as the others
    INFO(name << " " << q.profile.name());
    const Experiment::Run run = ex.RunProfile(circuit, i);
    PllRunOptions o;
    o.t_begin = Second(q.t_begin);
    o.t_end = Second(q.t_end);
    o.initial_frequency_hz = q.initial_frequency_hz;
    o.max_events = 50'000'000;
    const ProfileScore full = ex.Score(PllSimulator(circuit).Run(q.edges, o), i);
    CHECK(run.score.metrics.rmse_m_s == Approx(full.metrics.rmse_m_s).epsilon(1e-6));
    CHECK(run.score.adc_in_max_v == Approx(full.adc_in_max_v).epsilon(1e-9));
    CHECK(run.score.locked == full.locked);
    shortest_fraction = std::min(shortest_fraction, static_cast<double>(run.pll.encoder_edges) / q.edges.size());
  }
}

}  // namespace

TEST_CASE("a kick's ringing from its sparse-then-dense runs is the one from fully dense runs") {
  // The fast AMR's design: the kick's runs are dense only from 4 input periods before the kick
  // (Experiment::RunProfile); the same runs dense throughout, read by the same KickRinging,
  // must give the same ringing (the index mapping of the dense stretch).
  const LoadedDesign loaded = LoadDesignFile(SourcePath("reports/fast-amr-500line/design.json"), ChipLibrary::Builtin());
  const FrequencyWindow w = ComputeFrequencyWindow(loaded.spec);
  const Experiment ex(loaded.spec, DesignProfiles(loaded.spec, w), 1);
  const PllCircuit circuit = BuildCircuit(loaded.spec, loaded.design);
  const size_t i = *ex.Find(ProfileId::kPhaseKickMinSpeed);
  const PreparedProfile& q = ex.at(i);
  REQUIRE(q.dense > 1);
  const Experiment::Run run = ex.RunProfile(circuit, i);
  CHECK(run.kicked_dense.dense_begin > 0);
  CHECK(run.kicked_dense.dense_begin_instant == run.plain_dense.dense_begin_instant);
  PllCircuit dense = circuit;
  dense.adc.sample_rate = Hertz(circuit.adc.sample_rate.value() * q.dense);
  PllRunOptions o;
  o.t_begin = Second(ex.RunStartS(circuit, i));
  o.t_end = Second(q.t_end);
  o.initial_frequency_hz = q.initial_frequency_hz;
  const PllRunResult kicked = PllSimulator(dense).Run(q.edges, o);
  const PllRunResult plain = PllSimulator(dense).Run(q.unkicked_edges, o);
  CHECK(kicked.samples.size() > run.kicked_dense.samples.size());
  const Ringing full = ex.KickRinging(kicked, plain, i);
  const Ringing& sparse = run.score.ringing;
  CHECK(sparse.peak_m_s == Approx(full.peak_m_s).epsilon(1e-6));
  CHECK(sparse.settle_s == Approx(full.settle_s).margin(1e-9));
  CHECK(sparse.damping == Approx(full.damping).epsilon(1e-6));
}

TEST_CASE("a run from the circuit's own warm-up scores as one from 4 s before t = 0") {
  // The hobby kit's loop is the slowest of the samples (PC2 settling 0.3-0.4 s: its warm-up is
  // the experiment's); the fast AMR's settles in milliseconds and starts far later on the same
  // edges. Starting the hobby kit 0.5 s before t = 0 instead moved its RMSEs by up to 2 %
  // (measured, stop 25), which these tolerances catch.
  double fraction = 1.0;
  CheckWarmupOnDesign("hobby-2wd-20slot", fraction);
  CheckWarmupOnDesign("fast-amr-500line", fraction);
  CHECK(fraction < 0.5);  // the fast AMR's shortest run simulated under half the prepared edges
}
