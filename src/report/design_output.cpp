#include "report/design_output.hpp"

#include <fmt/format.h>

#include <cmath>

#include "report/check_output.hpp"
#include "report/sim_output.hpp"
#include "report/svg_plot.hpp"
#include "sim/motor_response.hpp"
#include "units/engineering_notation.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {
namespace {

using nlohmann::json;

const char* Symbol(const Component& c) { return c.unit == "ohm" ? "\xCE\xA9" : "F"; }

std::string ReadoutName(Readout r) {
  return r == Readout::kPin10 ? "pin10" : "buffered-pin9";
}

std::string ReadoutText(const CircuitDesign& d) {
  return d.readout == Readout::kPin10
             ? "pin 10 (DEMODULATOR OUT) with its load RS"
             : "VCO_IN (pin 9) through a unity-gain CMOS op-amp buffer (the 4000B source follower "
               "on pin 10 sits 1.5-2.2 V below VCO_IN and would hide the low-speed end)";
}

json MetricsJson(const std::string& profile, const Metrics& m, bool locked) {
  return {{"profile", profile},
          {"correlation", m.correlation},
          {"mean_relative_error", m.mean_relative_error},
          {"mean_relative_error_pointwise", m.mean_relative_error_pointwise},
          {"rmse_m_s", m.rmse_m_s},
          {"max_abs_error_m_s", m.max_abs_error_m_s},
          {"lag_s", m.lag_s},
          {"locked", locked}};
}

}  // namespace

int FineEncoderHoles(const Spec& spec) {
  return std::max(1, static_cast<int>(std::lround(4096.0 / spec.encoder.turns_per_wheel_turn)));
}

namespace {

const MethodResult* Baseline(const ScenarioResult& r, const std::string& method, int holes) {
  for (const MethodResult& b : r.baselines) {
    if (b.method == method && b.holes == holes) return &b;
  }
  return nullptr;
}

}  // namespace

std::vector<ScenarioResult> ValidationRuns(const Spec& spec, const CircuitDesign& design,
                                           std::uint64_t seed) {
  const PllCircuit circuit = BuildCircuit(spec, design);
  ScenarioOptions o;
  o.seed = seed;
  o.baseline_holes = {spec.encoder.holes};
  const int fine = FineEncoderHoles(spec);
  if (fine != spec.encoder.holes) o.baseline_holes.push_back(fine);
  std::vector<ScenarioResult> runs;
  for (const Profile& p : StandardProfiles(spec, ComputeFrequencyWindow(spec))) {
    runs.push_back(RunScenario(spec, circuit, p, o));
  }
  return runs;
}

json DesignJson(const DesignResult& r, const json& spec_json, const std::vector<ScenarioResult>& runs) {
  json j = CheckJson(r.check);
  j.erase("defaults_used");
  j["feasible"] = r.feasible;
  j["meets_spec"] = r.meets_spec;
  j["reasons"] = r.reasons;
  j["spec"] = spec_json;
  if (!r.feasible) return j;
  const CircuitDesign& d = r.chosen.snapped;
  json comps = json::array();
  for (const Component& c : r.components) {
    comps.push_back({{"ref", c.ref},
                     {"value", c.value},
                     {"ideal", c.ideal},
                     {"unit", c.unit},
                     {"series", c.series},
                     {"tolerance", c.tolerance},
                     {"role", c.role}});
  }
  j["components"] = comps;
  const Volt vdd = d.vdd;
  j["pll"] = {{"chip", d.chip->part},
              {"phase_comparator", d.comparator},
              {"loop_filter", d.filter.kind == LoopFilterKind::kRc ? "rc" : "lag-lead"},
              {"topology", TopologyName(r.chosen.topology)},
              {"readout", ReadoutName(d.readout)},
              {"f_c_hz", r.chosen.loop.f_c_hz},
              {"vco_f_min_hz", d.chip->vco.Frequency(Volt(0.0), d.vco, vdd).value()},
              {"vco_f_max_hz", d.chip->vco.Frequency(vdd, d.vco, vdd).value()},
              {"vco_gain_hz_per_v", r.chosen.loop.vco_gain_hz_per_v},
              {"natural_frequency_hz", r.chosen.loop.natural_frequency_hz},
              {"damping_ratio", r.chosen.loop.damping_ratio},
              {"ripple_attenuation_db", r.chosen.loop.ripple_attenuation_db},
              {"peaking_db", r.chosen.loop.peaking_db}};
  j["calibration"] = {{"speed_m_s_per_v", d.calibration.speed_m_s_per_v},
                      {"offset_v", d.calibration.offset_v},
                      {"residual_m_s", r.calibration_residual_m_s},
                      {"adc_lsb_v", r.check.spec.adc.vref.value() / std::ldexp(1.0, r.check.spec.adc.bits)}};
  json validation = json::array();
  for (const ScenarioResult& run : runs) {
    validation.push_back(MetricsJson(run.profile, run.pll_method.metrics, run.pll.locked()));
  }
  for (const ProfileScore& s : r.chosen.scores) {
    if (!s.steady) continue;
    json hold = MetricsJson(s.profile, s.metrics, s.locked);
    hold["steady"] = true;  // constant speed: correlation and lag carry no meaning
    validation.push_back(hold);
  }
  for (const ProfileScore& s : r.extra_scores) validation.push_back(MetricsJson(s.profile, s.metrics, s.locked));
  j["validation"] = validation;
  json comparison = json::array();
  for (const ScenarioResult& run : runs) {
    for (const MethodResult& b : run.baselines) {
      json m = MetricsJson(run.profile, b.metrics, true);
      m["method"] = b.method;
      m["holes"] = b.holes;
      comparison.push_back(m);
    }
  }
  j["comparison"] = comparison;
  const MonteCarloResult& mc = r.tolerance;
  j["tolerance"] = {{"yield", mc.yield},
                    {"samples", mc.builds},
                    {"passed", mc.passed},
                    {"worst_rmse_m_s", mc.worst_rmse_m_s},
                    {"p95_rmse_m_s", mc.p95_rmse_m_s},
                    {"worst_lag_s", mc.worst_lag_s},
                    {"unlocked_builds", mc.unlocked_builds}};
  json candidates = json::array();
  for (const Candidate& c : r.candidates) {
    json scores = json::array();
    for (const ProfileScore& s : c.scores) scores.push_back(MetricsJson(s.profile, s.metrics, s.locked));
    candidates.push_back({{"topology", TopologyName(c.topology)},
                          {"cost", c.cost},
                          {"ideal_cost", c.ideal_cost},
                          {"optimiser", c.summary.BriefReport()},
                          {"violations", c.violations},
                          {"natural_frequency_hz", c.loop.natural_frequency_hz},
                          {"damping_ratio", c.loop.damping_ratio},
                          {"scores", scores}});
  }
  j["candidates"] = candidates;
  json alternatives = json::array();
  for (const auto& [alt, cost] : r.alternatives) {
    json parts = json::object();
    for (const Component& c : alt.Components(r.check.spec)) parts[c.ref] = c.value;
    alternatives.push_back({{"cost", cost},
                            {"phase_comparator", alt.comparator},
                            {"loop_filter", alt.filter.kind == LoopFilterKind::kRc ? "rc" : "lag-lead"},
                            {"parts", parts}});
  }
  j["alternatives"] = alternatives;
  j["hand_design"] = {{"topology", TopologyName(r.hand.topology)}, {"cost", r.hand.cost}};
  j["tradeoff"] = r.tradeoff;
  return j;
}

std::string BomCsv(const DesignResult& r) {
  std::string out = "Reference,Value,Quantity,Tolerance,Description,Rationale,Series,Ideal\n";
  const CircuitDesign& d = r.chosen.snapped;
  out += fmt::format("U1,{},1,,PLL ({} {}),\"the chip of the spec; {}\",,\n", d.chip->part,
                     d.comparator, d.filter.kind == LoopFilterKind::kRc ? "RC" : "lag-lead",
                     TopologyName(r.chosen.topology));
  for (const Component& c : r.components) {
    const bool res = c.unit == "ohm";
    out += fmt::format("{},{},1,{:g}%,\"{}\",\"{}\",{},{}\n", c.ref, FormatPartValue(c.value, res, 3),
                       100 * c.tolerance, res ? "resistor" : "capacitor (film or C0G/X7R, non-polarised)",
                       c.role, c.series, c.ideal > 0 ? FormatPartValue(c.ideal, res, 3) : "");
  }
  if (d.readout == Readout::kBufferedPin9) {
    out += "U2,rail-to-rail CMOS op-amp,1,,unity-gain buffer,\"reads VCO_IN (pin 9) without loading it; the 4000B pin 10 follower would hide the low-speed end\",,\n";
  }
  if (!d.filter.post.empty()) {
    out += "U3,rail-to-rail CMOS op-amp,1,,unity-gain buffer,\"drives the post-filter RC into the ADC\",,\n";
  }
  return out;
}

std::string ReportMarkdown(const DesignResult& r, const std::vector<ScenarioResult>& runs) {
  const Spec& s = r.check.spec;
  const FrequencyWindow& w = r.check.window;
  std::string md;
  md += fmt::format("# {} — tachopll design report\n\n", s.name.empty() ? r.check.source : s.name);
  md += fmt::format("Verdict: **{}**.\n\n", r.meets_spec ? "the design meets the spec"
                                                          : (r.feasible ? "the design does NOT meet the spec" : "infeasible"));
  for (const std::string& reason : r.reasons) md += fmt::format("- {}\n", reason);
  md += "\n## Spec and provenance\n\n";
  md += fmt::format("Wheel Ø {} m, encoder {} holes × {} turns per wheel turn (duty {}), speeds {} to {} m/s, "
                    "acceleration {} / deceleration {} m/s², motor f_n {} Hz, ζ {}; {} at {} V ± {:g} %; "
                    "ADC {} bits, {} V, {} Hz; requirements: RMS error ≤ {} m/s, lag ≤ {} s.\n\n",
                    s.wheel.diameter.value(), s.encoder.holes, s.encoder.turns_per_wheel_turn, s.encoder.duty_cycle,
                    s.motion.min_speed.value(), s.motion.max_speed.value(), s.motion.max_accel.value(),
                    s.motion.max_decel.value(), s.motor.natural_frequency.value(), s.motor.damping_ratio,
                    s.pll.chip, s.pll.supply.value(), 100 * s.pll.supply_tolerance, s.adc.bits, s.adc.vref.value(),
                    s.adc.sample_rate.value(), s.requirements.max_error.value(), s.requirements.max_lag.value());
  if (!s.source.empty()) md += fmt::format("Source: {}\n\n", s.source);
  md += "## Frequency window\n\n![The frequency window on one log axis](window.svg)\n\n";
  md += "| f_vmax | f_c (reading bandwidth) | f_emin | f_emax | ripple at min speed |\n|---|---|---|---|---|\n";
  md += fmt::format("| {} | {} | {} | {} | {} |\n\n", FormatSi(w.f_vmax.value(), "Hz"),
                    r.feasible ? FormatSi(r.chosen.loop.f_c_hz, "Hz") : "-", FormatSi(w.f_emin.value(), "Hz"),
                    FormatSi(w.f_emax.value(), "Hz"),
                    r.feasible ? FormatSi(r.chosen.loop.ripple_frequency_hz, "Hz") : "-");
  if (!r.feasible) return md;
  const CircuitDesign& d = r.chosen.snapped;
  md += fmt::format("## Chosen circuit: {} {}\n\nReadout: {}.\n\n", d.chip->part, TopologyName(r.chosen.topology), ReadoutText(d));
  md += "| part | value | ideal | series | tolerance | role |\n|---|---|---|---|---|---|\n";
  for (const Component& c : r.components) {
    md += fmt::format("| {} | {} | {} | {} | {:g} % | {} |\n", c.ref, FormatSi(c.value, Symbol(c)),
                      c.ideal > 0 ? FormatSi(c.ideal, Symbol(c)) : "-", c.series, 100 * c.tolerance, c.role);
  }
  const LoopFigures& l = r.chosen.loop;
  md += fmt::format("\nLoop: K_d {:.4g} V/rad, VCO gain {} per V, f_n {}, ζ {:.3f}, reading bandwidth f_c {}, "
                    "peaking {:.1f} dB, ripple attenuated {:.1f} dB at {}.\n\n",
                    l.kd_v_per_rad, FormatSi(l.vco_gain_hz_per_v, "Hz"), FormatSi(l.natural_frequency_hz, "Hz"),
                    l.damping_ratio, FormatSi(l.f_c_hz, "Hz"), l.peaking_db, l.ripple_attenuation_db,
                    FormatSi(l.ripple_frequency_hz, "Hz"));
  md += r.tradeoff + "\n\n";
  md += "## Validation by transient simulation, against the M method\n\n";
  md += "| profile | method | holes | correlation | mean rel. error | RMSE m/s | max abs error m/s | lag s | locked |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const ScenarioResult& run : runs) {
    const Metrics& m = run.pll_method.metrics;
    md += fmt::format("| {} | PLL | {} | {:.5f} | {:.5f} | {:.5f} | {:.5f} | {:.4f} | {} |\n", run.profile,
                      s.encoder.holes, m.correlation, m.mean_relative_error, m.rmse_m_s, m.max_abs_error_m_s,
                      Rounded(m.lag_s, 4), run.pll.locked() ? "yes" : "NO");
    std::vector<int> holes_list{s.encoder.holes};
    if (FineEncoderHoles(s) != s.encoder.holes) holes_list.push_back(FineEncoderHoles(s));
    for (const char* method : {"M", "T"}) {
      for (int holes : holes_list) {
        const MethodResult* b = Baseline(run, method, holes);
        if (!b) continue;
        md += fmt::format("| {} | {} | {} | {:.5f} | {:.5f} | {:.5f} | {:.5f} | {:.4f} | - |\n", run.profile, method,
                          holes, b->metrics.correlation, b->metrics.mean_relative_error, b->metrics.rmse_m_s,
                          b->metrics.max_abs_error_m_s, Rounded(b->metrics.lag_s, 4));
      }
    }
  }
  std::vector<ProfileScore> more;
  for (const ProfileScore& x : r.chosen.scores) {
    if (x.steady) more.push_back(x);
  }
  more.insert(more.end(), r.extra_scores.begin(), r.extra_scores.end());
  for (const ProfileScore& x : more) {
    const Metrics& m = x.metrics;
    md += fmt::format("| {} | PLL | {} | {} | {:.5f} | {:.5f} | {:.5f} | {} | {} |\n", x.profile,
                      s.encoder.holes, x.steady ? "-" : fmt::format("{:.5f}", m.correlation),
                      m.mean_relative_error, m.rmse_m_s, m.max_abs_error_m_s,
                      x.steady ? "-" : fmt::format("{:.4f}", Rounded(m.lag_s, 4)), x.locked ? "yes" : "NO");
  }
  md += fmt::format("\nhold-min-speed and hold-max-speed: 2 s at {} m/s and 1 s at {} m/s (their "
                    "RMSE is the ripple and quantisation left in the reading; correlation and lag "
                    "mean nothing at constant speed); ramp: up and down at the spec's acceleration "
                    "limits.\n",
                    s.motion.min_speed.value(), s.motion.max_speed.value());
  md += fmt::format("\nM: rising edges counted in windows of 1/adc.sample_rate_hz; {} holes is the "
                    "fine encoder of the paper's comparison (4096 edges per wheel turn). T: both edges "
                    "timed with a 1 MHz timer, as a microcontroller capture unit does.\n\n",
                    FineEncoderHoles(s));
  for (const ScenarioResult& run : runs) {
    md += fmt::format("![{0} profile: true speed, PLL reading and M method](transient_{0}.svg)\n\n", run.profile);
    md += fmt::format("![{0} profile: error of the PLL reading and of the M method with {1} holes](error_{0}.svg)\n\n", run.profile, FineEncoderHoles(s));
  }
  const MonteCarloResult& mc = r.tolerance;
  md += "## Tolerance analysis\n\n";
  md += fmt::format("{} Monte Carlo builds (parts uniform in their tolerance, VCO ±{:g} % part to part, "
                    "supply ±{:g} %, PC2 leakage up to the datasheet maximum), each calibrated at two speeds: "
                    "yield **{:.1f} %** ({} pass), worst RMSE {:.4g} m/s, 95th percentile {:.4g} m/s, worst lag "
                    "{:.3g} s, {} builds out of lock.\n\n",
                    mc.builds, 100 * d.chip->part_to_part_spread, 100 * s.pll.supply_tolerance, 100 * mc.yield,
                    mc.passed, mc.worst_rmse_m_s, mc.p95_rmse_m_s, mc.worst_lag_s, mc.unlocked_builds);
  md += "![Histogram of the worst RMSE per Monte Carlo build](tolerance.svg)\n\n";
  md += "## Calibration\n\n";
  const double ua = s.motion.min_speed.value() + 0.25 * (s.motion.max_speed - s.motion.min_speed).value();
  const double ub = s.motion.min_speed.value() + 0.75 * (s.motion.max_speed - s.motion.min_speed).value();
  const double lsb = s.adc.vref.value() / std::ldexp(1.0, s.adc.bits);
  md += fmt::format(
      "1. Run the wheel at a steady {:.3g} m/s (measure it by counting encoder edges over 10 s) and "
      "record the mean ADC voltage V_a.\n2. Repeat at {:.3g} m/s for V_b.\n3. speed_m_s_per_v = "
      "({:.3g} − {:.3g})/(V_b − V_a), offset_v = V_a − {:.3g}/speed_m_s_per_v.\n\nModel values: "
      "speed = ({}) × {:.5f} m/s per V; from the ADC code n: speed = ({}) × {:.5f} m/s per V. Worst static error of the calibrated model over the speed range: "
      "{:.3g} m/s.\n\n",
      ua, ub, ub, ua, ua, MinusOffset("V", d.calibration.offset_v, 5), d.calibration.speed_m_s_per_v,
      MinusOffset(fmt::format("(n + 0.5) × {:.6g} V", lsb), d.calibration.offset_v, 5),
      d.calibration.speed_m_s_per_v, r.calibration_residual_m_s);
  md += "## Alternatives considered\n\n| topology | cost (mean RMSE + penalties, m/s) | why it lost |\n|---|---|---|\n";
  for (const Candidate& c : r.candidates) {
    std::string why = c.topology == r.chosen.topology ? "chosen" : "higher cost";
    if (!c.violations.empty()) why += "; " + c.violations.front();
    for (const ProfileScore& sc : c.scores) {
      if (!sc.locked) {
        why += fmt::format("; out of lock on {}", sc.profile);
        break;
      }
    }
    md += fmt::format("| {} | {:.5g} | {} |\n", TopologyName(c.topology), c.cost, why);
  }
  md += fmt::format("| datasheet procedure ({}) | {:.5g} | the optimiser's result is never worse |\n",
                    TopologyName(r.hand.topology), r.hand.cost);
  if (!r.alternatives.empty()) {
    md += "\nThe next best E-series sets (if a part of the chosen set is out of stock):\n\n"
          "| cost | comparator | parts |\n|---|---|---|\n";
    for (const auto& [alt, cost] : r.alternatives) {
      std::string parts;
      for (const Component& c : alt.Components(s)) {
        parts += fmt::format("{}{} {}", parts.empty() ? "" : ", ", c.ref, FormatSi(c.value, Symbol(c)));
      }
      md += fmt::format("| {:.5g} | {} | {} |\n", cost, alt.comparator, parts);
    }
  }
  return md;
}

std::vector<std::pair<std::string, std::string>> ReportPlots(const DesignResult& r,
                                                             const std::vector<ScenarioResult>& runs) {
  std::vector<std::pair<std::string, std::string>> plots;
  const FrequencyWindow& w = r.check.window;
  Plot win;
  win.title = "Frequency window (log axis): the reading must pass f_vmax and stop the ripple";
  win.x_label = "frequency (Hz)";
  win.y_label = "";
  win.log_x = true;
  win.height = 240;
  win.y_axis = false;
  win.shade_lo = w.f_vmax.value();
  win.shade_hi = w.f_emin.value();
  win.shade_label = "f_vmax < f_c < f_emin";
  win.markers = {{w.f_vmax.value(), "f_vmax", "#204a87"},
                 {w.f_emin.value(), "f_emin", "#4e9a06"},
                 {w.f_emax.value(), "f_emax", "#4e9a06"}};
  if (r.feasible) {
    win.markers.push_back({r.chosen.loop.f_c_hz, "f_c", "#cc0000"});
    win.markers.push_back({r.chosen.loop.ripple_frequency_hz, "ripple (min speed)", "#c17d11"});
  }
  win.series.push_back({"", {w.f_vmax.value() / 3, w.f_emax.value() * 3}, {0.0, 0.0}, "white", false});
  plots.emplace_back("window.svg", RenderSvg(win));
  for (const ScenarioResult& run : runs) {
    Plot speed;
    speed.title = fmt::format("{} profile: true and measured speed", run.profile);
    speed.x_label = "time (s)";
    speed.y_label = "speed (m/s)";
    // The M method with the same encoder first, in a light colour: it jumps between multiples
    // of its resolution and would hide the others.
    for (const MethodResult& b : run.baselines) {
      if (b.method == "M" && b.holes == r.check.spec.encoder.holes) {
        speed.series.push_back({fmt::format("M method, {} holes", b.holes), run.t, b.speed, "#c6d9ee", false});
      }
    }
    speed.series.push_back({"true speed (motor output)", run.t, run.truth, "#000000", false});
    speed.series.push_back({fmt::format("PLL, {} holes", r.check.spec.encoder.holes), run.t, run.pll_method.speed, "#cc0000", true});
    plots.emplace_back(fmt::format("transient_{}.svg", run.profile), RenderSvg(speed));
    Plot err;
    err.title = fmt::format("{} profile: error of the reading", run.profile);
    err.x_label = "time (s)";
    err.y_label = "measured - true (m/s)";
    std::vector<double> e;
    for (size_t i = 0; i < run.truth.size() && i < run.pll_method.speed.size(); ++i) e.push_back(run.pll_method.speed[i] - run.truth[i]);
    err.series.push_back({"PLL error", run.t, e, "#cc0000", false});
    for (const MethodResult& b : run.baselines) {
      if (b.method == "M" && b.holes == FineEncoderHoles(r.check.spec)) {
        std::vector<double> em;
        for (size_t i = 0; i < run.truth.size() && i < b.speed.size(); ++i) em.push_back(b.speed[i] - run.truth[i]);
        err.series.push_back({fmt::format("M method error, {} holes", b.holes), run.t, em, "#729fcf", true});
      }
    }
    plots.emplace_back(fmt::format("error_{}.svg", run.profile), RenderSvg(err));
  }
  if (r.feasible) {
    plots.emplace_back("tolerance.svg",
                       RenderSvg(Histogram(fmt::format("Monte Carlo: worst RMSE per build ({} builds)", r.tolerance.builds),
                                           "RMSE over the profiles, worst per build (m/s)",
                                           r.tolerance.rmse_per_build, 30, r.check.spec.requirements.max_error.value(),
                                           "requirement")));
  }
  return plots;
}

SpiceRun NetlistRun(const Spec& spec, const CircuitDesign& d, std::uint64_t seed) {
  const Profile square = NamedProfile("square", spec, ComputeFrequencyWindow(spec));
  const double t_end = std::min(square.duration().value(), 3.0);
  const MotorTrajectory m = MotorTrajectory::Simulate(spec.motor, square, Second(-1.0), Second(t_end), Second(1e-3));
  const EncoderModel e = EncoderModel::FromSpec(spec, seed);
  SpiceRun run;
  run.title = fmt::format("{}: {} {} {}", spec.name, d.chip->part, d.comparator,
                          d.filter.kind == LoopFilterKind::kRc ? "RC" : "lag-lead");
  run.edges = e.Edges(m, Second(-1.0), Second(t_end));
  run.t_begin = -1.0;
  run.t_end = t_end;
  const PllCircuit circuit = BuildCircuit(spec, d);
  const double f0 = square.Speed(Second(0.0)).value() * e.CyclesPerMetre();
  run.initial_vco_in = circuit.vco.InputFor(f0);
  run.initial_theta = LockedStartTheta(circuit, run.edges, run.t_begin, f0);
  run.max_step = std::min(1e-5, 0.01 / std::max(f0, 1.0));
  run.output_file = "netlist.out";
  return run;
}

std::string DesignSummary(const DesignResult& r, const std::string& out_dir) {
  std::string out;
  if (!r.feasible) {
    out += "INFEASIBLE: no design can meet this spec.\n";
    for (const std::string& reason : r.reasons) out += "  " + reason + "\n";
    return out;
  }
  const CircuitDesign& d = r.chosen.snapped;
  out += fmt::format("{}: {} {}\n", r.meets_spec ? "design meets the spec" : "design does NOT meet the spec",
                     d.chip->part, TopologyName(r.chosen.topology));
  for (const Component& c : r.components) {
    out += fmt::format("  {:<3} {:>9}  {}\n", c.ref, FormatSi(c.value, Symbol(c)), c.role);
  }
  std::vector<ProfileScore> all = r.chosen.scores;
  all.insert(all.end(), r.extra_scores.begin(), r.extra_scores.end());
  for (const ProfileScore& s : all) {
    out += fmt::format("  {:<14} RMSE {:.4f} m/s, mean rel. error {:.5f}, lag {:.4f} s, {}\n", s.profile,
                       s.metrics.rmse_m_s, s.metrics.mean_relative_error, Rounded(s.metrics.lag_s, 4),
                       s.locked ? "locked" : "OUT OF LOCK");
  }
  out += fmt::format("  tolerance: yield {:.1f} % of {} builds, worst RMSE {:.4f} m/s\n", 100 * r.tolerance.yield,
                     r.tolerance.builds, r.tolerance.worst_rmse_m_s);
  for (const std::string& reason : r.reasons) out += "  " + reason + "\n";
  out += fmt::format("wrote {}/design.json, report.md, report.html, bom.csv, netlist.cir and the plots\n", out_dir);
  return out;
}

}  // namespace tachopll
