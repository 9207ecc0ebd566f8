// Simulator benchmark: edge events per second, simulated seconds per wall second, and the speed
// ratio against ngspice on the same circuit at equal accuracy (both within 5 mV of each other;
// ngspice at the 1e-5 s step where its answer has converged). Run by scripts/bench.
#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "design/designer.hpp"
#include "report/spice_netlist.hpp"
#include "sim/encoder.hpp"
#include "sim/experiment.hpp"
#include "sim/heap_tuning.hpp"
#include "sim/motor_response.hpp"
#include "sim/pll_simulator.hpp"
#include "spec/spec_json.hpp"
#include "window/frequency_window.hpp"

using namespace tachopll;
using Clock = std::chrono::steady_clock;

namespace {

struct Case {
  std::string name;
  PllCircuit circuit;
  std::vector<EncoderEdge> edges;
  PllRunOptions options;
};

PllCircuit KnownAnswerCircuit() {
  PllCircuit c;
  c.vdd = Volt(5.0);
  c.vco = VcoCurve::Linear(4.904, 16.346, c.vdd);
  c.comparator = PhaseComparator::kPc1;
  c.filter.kind = LoopFilterKind::kRc;
  c.filter.r3 = Ohm(100e3);
  c.filter.c2 = Farad(795.8e-9);
  c.adc = {12, Volt(5.0), Hertz(100)};
  c.calibration.speed_m_s_per_v = 0.25;
  c.calibration.offset_v = -0.3;
  return c;
}

Case PioneerStep(const std::string& source_dir) {
  Spec s = LoadSpecFile(source_dir + "/designs/pioneer-2dx.json");
  const Profile p = Profile::Step(MetresPerSecond(0.2), MetresPerSecond(1.2), Second(1.0), Second(5.0));
  const MotorTrajectory m = MotorTrajectory::Simulate(s.motor, p, Second(0), Second(5), Second(1e-3));
  const EncoderModel e = EncoderModel::FromSpec(s, 1);
  Case c{"Pioneer step 0.2->1.2 m/s, 38 holes (40-80 Hz encoder), PC1 + RC, 5 s", KnownAnswerCircuit(),
         e.Edges(m, Second(0), Second(5)), {}};
  c.options.t_begin = Second(0);
  c.options.t_end = Second(5);
  c.options.initial_frequency_hz = 0.2 * e.CyclesPerMetre();
  return c;
}

Case FastEncoder() {
  // 10 kHz encoder, PC2 + lag-lead, 2 s: many events per simulated second.
  PllCircuit c = KnownAnswerCircuit();
  c.vco = VcoCurve::Linear(0.0, 2500.0, c.vdd);
  c.comparator = PhaseComparator::kPc2;
  c.filter.kind = LoopFilterKind::kLagLead;
  c.filter.r3 = Ohm(10e3);
  c.filter.r4 = Ohm(2.2e3);
  c.filter.c2 = Farad(1e-6);
  Case k{"constant 10 kHz encoder, PC2 + lag-lead, 2 s", c, {}, {}};
  for (long i = 0; i < 20000; ++i) {
    k.edges.push_back({i * 1e-4, true});
    k.edges.push_back({i * 1e-4 + 0.5e-4, false});
  }
  k.options.t_begin = Second(0);
  k.options.t_end = Second(2);
  k.options.initial_frequency_hz = 1e4;
  return k;
}

double TimeRuns(const Case& c, int repeats, PllRunResult& last) {
  const PllSimulator sim(c.circuit);
  const auto t0 = Clock::now();
  for (int i = 0; i < repeats; ++i) last = sim.Run(c.edges, c.options);
  return std::chrono::duration<double>(Clock::now() - t0).count() / repeats;
}

}  // namespace

int main(int argc, char** argv) {
  KeepLargeBlocksInHeap();  // as the CLI runs (src/cli/main.cpp)
  const std::string source_dir = argc > 1 ? argv[1] : ".";
  std::vector<Case> cases{PioneerStep(source_dir), FastEncoder()};
  fmt::print("tachopll simulator benchmark (one core)\n\n");
  double pioneer_seconds = 0;
  for (const Case& c : cases) {
    PllRunResult r;
    TimeRuns(c, 3, r);  // warm up
    const int repeats = 200;
    const double wall = TimeRuns(c, repeats, r);
    const double simulated = (c.options.t_end - c.options.t_begin).value();
    fmt::print("{}\n  {} events ({} encoder edges, {} VCO edges) in {:.3f} ms\n", c.name, r.events,
               r.encoder_edges, r.vco_edges, wall * 1e3);
    fmt::print("  {:.2f} M events/s, {:.0f} simulated s per wall s\n\n", r.events / wall / 1e6,
               simulated / wall);
    if (pioneer_seconds == 0) pioneer_seconds = wall;
  }

  // The encoder's edges on a new disc (EncoderModel::SigEdges, as each exact Monte Carlo build and
  // the disc sweep draw them): the design profiles of the Pioneer with 6109 holes (design_bench's
  // 16.8 kHz sweep point, 20 s profiles), best of 5. Stop 31 closed the edge solve's bracket
  // (139 -> 37 ns an edge on a one-off driver with its own build flags, before and after).
  {
    LoadedSpec loaded = LoadSpec(source_dir + "/designs/pioneer-2dx.json");
    loaded.spec.encoder.holes = 6109;
    const Spec& spec = loaded.spec;
    const Experiment ex(spec, DesignProfiles(spec, ComputeFrequencyWindow(spec)), 42);
    double best = 1e9;
    size_t edges = 0;
    for (int r = 0; r < 5; ++r) {
      const auto t0 = Clock::now();
      edges = 0;
      for (size_t i = 0; i < ex.size(); ++i) {
        const PreparedProfile& q = ex.at(i);
        edges += EncoderModel::FromSpec(spec, 1000 + static_cast<std::uint64_t>(r))
                     .SigEdges(q.motion, Second(q.t_begin), q.motion.end())
                     .size();
      }
      best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    }
    fmt::print("Encoder edges on a new disc (the Pioneer at 6109 holes, 16.8 kHz: its design profiles)\n"
               "  {} edges in {:.1f} ms, {:.1f} ns an edge\n\n",
               edges, best * 1e3, 1e9 * best / static_cast<double>(edges));
  }

  // ngspice on the Pioneer case, same edges, at its converged step.
  const Case& c = cases.front();
  const auto dir = std::filesystem::temp_directory_path() / "tachopll_bench_ngspice";
  std::filesystem::create_directories(dir);
  SpiceRun run;
  run.title = "benchmark";
  run.edges = c.edges;
  run.t_begin = 0;
  run.t_end = 5;
  run.initial_vco_in = c.circuit.vco.InputFor(c.options.initial_frequency_hz);
  run.initial_theta = LockedStartTheta(c.circuit, run.edges, run.t_begin, c.options.initial_frequency_hz);
  run.max_step = 1e-5;
  run.output_file = (dir / "out.txt").string();
  std::ofstream((dir / "bench.cir").string()) << SpiceNetlist(c.circuit, run);
  const std::string cmd = "cd " + dir.string() + " && ngspice -b bench.cir > bench.log 2>&1";
  const auto t0 = Clock::now();
  const int rc = std::system(cmd.c_str());
  const double ngspice_wall = std::chrono::duration<double>(Clock::now() - t0).count();
  if (rc != 0) {
    fmt::print("ngspice: not run (exit {}); install it with scripts/setup\n", rc);
    return 0;
  }
  // Equal accuracy: the two traces agree within this many volts over the run.
  PllRunResult ours = PllSimulator(c.circuit).Run(c.edges, c.options);
  std::ifstream in(run.output_file);
  std::vector<double> t, v;
  // wrdata with wr_singlescale: time, then v(vin) and the other vectors of the netlist's wrdata
  // line (v(c2) v(out) v(theta) v(vup) v(vdn) v(sig)); only the first two columns are read, so
  // that a column added to the netlist does not shift them.
  for (std::string line; std::getline(in, line);) {
    std::istringstream row(line);
    double a, b;
    if (row >> a >> b) {
      t.push_back(a);
      v.push_back(b);
    }
  }
  if (t.size() < 2) {
    fmt::print("ngspice: no trace in {} (see bench.log there)\n", run.output_file);
    return 1;
  }
  double worst = 0;
  size_t j = 1;
  for (const PllSample& s : ours.samples) {
    while (j + 1 < t.size() && t[j] < s.t) ++j;
    const double vi = v[j - 1] + (v[j] - v[j - 1]) * (s.t - t[j - 1]) / (t[j] - t[j - 1]);
    worst = std::max(worst, std::abs(vi - s.vco_in));
  }
  fmt::print("ngspice 39, same circuit and edges, max step 1e-5 s (converged): {:.2f} s wall\n",
             ngspice_wall);
  const bool agree = worst <= 5e-3;
  fmt::print("  agreement with tachopll: max |dV| {:.2f} mV over the 5 s run (equal accuracy, within 5 mV: {})\n",
             worst * 1e3, agree ? "yes" : "NO");
  if (!agree) {
    fmt::print("  no speed ratio: the two simulators do not agree\n");
    return 1;
  }
  fmt::print("  tachopll is {:.0f}x faster at equal accuracy (target >= 10000x)\n",
             ngspice_wall / pioneer_seconds);
  return 0;
}
