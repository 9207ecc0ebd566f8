// The netlist.cir that `tachopll design` writes for every feasible sample runs in ngspice and
// does its job under change: the stimulus steps the speed from the lowest to the highest and back,
// and in ngspice's own solution PC2 drives up on the way up and down on the way down, the VCO
// counts the encoder's cycles at both ends of the range, VCO_IN moves by what the chip's law says,
// and the ADC-side voltage follows the built-in simulator's. A netlist whose comparator, VCO or
// filter were broken would fail at least one of these; a steady state alone would not show it.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "chips/chip_library.hpp"
#include "design/design_file.hpp"
#include "design/designer.hpp"
#include "spec/spec_json.hpp"
#include "design/netlist_stimulus.hpp"
#include "report/spice_netlist.hpp"
#include "sim/pll_simulator.hpp"
#include "test_support.hpp"

namespace tachopll {
namespace {

// ngspice's wrdata columns (wr_singlescale): time, then the netlist's saved vectors.
struct SpiceTrace {
  std::vector<double> t, vin, c2, out, theta, vup, vdn, sig;

  double At(const std::vector<double>& y, double time) const {
    const auto it = std::lower_bound(t.begin(), t.end(), time);
    const size_t j = std::clamp<size_t>(static_cast<size_t>(it - t.begin()), 1, t.size() - 1);
    const double w = (time - t[j - 1]) / (t[j] - t[j - 1]);
    return y[j - 1] + w * (y[j] - y[j - 1]);
  }
  // The time-weighted fraction of [a, b) where y > 0.5 (a comparator output on).
  double OnFraction(const std::vector<double>& y, double a, double b) const {
    double on = 0;
    for (size_t k = 1; k < t.size(); ++k) {
      const double lo = std::max(t[k - 1], a), hi = std::min(t[k], b);
      if (hi > lo && y[k - 1] > 0.5) on += hi - lo;
    }
    return on / (b - a);
  }
  // The mean of y over [a, b) (trapezoids).
  double Mean(const std::vector<double>& y, double a, double b) const {
    double sum = 0;
    for (size_t k = 1; k < t.size(); ++k) {
      const double lo = std::max(t[k - 1], a), hi = std::min(t[k], b);
      if (hi > lo) sum += (hi - lo) * 0.5 * (y[k - 1] + y[k]);
    }
    return sum / (b - a);
  }
};

SpiceTrace RunNgspice(const std::string& stem, const std::string& netlist, double t_begin) {
  const auto dir = test::ScratchPath("tachopll_netlist_" + stem);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "netlist.cir") << netlist;
  const std::string cmd = "cd " + dir.string() + " && ngspice -b netlist.cir > ngspice.log 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in((dir / "netlist.out").string());
  SpiceTrace tr;
  double cols[8];
  while (in >> cols[0] >> cols[1] >> cols[2] >> cols[3] >> cols[4] >> cols[5] >> cols[6] >> cols[7]) {
    tr.t.push_back(cols[0] + t_begin);
    tr.vin.push_back(cols[1]);
    tr.c2.push_back(cols[2]);
    tr.out.push_back(cols[3]);
    tr.theta.push_back(cols[4]);
    tr.vup.push_back(cols[5]);
    tr.vdn.push_back(cols[6]);
    tr.sig.push_back(cols[7]);
  }
  std::filesystem::remove_all(dir);  // netlist.out is tens of MB
  return tr;
}

// The encoder's rising edges in [a, b).
int RisingEdges(const std::vector<EncoderEdge>& edges, double a, double b) {
  int n = 0;
  for (const EncoderEdge& e : edges) n += e.rising && e.t >= a && e.t < b;
  return n;
}

// Runs every check below on one sample; returns the ADC-side samples compared (> 0 once the run
// reached its end), so that each test case asserts on its own line too.
size_t CheckNetlist(const std::string& stem, const LoadedDesign& loaded, bool committed) {
  const SpiceRun run = NetlistStimulus(loaded.spec, loaded.design, 42);
  const PllCircuit circuit = BuildCircuit(loaded.spec, loaded.design);
  // The committed netlist is the one this design and stimulus give.
  const std::string netlist = SpiceNetlist(circuit, run);
  if (committed) CHECK(netlist == test::ReadFile(test::SourcePath("reports/" + stem + "/netlist.cir")));

  // The range-steps stimulus: lowest speed until t_up, highest until t_down, lowest to the end.
  const auto& table = run.profile.table();
  REQUIRE(table.size() == 6);
  const double t_up = table[1].first, t_down = table[3].first, t_end = run.t_end;
  const double hold_high = t_down - t_up, hold_low = t_end - t_down;

  const SpiceTrace ng = RunNgspice(stem, netlist, run.t_begin);
  REQUIRE(ng.t.size() > 1000);
  INFO(stem << ": ngspice to t = " << ng.t.back() << " s, steps at " << t_up << " and " << t_down << " s");
  REQUIRE(ng.t.back() > t_end - 1e-3);

  // 1. PC2 switches the right way under change: more up drive than down while the wheel speeds
  // up (the first half of the high hold), more down drive while it slows.
  const double up_rise = ng.OnFraction(ng.vup, t_up, t_up + hold_high / 2);
  const double dn_rise = ng.OnFraction(ng.vdn, t_up, t_up + hold_high / 2);
  const double up_fall = ng.OnFraction(ng.vup, t_down, t_down + hold_low / 2);
  const double dn_fall = ng.OnFraction(ng.vdn, t_down, t_down + hold_low / 2);
  INFO("PC2 on-time: rising up " << up_rise << " down " << dn_rise << "; falling up " << up_fall << " down "
                                  << dn_fall);
  CHECK(up_rise > 2 * dn_rise);
  CHECK(dn_fall > 2 * up_fall);
  CHECK(up_rise > 1e-3);
  CHECK(dn_fall > 1e-3);

  // 2. The VCO counts the encoder's cycles at both ends of the range (frequency lock): over the
  // last half of each hold its phase advances by the encoder's rising edges, within one cycle.
  for (const auto& [a, b] : {std::pair{t_up / 2, t_up}, std::pair{t_down - hold_high / 2, t_down},
                             std::pair{t_end - hold_low / 2, t_end - 1e-3}}) {
    const double vco_cycles = ng.At(ng.theta, b) - ng.At(ng.theta, a);
    const int encoder_cycles = RisingEdges(run.edges, a, b);
    INFO("[" << a << ", " << b << ") s: VCO " << vco_cycles << " cycles, encoder " << encoder_cycles);
    CHECK(encoder_cycles >= 5);
    CHECK(std::abs(vco_cycles - encoder_cycles) <= 1.0);
  }

  // 3. VCO_IN moves across the range by what the chip's law says: its mean over the end of each
  // hold is the law's input at the encoder frequency there, within 2 % of the swing.
  const double f_low = run.profile.Speed(Second(0.0)).value() / run.profile.Speed(Second(t_up)).value();
  const double v_low = ng.Mean(ng.vin, 0.75 * t_up, t_up), v_high = ng.Mean(ng.vin, t_down - hold_high / 4, t_down);
  const double fe_high = RisingEdges(run.edges, t_down - hold_high / 4, t_down) / (hold_high / 4);
  const double swing = circuit.vco.InputFor(fe_high) - circuit.vco.InputFor(fe_high * f_low);
  INFO("VCO_IN " << v_low << " V -> " << v_high << " V, the law's swing " << swing << " V");
  CHECK(swing > 0.25 * circuit.vdd.value());
  CHECK((v_high - v_low) == Approx(swing).margin(0.02 * swing));

  // 5. A 2x/4x front end is built from gates in the netlist (U5, U4, R10, C10 on the encoder's
  // channels): SIG_IN rises at every edge the simulator's front end makes, in the slow hold and
  // the fast one alike, and each pulse lasts ln 2 · R10 · C10 (a VDD/2 threshold), to 5 % plus
  // two time steps.
  if (run.front_end.present()) {
    const double half = 0.5 * circuit.vdd.value();
    std::vector<double> rises, widths;
    for (size_t k = 1; k < ng.t.size(); ++k) {
      if (ng.sig[k] > half && ng.sig[k - 1] <= half) rises.push_back(ng.t[k]);
      if (ng.sig[k] <= half && ng.sig[k - 1] > half && !rises.empty()) widths.push_back(ng.t[k] - rises.back());
    }
    for (const auto& [a, b] : {std::pair{t_up / 2, t_up}, std::pair{t_down - hold_high / 2, t_down}}) {
      const auto count = std::count_if(rises.begin(), rises.end(), [&](double t) { return t >= a && t < b; });
      INFO("SIG rising edges in [" << a << ", " << b << "): ngspice " << count << ", simulator "
                                   << RisingEdges(run.edges, a, b));
      CHECK(std::abs(static_cast<int>(count) - RisingEdges(run.edges, a, b)) <= 1);
    }
    REQUIRE(widths.size() > 10);
    double mean = 0;
    for (double w : widths) mean += w / static_cast<double>(widths.size());
    INFO("SIG pulse " << mean << " s, ln 2 R10 C10 = " << run.front_end.pulse_s << " s");
    CHECK(std::abs(mean - run.front_end.pulse_s) < 0.05 * run.front_end.pulse_s + 2 * run.max_step);
    // The 2x doubles A's edges: twice A's rising edges over the whole run, within one.
    if (run.front_end.kind == FrontEnd::k2x) {
      const int a_rises = RisingEdges(run.a_edges, run.t_begin, run.t_end);
      CHECK(std::abs(static_cast<int>(rises.size()) - 2 * a_rises) <= 2);
    }
  }

  // 4. The ADC-side voltage follows the built-in simulator's on the same edges. Stated tolerance:
  // 2 % of the ADC's reference worst (the steps' transients: ngspice resolves each PC2 pulse to
  // its time step), 0.2 % mean.
  PllRunOptions o;
  o.t_begin = Second(run.t_begin);
  o.t_end = Second(run.t_end);
  o.initial_frequency_hz = circuit.vco.FrequencyHz(run.initial_vco_in);
  const PllRunResult ours = PllSimulator(circuit).Run(run.edges, o);
  CHECK(ours.locked());
  double worst = 0, sum = 0;
  for (const PllSample& s : ours.samples) {
    const double d = std::abs(ng.At(ng.out, s.t) - s.adc_in);
    worst = std::max(worst, d);
    sum += d;
  }
  const double vref = loaded.spec.adc.vref.value();
  INFO("ADC side: worst " << worst << " V, mean " << sum / ours.samples.size() << " V (vref " << vref << " V)");
  CHECK(worst < 0.02 * vref);
  CHECK(sum / ours.samples.size() < 0.002 * vref);
  return ours.samples.size();
}

size_t CheckSampleNetlist(const std::string& stem) {
  return CheckNetlist(
      stem, LoadDesignFile(test::SourcePath("reports/" + stem + "/design.json"), ChipLibrary::Builtin()), true);
}

}  // namespace

TEST_CASE("netlist.cir runs in ngspice and does its job: pioneer-2dx") {
  CHECK(CheckSampleNetlist("pioneer-2dx") > 100);
}
TEST_CASE("netlist.cir runs in ngspice and does its job: hobby-2wd-20slot") {
  CHECK(CheckSampleNetlist("hobby-2wd-20slot") > 100);
}
TEST_CASE("netlist.cir runs in ngspice and does its job: geared-motor-12ppr") {
  CHECK(CheckSampleNetlist("geared-motor-12ppr") > 100);
}
TEST_CASE("netlist.cir runs in ngspice and does its job: fast-amr-500line") {
  CHECK(CheckSampleNetlist("fast-amr-500line") > 100);
}

TEST_CASE("netlist.cir runs in ngspice and does its job: quadrature-2wd") {
  CHECK(CheckSampleNetlist("quadrature-2wd") > 100);
}

TEST_CASE("netlist.cir with the 4x front end's gates runs in ngspice and does its job: quadrature-2wd designed at 4x") {
  // No sample builds 4x (the two-channel kit's 5° A/B error makes 2x better), so its gates are
  // checked on the kit designed for 4x: U5A, U5D, U4A (A xor B), R10-C10, U5B, U5C and U4B.
  Spec spec = LoadSpecFile(test::SourcePath("designs/quadrature-2wd.json"));
  spec.pll.front_end = FrontEnd::k4x;
  DesignOptions options;
  options.monte_carlo_builds = 0;
  options.validate = false;
  const DesignResult r = RunDesign(spec, "quadrature-2wd at 4x", ChipLibrary::Builtin(), options);
  REQUIRE(r.feasible);
  LoadedDesign loaded;
  loaded.spec = r.check.spec;
  loaded.design = r.chosen.snapped;
  const std::string netlist = SpiceNetlist(BuildCircuit(loaded.spec, loaded.design),
                                           NetlistStimulus(loaded.spec, loaded.design, 42));
  CHECK_THAT(netlist, Catch::Contains("Vb b_in 0 PWL("));
  CHECK_THAT(netlist, Catch::Contains("Au4a [d_a_sq d_b_sq] d_ab fe_xor"));
  CHECK_THAT(netlist, Catch::Contains("Au4b [d_ab d_dly] d_sig_fe fe_xor"));
  CHECK(CheckNetlist("quadrature-2wd-4x", loaded, false) > 100);
}

TEST_CASE("Every feasible sample's netlist is checked here") {
  for (const auto& entry : std::filesystem::directory_iterator(test::SourcePath("reports"))) {
    if (!std::filesystem::exists(entry.path() / "netlist.cir")) continue;
    const std::string stem = entry.path().filename().string();
    INFO(stem);
    CHECK((stem == "pioneer-2dx" || stem == "hobby-2wd-20slot" || stem == "geared-motor-12ppr" ||
           stem == "fast-amr-500line" || stem == "quadrature-2wd"));
  }
}

}  // namespace tachopll
