#include "sim/averaged_pll_simulator.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "sim/pll_simulator.hpp"
#include "sim/sim_test_support.hpp"

namespace tachopll {
namespace {

// SIG for a frequency that ramps from f1 to f2 over [t_a, t_a + ramp] (ramp 0: a step), phase
// continuous: a rising edge where the phase crosses an integer, a falling one at integer + ½,
// over [t0, t1] (each crossing found by bisection of the monotone phase).
std::vector<EncoderEdge> SteppedEdges(double f1, double f2, double t_a, double t0, double t1, double ramp = 0.1) {
  const double rate = ramp > 0 ? (f2 - f1) / ramp : 0.0;
  const auto phase = [&](double t) {
    if (t <= t_a) return f1 * t;
    if (t <= t_a + ramp) return f1 * t + 0.5 * rate * (t - t_a) * (t - t_a);
    return f1 * (t_a + ramp) + 0.5 * (f2 - f1) * ramp + f2 * (t - t_a - ramp);
  };
  const auto time_of = [&](double p) {
    double lo = t0 - 1.0, hi = t1 + 1.0;
    for (int i = 0; i < 80; ++i) (phase(0.5 * (lo + hi)) < p ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
  };
  std::vector<EncoderEdge> out;
  for (long k = static_cast<long>(std::floor(phase(t0))) - 1;; ++k) {
    const double tr = time_of(static_cast<double>(k)), tf = time_of(k + 0.5);
    if (tr > t1) break;
    if (tr >= t0) out.push_back({tr, true});
    if (tf >= t0 && tf <= t1) out.push_back({tf, false});
  }
  return out;
}

// A linear VCO 1 kHz + 4 kHz/V on 5 V, a 16-bit ADC at 2 kHz, calibrated to read kHz.
PllCircuit FastSigCircuit(PhaseComparator pc) {
  PllCircuit c;
  c.vdd = Volt(5.0);
  c.vco = VcoCurve::Linear(1000.0, 4000.0, c.vdd);
  c.comparator = pc;
  c.filter.kind = LoopFilterKind::kLagLead;
  c.filter.r3 = Ohm(90e3);
  c.filter.r4 = Ohm(pc == PhaseComparator::kPc2 ? 2e3 : 3e3);
  c.filter.c2 = Farad(1e-6);
  c.filter.post = {PostFilterStage{Ohm(10e3), Farad(100e-9)}};
  c.adc = {16, Volt(5.0), Hertz(2000.0)};
  c.calibration.speed_m_s_per_v = 4.0;  // "m/s" here: kHz
  c.calibration.offset_v = -0.25;
  return c;
}

}  // namespace

TEST_CASE("The XOR's mean drive (hand calculation)") {
  // d = ½: D = 2ℓ up to ½, then 2 − 2ℓ.
  CHECK(XorMeanDrive(0.1, 0.5) == Approx(0.2));
  CHECK(XorMeanDrive(0.25, 0.5) == Approx(0.5));
  CHECK(XorMeanDrive(0.5, 0.5) == Approx(1.0));
  CHECK(XorMeanDrive(0.75, 0.5) == Approx(0.5));
  // d = 0.4, ℓ = 0.1: S = [0, 0.4), V = [0.1, 0.6), S ∩ V = 0.3: D = 0.4 + 0.5 − 0.6 = 0.3.
  CHECK(XorMeanDrive(0.1, 0.4) == Approx(0.3));
  // ℓ = 0.9: V = [0.9, 1.4) wraps onto [0, 0.4): S ∩ V = 0.4, D = 0.9 − 0.8 = 0.1.
  CHECK(XorMeanDrive(0.9, 0.4) == Approx(0.1));
}

TEST_CASE("The loop rate estimate (hand calculation)") {
  // PC2, lag-lead R3 90 kΩ, R4 10 kΩ, C2 1 µF, K_f 1 kHz/V on 5 V: I_p = 5/100k = 50 µA,
  // √(K_f·I_p/C2) = √(5·10⁴) = 224 rad/s < K_f·I_p·R4 = 500 rad/s: f_u = 500/2π = 79.6 Hz.
  PllCircuit c;
  c.vdd = Volt(5.0);
  c.vco = VcoCurve::Linear(0.0, 1000.0, c.vdd);
  c.comparator = PhaseComparator::kPc2;
  c.filter.kind = LoopFilterKind::kLagLead;
  c.filter.r3 = Ohm(90e3);
  c.filter.r4 = Ohm(10e3);
  c.filter.c2 = Farad(1e-6);
  CHECK(AveragedPllSimulator(c, 0.5).LoopRateHz(1000, 4000) == Approx(500 / (2 * kPi)));
  // PC1, RC 100 kΩ, 1 µF: K = 2·5·1000 = 10⁴ /s, τ = 0.1 s, √(K/τ) = 316 rad/s < K: 50.3 Hz.
  c.comparator = PhaseComparator::kPc1;
  c.filter.kind = LoopFilterKind::kRc;
  c.filter.r3 = Ohm(100e3);
  c.filter.r4 = Ohm(0.0);
  const AveragedPllSimulator pc1(c, 0.5);
  CHECK(pc1.LoopRateHz(1000, 4000) == Approx(std::sqrt(1e5) / (2 * kPi)));
  // Valid from 10 f_u = 503 Hz of SIG on; its step is 1/(40 f_u).
  CHECK(pc1.Validity(510, 4000).valid);
  CHECK_FALSE(pc1.Validity(490, 4000).valid);
  CHECK(pc1.Validity(510, 4000).step_s == Approx(1 / (40 * std::sqrt(1e5) / (2 * kPi))));
}

TEST_CASE("Where SIG is far above the loop the averaged model follows the exact one through a step") {
  // SIG ramps 8 → 12 kHz over 0.5 … 0.6 s (a motor's acceleration): ~110 SIG cycles per loop
  // period, so the mean comparator is the loop's input. The readings (kHz) must agree sample by sample through the transient, the
  // ripple the averaged model adds back included.
  for (PhaseComparator pc : {PhaseComparator::kPc2, PhaseComparator::kPc1}) {
    INFO((pc == PhaseComparator::kPc2 ? "PC2" : "PC1"));
    const PllCircuit c = FastSigCircuit(pc);
    const std::vector<EncoderEdge> edges = SteppedEdges(8000.0, 12000.0, 0.5, -0.5, 1.2);
    PllRunOptions o;
    o.t_begin = Second(-0.5);
    o.t_end = Second(1.2);
    o.initial_frequency_hz = 8000.0;
    const PllRunResult exact = PllSimulator(c).Run(edges, o);
    const AveragedPllSimulator model(c, 0.5);
    const AveragedValidity v = model.Validity(8000.0, 12000.0);
    REQUIRE(v.valid);
    const PllRunResult avg = model.Run(edges, o, v.step_s);
    REQUIRE(avg.status == SimulationStatus::kReachedEnd);
    REQUIRE(avg.samples.size() == exact.samples.size());
    CHECK(exact.locked());
    CHECK(avg.locked());
    double worst = 0.0, sum2 = 0.0, moved = 0.0;
    for (size_t k = 0; k < exact.samples.size(); ++k) {
      CHECK(avg.samples[k].t == exact.samples[k].t);
      const double d = avg.samples[k].speed - exact.samples[k].speed;
      worst = std::max(worst, std::abs(d));
      sum2 += d * d;
      moved = std::max(moved, std::abs(exact.samples[k].speed - 8.0));
    }
    // The ramp moves the reading by 4 kHz; the models part by < 0.1 % of it at any sample and by
    // < 0.025 % RMS (measured: worst 0.9 Hz PC2, 0.3 Hz PC1; R4 off by 1.5× parts them by 15 Hz,
    // the next test).
    CHECK(moved == Approx(4.0).margin(0.2));
    CHECK(worst < 0.004);
    CHECK(std::sqrt(sum2 / exact.samples.size()) < 0.001);
    // The averaged run costs no edge events.
    CHECK(avg.encoder_edges == 0);
    CHECK(avg.vco_edges == 0);
  }
}

TEST_CASE("A wrong loop gain is visible against the exact simulator (the agreement test can fail)") {
  const PllCircuit c = FastSigCircuit(PhaseComparator::kPc2);
  PllCircuit wrong = c;
  wrong.filter.r4 = Ohm(c.filter.r4.value() * 1.5);  // the averaged model sees another loop
  const std::vector<EncoderEdge> edges = SteppedEdges(8000.0, 12000.0, 0.5, -0.5, 1.2);
  PllRunOptions o;
  o.t_begin = Second(-0.5);
  o.t_end = Second(1.2);
  o.initial_frequency_hz = 8000.0;
  const PllRunResult exact = PllSimulator(c).Run(edges, o);
  const AveragedPllSimulator model(wrong, 0.5);
  const PllRunResult avg = model.Run(edges, o, model.Validity(8000.0, 12000.0).step_s);
  double worst = 0.0;
  for (size_t k = 0; k < exact.samples.size(); ++k) {
    worst = std::max(worst, std::abs(avg.samples[k].speed - exact.samples[k].speed));
  }
  CHECK(worst > 0.004);
}

TEST_CASE("A frequency the PFD cannot reach slips in the averaged model as in the exact one") {
  // 25 kHz is above the VCO's 21 kHz top: PC2 cannot follow and slips from the step on.
  const PllCircuit c = FastSigCircuit(PhaseComparator::kPc2);
  const std::vector<EncoderEdge> edges = SteppedEdges(8000.0, 25000.0, 0.2, -0.5, 0.6, 0.0);
  PllRunOptions o;
  o.t_begin = Second(-0.5);
  o.t_end = Second(0.6);
  o.initial_frequency_hz = 8000.0;
  const PllRunResult exact = PllSimulator(c).Run(edges, o);
  const AveragedPllSimulator model(c, 0.5);
  const PllRunResult avg = model.Run(edges, o, model.Validity(8000.0, 21000.0).step_s);
  CHECK_FALSE(exact.locked());
  CHECK_FALSE(avg.locked());
  CHECK(avg.first_slip_s == Approx(exact.first_slip_s).margin(0.01));
  // The count differs by ~13 % (2757 against 3175: out of lock the mean is not the waveform).
  CHECK(avg.cycle_slips == Approx(exact.cycle_slips).epsilon(0.2));
}

}  // namespace tachopll
