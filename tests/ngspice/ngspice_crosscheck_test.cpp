// Cross-check of the event-driven simulator against ngspice (an independent simulator) on the
// known-answer circuit of issue #4, with the same encoder edges.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "report/spice_netlist.hpp"
#include "sim/motor_response.hpp"
#include "sim/pll_simulator.hpp"
#include "sim/sim_test_support.hpp"
#include "test_support.hpp"

namespace tachopll {
namespace {

struct Trace {
  std::vector<double> t, vin, c2;
};

struct Pair {
  PllRunResult ours;
  Trace ngspice;
};

// The 0.2 → 1.2 m/s step at t = 1 s; both simulators start locked at t = −1 s.
Pair Run(double motor_fn_hz, const std::string& name) {
  Spec s = test::PaperPioneerSpec();  // the paper's disc: no hole errors
  s.motor.natural_frequency = Hertz(motor_fn_hz);
  const Profile p = Profile::Step(MetresPerSecond(0.2), MetresPerSecond(1.2), Second(1.0), Second(3.0));
  const double t_begin = -1.0, t_end = 3.0;
  const MotorTrajectory m = MotorTrajectory::Simulate(s.motor, p, Second(t_begin), Second(t_end), Second(1e-3));
  const EncoderModel e = EncoderModel::FromSpec(s, 1);
  const std::vector<EncoderEdge> edges = e.Edges(m, Second(t_begin), Second(t_end));
  const PllCircuit c = test::KnownAnswerCircuit(1000.0);
  PllRunOptions o;
  o.t_begin = Second(t_begin);
  o.t_end = Second(t_end);
  o.initial_frequency_hz = 0.2 * e.CyclesPerMetre();
  Pair out;
  out.ours = PllSimulator(c).Run(edges, o);

  const std::filesystem::path dir = test::ScratchPath("tachopll_ng_" + name);
  std::filesystem::create_directories(dir);
  SpiceRun run;
  run.title = name;
  run.edges = edges;
  run.t_begin = t_begin;
  run.t_end = t_end;
  run.initial_vco_in = c.vco.InputFor(o.initial_frequency_hz);
  run.initial_theta = LockedStartTheta(c, run.edges, run.t_begin, o.initial_frequency_hz);
  run.max_step = 1e-5;  // where ngspice's answer has converged (ngspice notes)
  run.output_file = (dir / "out.txt").string();
  std::ofstream((dir / "netlist.cir").string()) << SpiceNetlist(c, run);
  const std::string cmd = "cd " + dir.string() + " && ngspice -b netlist.cir > ngspice.log 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(run.output_file);
  // wrdata with one time column: time, v(vin), v(c2), v(out), v(theta), v(vup), v(vdn), v(sig).
  double t, vin, c2, adc, theta, up, dn, sig;
  while (in >> t >> vin >> c2 >> adc >> theta >> up >> dn >> sig) {
    out.ngspice.t.push_back(t + t_begin);
    out.ngspice.vin.push_back(vin);
    out.ngspice.c2.push_back(c2);
  }
  in.close();
  std::filesystem::remove_all(dir);
  REQUIRE(out.ngspice.t.size() > 1000);
  return out;
}

double At(const Trace& tr, double t) {
  const auto it = std::lower_bound(tr.t.begin(), tr.t.end(), t);
  const size_t j = std::clamp<size_t>(static_cast<size_t>(it - tr.t.begin()), 1, tr.t.size() - 1);
  const double w = (t - tr.t[j - 1]) / (tr.t[j] - tr.t[j - 1]);
  return tr.vin[j - 1] + w * (tr.vin[j] - tr.vin[j - 1]);
}

}  // namespace

TEST_CASE("ngspice agrees: 1 Hz motor, the loop holds lock and VCO_IN follows the same path") {
  const Pair p = Run(1.0, "hold");
  CHECK(p.ours.locked());
  double worst = 0;
  for (const PllSample& s : p.ours.samples) worst = std::max(worst, std::abs(At(p.ngspice, s.t) - s.vco_in));
  // Stated tolerance: 5 mV (0.1 % of VDD; ngspice's own edge timing at a 1e-5 s step is the
  // larger part of the difference). Measured here: about 1 mV.
  CHECK(worst < 5e-3);
  // ngspice settles to the same locked voltage: (1.2·65.382 − 4.904)/16.346 = 4.4998 V.
  CHECK(At(p.ngspice, 2.9) == Approx(4.50).margin(0.05));
}

TEST_CASE("ngspice agrees: 2 Hz motor, the loop loses lock and sticks near VDD/2") {
  const Pair p = Run(2.0, "lose");
  CHECK_FALSE(p.ours.locked());
  CHECK(p.ours.first_phase_limit_s == Approx(1.22).margin(0.01));
  double worst = 0;
  for (const PllSample& s : p.ours.samples) {
    if (s.t < 1.2) worst = std::max(worst, std::abs(At(p.ngspice, s.t) - s.vco_in));
  }
  CHECK(worst < 5e-3);
  // Both out of lock: averaged over 0.5 s, VCO_IN near 2.5 V (reading ≈ 0.72 m/s).
  double ours = 0, theirs = 0;
  int n = 0;
  for (const PllSample& s : p.ours.samples) {
    if (s.t >= 2.5) {
      ours += s.vco_in;
      theirs += At(p.ngspice, s.t);
      ++n;
    }
  }
  CHECK(ours / n == Approx(2.5).margin(0.2));
  CHECK(theirs / n == Approx(ours / n).margin(0.02));
}

}  // namespace tachopll
