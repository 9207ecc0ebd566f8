#include "sim/pll_simulator.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "sim/metrics.hpp"
#include "sim/scenario.hpp"
#include "sim/sim_test_support.hpp"

namespace tachopll {
namespace {

// The dense-stretch tests' run: a 40 Hz square wave on the known-answer circuit read at 4 kHz
// (instants k/4000 s), from a locked start 1 s before t = 0 to 1.5 s.
struct DenseRun {
  PllCircuit c;
  std::vector<EncoderEdge> edges = test::SquareWave(40.0, 0.5, -40, 80);
  PllRunOptions o;
  explicit DenseRun(PhaseComparator pc)
      : c(pc == PhaseComparator::kPc2 ? test::KnownAnswerPc2Circuit() : test::KnownAnswerCircuit()) {
    c.adc.sample_rate = Hertz(4000.0);
    o.t_begin = Second(-1.0);
    o.t_end = Second(1.5);
    o.initial_frequency_hz = 40.0;
  }
  PllRunResult Run() const { return PllSimulator(c).Run(edges, o); }
};

// Issue #4's step: 0.2 → 1.2 m/s at t = 1 s through the motor response, Pioneer wheel, 38 holes.
ScenarioResult KnownAnswerStep(double motor_fn_hz) {
  Spec s = test::PaperPioneerSpec();  // the paper's disc: no hole errors
  s.adc.sample_rate = Hertz(20000);
  s.motor.natural_frequency = Hertz(motor_fn_hz);
  s.motor.damping_ratio = 0.7;
  const Profile p = Profile::Step(MetresPerSecond(0.2), MetresPerSecond(1.2), Second(1.0), Second(5.0));
  const PllCircuit c = test::KnownAnswerCircuit(20000);
  return RunScenario(Experiment(s, {p}, 1), 0, c, ScenarioOptions{});
}

}  // namespace

TEST_CASE("Known answer (ngspice): with a 2 Hz motor the PC1 loop loses lock at ~1.22 s") {
  // ngspice, converged step: the XOR phase passes its limit at ≈ 1.22 s and the reading sticks
  // near 0.72 m/s (the XOR averages VDD/2 once the frequencies differ).
  const ScenarioResult r = KnownAnswerStep(2.0);
  CHECK_FALSE(r.pll.locked());
  CHECK(r.pll.first_phase_limit_s == Approx(1.22).margin(0.01));
  const std::vector<double> v = test::MovingAverage(Speeds(r.pll), 2000);  // 0.1 s average
  for (double t : {2.5, 3.5, 4.5}) {
    INFO(t);
    CHECK(v[static_cast<size_t>(t * 20000)] == Approx(0.72).margin(0.05));
  }
}

TEST_CASE("Known answer (ngspice): with a 1 Hz motor it holds lock and settles to 2 % in ~0.93 s") {
  const ScenarioResult r = KnownAnswerStep(1.0);
  CHECK(r.pll.locked());
  CHECK(r.pll.cycle_slips == 0);
  // Settling of the cycle-averaged reading (one ripple period at 1.2 m/s: 2·f_e = 157 Hz).
  const int width = static_cast<int>(std::round(20000 / (2 * 1.2 * 38 / (kPi * 0.185))));
  const std::vector<double> avg = test::MovingAverage(Speeds(r.pll), width);
  std::vector<double> t;
  for (const PllSample& s : r.pll.samples) t.push_back(s.t);
  CHECK(SettlingTime(t, avg, 1.0, 1.2, 0.02) == Approx(0.93).margin(0.02));
}

TEST_CASE("Locked at a constant frequency, VCO_IN sits where the VCO runs at the input") {
  for (PhaseComparator pc : {PhaseComparator::kPc1, PhaseComparator::kPc2}) {
    const PllCircuit c = pc == PhaseComparator::kPc2 ? test::KnownAnswerPc2Circuit() : test::KnownAnswerCircuit();
    const double f = 40.0;
    const std::vector<EncoderEdge> edges = test::SquareWave(f, 0.5, -400, 400);
    PllRunOptions o;
    o.t_begin = Second(-9.0);
    o.t_end = Second(5.0);
    o.initial_frequency_hz = 35.0;  // starts off-frequency: must pull in
    const PllRunResult r = PllSimulator(c).Run(edges, o);
    INFO(static_cast<int>(pc));
    REQUIRE(r.status == SimulationStatus::kReachedEnd);
    CHECK(r.locked());
    // Edge conservation: every encoder edge in [t_begin, t_end] is seen exactly once.
    long expected = 0;
    for (const EncoderEdge& e : edges) expected += e.t >= -9.0 && e.t <= 5.0;
    CHECK(r.encoder_edges == expected);
    // PC2 locks at zero phase: VCO_IN exactly at f⁻¹(40 Hz); PC1 ripples around it (2f at RC).
    const double v_lock = (f - 4.904) / 16.346;
    double mean = 0;
    for (const PllSample& s : r.samples) mean += s.vco_in;
    mean /= static_cast<double>(r.samples.size());
    CHECK(mean == Approx(v_lock).margin(pc == PhaseComparator::kPc2 ? 1e-6 : 0.02));
  }
}

TEST_CASE("A run sampled sparsely before its dense stretch reads as the dense run at every instant it keeps") {
  // 1 kHz ADC, 4x dense: instants k/4000 s. Before the dense stretch (from 0.75 s, instant 3000, a
  // multiple of 4) only every 4th instant, the ADC's; from it on, every instant.
  for (PhaseComparator pc : {PhaseComparator::kPc1, PhaseComparator::kPc2}) {
    DenseRun run(pc);
    PllRunOptions& o = run.o;
    const PllRunResult dense = run.Run();
    o.sparse_stride = 4;
    o.dense_from_s = 0.7499;  // rounds up to the next multiple of 4: instant 3000
    const PllRunResult sparse = run.Run();
    INFO(static_cast<int>(pc));
    REQUIRE(dense.samples.size() == 6001);
    CHECK(sparse.dense_begin_instant == 3000);
    CHECK(sparse.dense_begin == 750);
    REQUIRE(sparse.samples.size() == 750 + 3001);
    for (size_t k = 0; k < sparse.samples.size(); ++k) {
      const size_t instant = k < 750 ? 4 * k : 3000 + (k - 750);
      INFO(k);
      REQUIRE(sparse.samples[k].t == dense.samples[instant].t);
      // The same trajectory: the VCO edges it solves for differ only by the solver's tolerance.
      CHECK(sparse.samples[k].vco_in == Approx(dense.samples[instant].vco_in).margin(1e-9));
    }
    CHECK(sparse.events < dense.events);
    CHECK(sparse.vco_edges == dense.vco_edges);
    // A dense stretch from 0 is the dense run; one past the end (or NaN) leaves the ADC's instants.
    o.dense_from_s = 0.0;
    const PllRunResult from_zero = run.Run();
    CHECK(from_zero.samples.size() == dense.samples.size());
    CHECK(from_zero.dense_begin == 0);
    for (double beyond : {10.0, std::nan("")}) {
      o.dense_from_s = beyond;
      const PllRunResult none = run.Run();
      CHECK(none.samples.size() == 1501);  // instants 0, 4, …, 6000
      CHECK(none.dense_begin == none.samples.size());
    }
    // Stopped by the bound on work before the dense stretch: no sample is marked dense.
    o.dense_from_s = 0.7499;
    o.max_events = 500;
    const PllRunResult stopped = run.Run();
    REQUIRE(stopped.status == SimulationStatus::kFailed);
    CHECK(stopped.dense_begin == stopped.samples.size());
  }
}

TEST_CASE("A dense stretch that ends before the run's end reads the ADC's instants again after it") {
  // 1 kHz ADC, 4x dense: instants k/4000 s. Dense over [0.75 s, 1.0 s): instants 3000 … 3999 (1.0 s
  // is instant 4000, a multiple of 4); before and from 4000 on every 4th: 750 + 1000 + 501 samples.
  for (PhaseComparator pc : {PhaseComparator::kPc1, PhaseComparator::kPc2}) {
    DenseRun run(pc);
    PllRunOptions& o = run.o;
    const PllRunResult dense = run.Run();
    o.sparse_stride = 4;
    o.dense_from_s = 0.7499;
    o.dense_until_s = 0.9999;  // rounds up to instant 4000
    const PllRunResult cut = run.Run();
    INFO(static_cast<int>(pc));
    CHECK(cut.dense_begin == 750);
    CHECK(cut.dense_end == 1750);
    REQUIRE(cut.samples.size() == 750 + 1000 + 501);
    for (size_t k = 0; k < cut.samples.size(); ++k) {
      const size_t instant = k < 750 ? 4 * k : k < 1750 ? 3000 + (k - 750) : 4000 + 4 * (k - 1750);
      INFO(k);
      REQUIRE(cut.samples[k].t == dense.samples[instant].t);
      CHECK(cut.samples[k].vco_in == Approx(dense.samples[instant].vco_in).margin(1e-9));
    }
    // An empty stretch (its end at or before its start) ends where it begins: the ADC's instants alone.
    for (double until : {0.5, 0.7499}) {
      o.dense_until_s = until;
      const PllRunResult empty = run.Run();
      CHECK(empty.samples.size() == 1501);
      CHECK(empty.dense_begin == 750);
      CHECK(empty.dense_end == 750);
    }
    // Without an end the stretch runs to the last sample, as before.
    o.dense_until_s = std::numeric_limits<double>::infinity();
    const PllRunResult open = run.Run();
    CHECK(open.samples.size() == 750 + 3001);
    CHECK(open.dense_end == std::numeric_limits<size_t>::max());
  }
}

TEST_CASE("PC2 reads only SIG's rising edges: the duty changes no sample, from an unlocked start too") {
  // PC2 is edge-triggered (pll_simulator.hpp): SIG's falling edges are counted but change nothing,
  // so a 20 % and an 80 % duty give the same run. From VCO_IN at VDD the loop first pumps down,
  // where the simulator keeps the falling edges as candidates (pll_simulator.cpp); locked, it
  // passes over them. Both must agree to the phase solver's precision.
  const PllCircuit c = test::KnownAnswerPc2Circuit();
  const auto run = [&](double duty, bool unlocked) {
    const std::vector<EncoderEdge> edges = test::SquareWave(40.0, duty, -400, 400);
    PllRunOptions o;
    // t_begin between a rise and the next fall at either duty: both runs see the same edges.
    o.t_begin = Second(unlocked ? -0.0249 : -1.0);
    o.t_end = Second(4.0);
    o.initial_frequency_hz = 40.0;
    if (unlocked) o.unlocked_vco_in = c.vdd.value();
    return PllSimulator(c).Run(edges, o);
  };
  for (bool unlocked : {false, true}) {
    INFO((unlocked ? "unlocked start" : "locked start"));
    const PllRunResult a = run(0.2, unlocked), b = run(0.8, unlocked);
    REQUIRE(a.status == SimulationStatus::kReachedEnd);
    REQUIRE(a.samples.size() == b.samples.size());
    CHECK(a.events == b.events);
    CHECK(a.vco_edges == b.vco_edges);
    CHECK(a.cycle_slips == b.cycle_slips);
    double worst = 0.0;
    for (size_t i = 0; i < a.samples.size(); ++i) worst = std::max(worst, std::abs(a.samples[i].vco_in - b.samples[i].vco_in));
    CHECK(worst < 1e-9);
    // The unlocked start really starts away from lock (f⁻¹(40 Hz) = 2.147 V) and pulls in: the
    // means over the first 20 ms and the last second (a sample on a SIG rise catches PC2's pulse,
    // R4 above C2, so single samples are not the level).
    const double v_lock = (40.0 - 4.904) / 16.346;
    const auto mean = [&](size_t from, size_t to) {
      double sum = 0.0;
      for (size_t i = from; i < to; ++i) sum += a.samples[i].vco_in;
      return sum / static_cast<double>(to - from);
    };
    if (unlocked) CHECK(mean(0, 20) > v_lock + 0.5);
    CHECK(mean(a.samples.size() - 1000, a.samples.size()) == Approx(v_lock).margin(0.05));
  }
}

TEST_CASE("ADC codes are right up to 32 bits (64-bit codes, the LSB from 2^bits)") {
  // The PC2 loop locked at 40 Hz puts VCO_IN at (40 − 4.904)/16.346 = 2.147 V; the code of a
  // b-bit ADC on a 5 V reference is floor(2.147/5·2^b), and the reading (n + ½)·LSB, for every b.
  PllCircuit c = test::KnownAnswerPc2Circuit();
  const std::vector<EncoderEdge> edges = test::SquareWave(40.0, 0.5, -400, 400);
  PllRunOptions o;
  o.t_begin = Second(-9.0);
  o.t_end = Second(2.0);
  o.initial_frequency_hz = 40.0;
  const double v_lock = (40.0 - 4.904) / 16.346;
  for (int bits : {12, 24, 30, 31, 32}) {
    INFO(bits << " bits");
    c.adc.bits = bits;
    const PllRunResult r = PllSimulator(c).Run(edges, o);
    REQUIRE(!r.samples.empty());
    const PllSample& last = r.samples.back();
    const double lsb = 5.0 / std::ldexp(1.0, bits);
    CHECK(last.code == static_cast<std::int64_t>(std::floor(last.adc_in / lsb)));
    CHECK(static_cast<double>(last.code) * lsb == Approx(v_lock).margin(1e-5 + lsb));
    CHECK(last.code < (std::int64_t{1} << bits));
  }
}

TEST_CASE("Runs are deterministic") {
  const ScenarioResult a = KnownAnswerStep(1.0);
  const ScenarioResult b = KnownAnswerStep(1.0);
  REQUIRE(a.pll.samples.size() == b.pll.samples.size());
  for (size_t i = 0; i < a.pll.samples.size(); i += 997) CHECK(a.pll.samples[i].vco_in == b.pll.samples[i].vco_in);
  CHECK(a.pll.events == b.pll.events);
}

TEST_CASE("The bound on work stops a run with a reason") {
  PllCircuit c = test::KnownAnswerCircuit();
  std::vector<EncoderEdge> edges;
  for (int k = 0; k < 1000; ++k) edges.push_back({k / 40.0, k % 2 == 0});
  PllRunOptions o;
  o.t_begin = Second(-1);
  o.t_end = Second(10);
  o.initial_frequency_hz = 20;
  o.max_events = 100;
  const PllRunResult r = PllSimulator(c).Run(edges, o);
  CHECK(r.status == SimulationStatus::kFailed);
  CHECK_THAT(r.message, Catch::Contains("bound on work"));
}

}  // namespace tachopll
