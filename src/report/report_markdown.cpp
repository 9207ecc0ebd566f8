#include "report/report_markdown.hpp"

#include "design/topology_search.hpp"

#include "design/method_choice.hpp"

#include "report/method_table_output.hpp"

#include "design/sig_front_end.hpp"

#include <fmt/format.h>

#include <cmath>

#include "design/calibration.hpp"
#include "report/design_text.hpp"
#include "window/frequency_window.hpp"
#include "report/markdown_text.hpp"
#include "report/report_bench.hpp"
#include "report/report_board.hpp"
#include "report/sim_output.hpp"
#include "units/engineering_notation.hpp"

namespace tachopll {
namespace {

const MethodResult* Baseline(const ScenarioResult& r, const std::string& method, int holes) {
  for (const MethodResult& b : r.baselines) {
    if (b.method == method && b.holes == holes) return &b;
  }
  return nullptr;
}

std::string Header(const DesignResult& r) {
  const Spec& s = r.check.spec;
  std::string md = fmt::format("# {} — tachopll design report\n\n", MarkdownText(s.name.empty() ? r.check.source : s.name));
  md += fmt::format("Verdict: **{}**.\n\n", r.meets_spec ? "the design meets the spec"
                                                          : (r.feasible ? "the design does NOT meet the spec" : "infeasible"));
  // The method table can advise against the board the verdict describes: say so at the top, where
  // someone ordering reads first.
  if (r.methods.capture_wins) {
    md += fmt::format("Recommended: **{}, not this board**: on this robot's disc the PLL does not beat the best "
                      "microcontroller method by tachopll's {:.0f} % margin (section Which method to build).\n\n",
                      r.methods.recommended, 100 * kPllMustWinBy);
  }
  for (const Finding& f : r.findings) md += fmt::format("- {}\n", ReasonText(f));
  return md;
}

std::string SpecSection(const Spec& s) {
  std::string md = "\n## Spec and provenance\n\n";
  md += fmt::format("Wheel Ø {} m, encoder {} holes × {} turns per wheel turn (duty {}), speeds {} to {} m/s, "
                    "acceleration {} / deceleration {} m/s², motor f_n {} Hz, ζ {}; {} at {} V ± {:g} %; "
                    "ADC {} bits, {} V, {} Hz; requirements: RMS error ≤ {} m/s, lag ≤ {} s.\n\n",
                    s.wheel.diameter.value(), s.encoder.holes, s.encoder.turns_per_wheel_turn, s.encoder.duty_cycle,
                    s.motion.min_speed.value(), s.motion.max_speed.value(), s.motion.max_accel.value(),
                    s.motion.max_decel.value(), s.motor.natural_frequency.value(), s.motor.damping_ratio,
                    s.pll.chip, s.pll.supply.value(), 100 * s.pll.supply_tolerance, s.adc.bits, s.adc.vref.value(),
                    s.adc.sample_rate.value(), s.requirements.max_error.value(), s.requirements.max_lag.value());
  if (!s.source.empty()) md += fmt::format("Source: {}\n\n", MarkdownText(s.source));
  if (!s.notes.empty()) md += fmt::format("Notes: {}\n\n", MarkdownText(s.notes));
  return md;
}

std::string WindowSection(const DesignResult& r) {
  const FrequencyWindow& w = r.check.window;
  std::string md = "## Frequency window\n\n![The frequency window on one log axis](window.svg)\n\n";
  md += "| f_vmax | f_c (reading bandwidth) | f_emin | f_emax | lowest ripple frequency, at min speed |\n"
        "|---|---|---|---|---|\n";
  md += fmt::format("| {} | {} | {} | {} | {} |\n\n", FormatSi(w.f_vmax.value(), "Hz"),
                    r.feasible ? FormatSi(r.chosen.loop.f_c_hz, "Hz") : "-", FormatSi(w.f_emin.value(), "Hz"),
                    FormatSi(w.f_emax.value(), "Hz"),
                    r.feasible ? FormatSi(r.chosen.loop.ripple_frequency_hz, "Hz") : "-");
  if (const int k = Multiplier(r.check.spec.pll.front_end);
      k > 1 && r.feasible && std::abs(r.chosen.loop.ripple_frequency_hz * k / w.f_emin.value() - 1.0) < 1e-9) {
    md += fmt::format("f_emin and f_emax are SIG's, the {} front end's {} pulses per hole; the lowest ripple the "
                      "comparator leaves is at the disc's own frequency ({} at the lowest speed: uneven pulses, from "
                      "the duty or the A/B phase, repeat once per hole), where the attenuation is quoted.\n\n",
                      ToString(r.check.spec.pll.front_end), k, FormatSi(r.chosen.loop.ripple_frequency_hz, "Hz"));
  }
  md += "Where the spec can be designed, over the encoder's holes and the velocity bandwidth against the lowest "
        "speed (each cell is this spec with those two values, judged as `check` judges it: the window, the chip's "
        "limits, VCO_IN's usable range at every corner; the dashed lines are the computed remedies):\n\n"
        "![Feasibility maps: holes and bandwidth against the lowest speed](feasibility_map.svg)\n\n";
  return md;
}

// What would make an infeasible spec designable, each change alone (computed by check).
std::string RemediesSection(const DesignResult& r) {
  if (r.check.verdict.remedies.empty()) return "";
  std::string md = "## Remedies\n\nEach change alone suffices for its constraint:\n\n";
  for (const Remedy& m : r.check.verdict.remedies) md += fmt::format("- `{}`: {}\n", m.key, m.text);
  return md + "\n";
}

std::string CircuitSection(const DesignResult& r) {
  const CircuitDesign& d = r.chosen.snapped;
  std::string md = fmt::format("## Chosen circuit: {} {}\n\nReadout: {}.\n\n", d.chip->part,
                               ToString(r.chosen.topology), ReadoutText(d));
  md += "| part | value | ideal (continuous optimum) | series | tolerance | role |\n|---|---|---|---|---|---|\n";
  for (const Component& c : r.components) {
    md += fmt::format("| {} | {} | {} | {} | {:g} % | {} |\n", c.ref, FormatSi(c.value, UnitSymbol(c)),
                      c.ideal > 0 ? FormatSi(c.ideal, UnitSymbol(c)) : "-", c.series, 100 * c.tolerance, c.role);
  }
  const LoopFigures& l = r.chosen.loop;
  md += fmt::format("\nLoop: K_d {:.4g} V/rad, VCO gain {} per V, f_n {}, ζ {:.3f}, reading bandwidth f_c {}, "
                    "peaking {:.1f} dB, ripple attenuated {:.1f} dB at {}.\n\n",
                    l.kd_v_per_rad, FormatSi(l.vco_gain_hz_per_v, "Hz"), FormatSi(l.natural_frequency_hz, "Hz"),
                    l.damping_ratio, FormatSi(l.f_c_hz, "Hz"), l.peaking_db, l.ripple_attenuation_db,
                    FormatSi(l.ripple_frequency_hz, "Hz"));
  md += TradeoffText(l) + "\n\n";
  // Which model the search ran on (issue 12's fidelity; design.json fidelity).
  const SearchFidelity& f = r.chosen.fidelity;
  if (f.small_signal && !f.global_fallback) {
    md += fmt::format(
        "Search: the optimiser's global stage (DIRECT-L) scored its candidates on the small-signal model wherever "
        "that costs less than the exact simulator ({} runs), BOBYQA and the E-series sets exactly. The two models "
        "put the chosen set's objective {:.1f} % apart, and {:.1f} % at the global stage's optimum (above {:.0f} % "
        "the whole search would have run exactly).{}\n\n",
        f.small_signal_runs, 100 * f.winner_rel_difference, 100 * f.global_rel_difference,
        100 * kSmallSignalGlobalBound,
        f.winner_rel_difference > kSmallSignalGlobalBound
            ? " The objective charges a phase error over half a cycle steeply (the margin it keeps: a slip is a "
              "full cycle), so where a run comes near half a cycle, models that agree on the phase error to a few "
              "hundredths of a cycle can be far apart on the objective; the parts are chosen on the exact one."
            : "");
  } else if (f.global_fallback) {
    md += fmt::format(
        "Search: exact. The small-signal model's global optimum scored {:.0f} % away from the exact simulator's "
        "objective there (bound {:.0f} %), so the whole search ran on the exact simulator.\n\n",
        100 * f.global_rel_difference, 100 * kSmallSignalGlobalBound);
  } else if (f.averaged) {
    md += "Search: on the averaged model where it holds and costs less, the E-series finalists exactly.\n\n";
  } else if (f.small_signal_asked) {
    md += "Search: on the exact event-driven simulator throughout (at this encoder's rate the small-signal model "
          "would cost more than the exact runs).\n\n";
  } else {
    md += "Search: on the exact event-driven simulator throughout.\n\n";
  }
  return md;
}

std::string MetricsRow(const std::string& profile, const char* method, int holes, const Metrics& m,
                       const std::string& locked) {
  return fmt::format("| {} | {} | {} | {:.5f} | {:.5f} | {:.5f} | {:.5f} | {:.4f} | {} |\n", profile, method,
                     holes, m.correlation, m.mean_relative_error, m.rmse_m_s, m.max_abs_error_m_s,
                     Rounded(m.lag_s, 4), locked);
}

std::string PaperRunRows(const Spec& s, const ScenarioResult& run) {
  std::string md = MetricsRow(run.profile, "PLL", s.encoder.holes, run.pll_method.metrics,
                              run.pll.locked() ? "yes" : "NO");
  std::vector<int> holes_list{s.encoder.holes};
  if (FineEncoderHoles(s) != s.encoder.holes) holes_list.push_back(FineEncoderHoles(s));
  for (const char* method : {"M", "T"}) {
    for (int holes : holes_list) {
      if (const MethodResult* b = Baseline(run, method, holes)) md += MetricsRow(run.profile, method, holes, b->metrics, "-");
    }
  }
  return md;
}

std::string FrontEndSection(const DesignResult& r) {
  const SigFrontEnd fe = DesignSigFrontEnd(r.check.spec);
  std::string md = "## SIG front end\n\n";
  const std::string delay = fmt::format(
      "R10 = {} and C10 = {} (a {} pulse at a VDD/2 threshold, {} … {} for thresholds in 30 … 70 % of VDD; a quarter of "
      "the shortest edge spacing at the top speed nominally), squared again by U5B and U5C in series ({}: the XOR has no "
      "hysteresis and must not see the RC's ramp)",
      FormatSi(fe.r10_ohm, "Ω"), FormatSi(fe.c10_farad, "F"), FormatSi(fe.pulse_s, "s"),
      FormatSi(0.357 * fe.r10_ohm * fe.c10_farad, "s"), FormatSi(1.204 * fe.r10_ohm * fe.c10_farad, "s"), fe.schmitt);
  if (fe.kind == FrontEnd::k4x) {
    md += fmt::format("**4×**: A and B squared by Schmitt inverters U5A and U5D ({}), U4A ({}) makes A ⊕ B, U4B doubles "
                      "it: A ⊕ B on one input and, on the other, A ⊕ B through {}; U4B's output goes to pin 14, a pulse at "
                      "every edge of A and of B. ",
                      fe.schmitt_mpn, fe.gate_mpn, delay);
  } else if (fe.kind == FrontEnd::k2x) {
    md += fmt::format("**2×**: A squared by the Schmitt inverter U5A ({}), then U4A ({}) doubles it: the squared A on one "
                      "input and, on the other, the squared A through {}; U4A's output goes to pin 14, a pulse at every "
                      "edge of A. ",
                      fe.schmitt_mpn, fe.gate_mpn, delay);
  } else {
    md += fmt::format("**1×**: the encoder's A channel squared by the Schmitt inverter U5A ({}) and inverted back by "
                      "U5B into pin 14 (a slot sensor's edge lasts milliseconds at low speed: PC2 would count every "
                      "extra edge of a slow ramp). ",
                      r.check.spec.SupplyMaxV() <= 6.0 ? "74HC14" : "CD40106B");
  }
  if (fe.present()) {
    md += fmt::format("The encoder's outputs must swing 0 … {:g} V into U5 (an open-collector slot sensor pulled up "
                      "to VDD); tie the unused inputs of U4 and U5 to VSS and decouple each with 100 nF. ",
                      r.check.spec.pll.supply.value());
  }
  md += "PC2 acts on SIG's rising edges: more pulses per hole give it more phase samples, so the loop may be "
        "faster for the same ripple, but uneven pulses (a duty or A/B phase error) leave a ripple at the disc's "
        "own frequency. Each front end below was designed on its own SIG and scored on the same profiles and "
        "disc; the one with the lowest objective is built.\n\n";
  if (r.front_ends.size() > 1) {
    md += "| front end | topology | objective | RMSE square / triangle / chirp (m/s) | built |\n|---|---|---|---|---|\n";
    for (const FrontEndOption& o : r.front_ends) {
      std::string rmse = "-";
      if (o.scores.size() >= 3) {
        rmse = fmt::format("{:.4f} / {:.4f} / {:.4f}", o.scores[0].metrics.rmse_m_s, o.scores[1].metrics.rmse_m_s,
                           o.scores[2].metrics.rmse_m_s);
      }
      md += fmt::format("| {} | {} | {} | {} | {} |\n", ToString(o.front_end), o.feasible ? o.topology : "infeasible",
                        o.feasible ? fmt::format("{:.5f}{}", o.cost, o.cut_short ? " (global stage only)" : "") : "-",
                        rmse, o.chosen ? "**yes**" : "");
    }
    md += "\n";
    for (const FrontEndOption& o : r.front_ends) {
      if (!o.cut_short) continue;
      md += fmt::format(
          "The {} front end was not searched past the optimiser's global stage: at the global optimum its objective "
          "came out over {:g}x the best front end's before it, so it cannot plausibly win; its figure is that of "
          "the E-series set nearest the global optimum.\n\n",
          ToString(o.front_end), kSmallSignalHopeless);
    }
  }
  return md;
}

std::string ValidationSection(const DesignResult& r) {
  const Spec& s = r.check.spec;
  std::string md = "## Validation by transient simulation, against the M method\n\n";
  md += "| profile | method | holes | correlation | mean rel. error | RMSE m/s | max abs error m/s | lag s | locked |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const ScenarioResult& run : r.validation.runs) md += PaperRunRows(s, run);
  for (const ProfileScore& x : r.validation.scores) {
    bool paper = false;
    for (const ScenarioResult& run : r.validation.runs) paper = paper || run.id == x.id;
    if (paper && std::isnan(x.temperature_c)) continue;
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
  const int fine = FineEncoderHoles(s);
  const double fine_edges = fine * s.encoder.turns_per_wheel_turn;
  md += fmt::format("\nM: rising edges counted in windows of 1/adc.sample_rate_hz; {} holes is the "
                    "reference encoder of the paper's comparison ({:g} holes per wheel turn at this gearing, the "
                    "nearest to the paper's 4096){}. T: both edges timed with a 1 MHz timer, as a microcontroller "
                    "capture unit does.\n\n",
                    fine, fine_edges,
                    fine <= s.encoder.holes
                        ? fmt::format("; this robot's own encoder ({} holes) is finer still, so the reference is "
                                      "not a finer alternative here",
                                      s.encoder.holes)
                        : "");
  for (const ScenarioResult& run : r.validation.runs) {
    md += fmt::format("![{0} profile: true speed, PLL reading and M method](transient_{0}.svg)\n\n", run.profile);
    md += fmt::format("![{0} profile: error of the PLL reading and of the M method with {1} holes](error_{0}.svg)\n\n",
                      run.profile, FineEncoderHoles(s));
  }
  return md;
}

std::string ToleranceSection(const DesignResult& r) {
  const Spec& s = r.check.spec;
  const MonteCarloResult& mc = r.tolerance;
  std::string md = "## Tolerance analysis\n\n";
  const CircuitDesign& d = r.chosen.snapped;
  const std::string chip = d.trim.present()
                               ? fmt::format("the {} ±{:.0f} % part to part, trimmed out at bring-up by RV1", d.chip->part,
                                             100 * d.chip->spread_fast)
                               : fmt::format("the {} ±{:.0f} % part to part", d.chip->part, 100 * d.chip->spread_fast);
  std::string failures;
  for (const auto& [why, n] : mc.failures) failures += fmt::format("{}{} {}", failures.empty() ? "" : ", ", n, why);
  md += fmt::format("{} Monte Carlo builds, each drawn at random: resistors and capacitors uniform in their tolerance "
                    "and tempco (by dielectric), {}, its threshold shifted {:+.2f} … {:+.2f} V from its nominal {:.2f} V, bow and tempco in the "
                    "datasheet's range, supply ±{:g} %, PC2 leakage up to the datasheet maximum, a disc of its own "
                    "(hole errors drawn afresh), the temperature uniform in {} … {} °C. Each build is brought up "
                    "and calibrated at {} °C with the design's {}-point calibration, then run on the design profiles "
                    "at its temperature.\n\nYield **{:.1f} %** ({} of {} meet every requirement{}), worst RMSE {:.4g} "
                    "m/s, 95th percentile {:.4g} m/s, worst lag {:.3g} s, {} builds out of lock.\n\n",
                    mc.builds, chip, d.chip->threshold_shift_min_v, d.chip->threshold_shift_max_v,
                    d.chip->vco.CoefficientsAt(d.vdd).threshold.value(),
                    100 * s.pll.supply_tolerance, s.environment.temperature_min_c, s.environment.temperature_max_c,
                    s.environment.calibration_c, CalibrationPointCount(d.calibration), 100 * mc.yield, mc.passed,
                    mc.builds, failures.empty() ? "" : "; failures: " + failures, mc.worst_rmse_m_s, mc.p95_rmse_m_s,
                    mc.worst_lag_s, mc.unlocked_builds);
  const MonteCarloFidelity& f = mc.fidelity;
  if (f.model == "linearised" && f.kick_exact_builds > 0) {
    md += fmt::format(
        "Fidelity: every build was predicted from {} exact runs (the reference build and each part and chip "
        "quantity at the end of its range, linearised about them; each build's static transfer and temperature "
        "drift exact). The phase kick's ringing figures (damping, settling time) jump where a swing crosses the "
        "measure's thresholds and move with the disc, so no linearisation predicts them: with them the predicted "
        "requirement margin differed from the exact re-runs by up to {:.3f}. The kick profile therefore ran "
        "exactly, each on its own disc, on the {} builds that could pass and were not re-run in full; they are "
        "judged on their exact kick and their predicted other profiles. {} builds were re-run exactly to measure "
        "the rest (the 16 with the lowest predicted margin, 16 at random, the 16 lowest without the kick's "
        "ringing): the margin without the ringing (every RMSE, lag and ADC term, the kick profile's own RMSE "
        "included) differed by at most {:.3f}, the worst RMSE by {:.1f} %. Every build whose kick passes and "
        "whose other figures lie within {:.3f} (the larger of 1.5× that and 0.02) of a limit was re-run in full "
        "too. The yield counts {} builds on their own exact runs, {} on their exact kick and predicted other "
        "profiles, and the rest on predictions that fail by more than the bound.\n\n",
        f.model_runs, f.margin_difference_with_kick, f.kick_exact_builds, f.checked_builds, f.max_margin_difference,
        100 * f.max_rel_difference, f.bound, f.exact_builds, f.kick_exact_builds);
  } else if (f.model == "linearised") {
    md += fmt::format("Fidelity: every build was predicted from {} exact runs (the reference build and each part "
                      "and chip quantity at the end of its range, linearised about them; each build's static "
                      "transfer and temperature drift exact); {} builds, the worst and a random sample, were "
                      "re-run exactly: the prediction's requirement margin differed by at most {:.3f} and its "
                      "worst RMSE by {:.1f} %. Every build predicted within {:.3f} (the larger of 1.5× that and "
                      "0.02) of failing was re-run too; the yield counts {} builds on their own exact runs and the "
                      "rest on predictions that clear the requirements by more than the bound.\n\n",
                      f.model_runs, f.checked_builds, f.max_margin_difference, 100 * f.max_rel_difference, f.bound,
                      f.exact_builds);
  } else {
    md += fmt::format("Fidelity: every build ran on the exact event-driven simulator ({}).\n\n", f.reason);
  }
  md += "![Histogram of the worst RMSE per Monte Carlo build](tolerance.svg)\n\n";
  return md;
}

std::string CalibrationSection(const DesignResult& r) {
  const Spec& s = r.check.spec;
  const CircuitDesign& d = r.chosen.snapped;
  const double lsb = s.adc.vref.value() / std::ldexp(1.0, s.adc.bits);
  const double per_m_s = EncoderFrequency(s, MetresPerSecond(1.0)).value();
  std::string md = fmt::format(
      "## Calibration\n\nCalibrate with the signal generator of the bring-up rather than the wheel: for each speed "
      "below feed its SIG frequency f = {}u·n·g/(π·d) = u × {:.5g} Hz per m/s into TP4, pin 14, with JP1 still open "
      "(as in the bring-up{}) and record the mean ADC voltage; close JP1 when the table is recorded (the front end "
      "then drives pin 14: never feed the generator with JP1 closed, it would fight that output). Measure the "
      "wheel's diameter d first: the reading is only as good as it (1 % of d is 1 % of the speed).\n\n",
      Multiplier(s.pll.front_end) > 1 ? fmt::format("{}·", Multiplier(s.pll.front_end)) : "", per_m_s,
      Multiplier(s.pll.front_end) > 1
          ? fmt::format(": the {} front end makes {} pulses per hole", ToString(s.pll.front_end), Multiplier(s.pll.front_end))
          : "");
  const auto worst = fmt::format(
      "Worst static error of the calibrated reading over the speed range, on every chip the datasheets allow, at "
      "the calibration temperature ({:g} °C; the temperature section gives the drift): {:.3g} m/s (on the fitted "
      "law: {:.3g} m/s).\n\n",
      s.environment.calibration_c, r.calibration.worst_m_s, r.calibration.nominal_m_s);
  const std::string below = fmt::format(
      "Below {:g} m/s the reading means nothing (the loop cannot follow there; at standstill PC2 drives VCO_IN to "
      "0 V and the calibration's end segment reads a small negative speed): use the encoder's edges there.\n\n",
      s.motion.min_speed.value());
  if (d.calibration.table.empty()) {
    const std::vector<double> speeds = CalibrationSpeeds(s, 2);
    md += fmt::format(
        "1. Feed {:.5g} Hz ({:.3g} m/s) and record V_a; 2. feed {:.5g} Hz ({:.3g} m/s) for V_b.\n3. speed_m_s_per_v = "
        "({:.3g} − {:.3g})/(V_b − V_a), offset_v = V_a − {:.3g}/speed_m_s_per_v.\n\nModel values: speed = ({}) × "
        "{:.5f} m/s per V; from the ADC code n: speed = ({}) × {:.5f} m/s per V.\n\n",
        speeds[0] * per_m_s, speeds[0], speeds[1] * per_m_s, speeds[1], speeds[1], speeds[0], speeds[0],
        MinusOffset("V", d.calibration.offset_v, 5), d.calibration.speed_m_s_per_v,
        MinusOffset(fmt::format("(n + 0.5) × {:.6g} V", lsb), d.calibration.offset_v, 5), d.calibration.speed_m_s_per_v);
    return md + worst + below;
  }
  // A multi-point table: the VCO's bow and knee make a line miss by more than the requirement allows.
  md += fmt::format(
      "A straight line through two points would leave more than a tenth of max_error_m_s of static error on a {} "
      "that bows and kinks as the datasheets allow, so the reading is a piecewise-linear table through {} points "
      "(along the end segments beyond them); the firmware interpolates between the stored (ADC voltage, speed) "
      "pairs.\n\n| speed m/s | f on pin 14 Hz | ADC voltage (model) V | ADC code (model) |\n|---|---|---|---|\n",
      d.chip->part, d.calibration.table.size());
  for (const auto& [v, u] : d.calibration.table) {
    md += fmt::format("| {:.4g} | {:.5g} | {:.4f} | {:.0f} |\n", u, u * per_m_s, v, std::floor(v / lsb));
  }
  return md + "\n" + worst + below;
}

std::string AlternativesSection(const DesignResult& r) {
  std::string md = "## Alternatives considered\n\n| topology | cost (mean RMSE + penalties, m/s) | why it lost |\n|---|---|---|\n";
  for (const Candidate& c : r.candidates) {
    std::string why = c.topology == r.chosen.topology ? "chosen" : "higher cost";
    if (c.fidelity.hopeless) {
      why += fmt::format("; not searched past the global stage (over {:g}x the best feasible design found before "
                         "it, {}; its cost is that of the E-series set nearest the global optimum)",
                         kSmallSignalHopeless,
                         c.fidelity.small_signal ? "on both the small-signal and the exact model" : "scored exactly");
    }
    if (!c.violations.empty()) why += "; " + c.violations.front().message;
    for (const ProfileScore& sc : c.scores) {
      if (!sc.locked) {
        why += fmt::format("; out of lock on {}", sc.profile);
        break;
      }
    }
    md += fmt::format("| {} | {:.5g} | {} |\n", ToString(c.topology), c.cost, why);
  }
  md += fmt::format("| datasheet procedure ({}) | {:.5g} | the optimiser's result is never worse |\n",
                    ToString(r.hand.topology), r.hand.cost);
  if (r.alternatives.empty()) return md;
  md += "\nThe next best E-series sets (if a part of the chosen set is out of stock):\n\n"
        "| cost | comparator | parts |\n|---|---|---|\n";
  for (const Alternative& alt : r.alternatives) {
    std::string parts;
    for (const Component& c : alt.design.Components(r.check.spec)) {
      parts += fmt::format("{}{} {}", parts.empty() ? "" : ", ", c.ref, FormatSi(c.value, UnitSymbol(c)));
    }
    md += fmt::format("| {:.5g} | {} | {} |\n", alt.cost, ToString(alt.design.comparator), parts);
  }
  // A trimmed VCO makes R1·C1 splits equivalent: RV1 sets the product at bring-up, so sets that
  // differ only there score the same to rounding (a tie, kCostTie) and the one nearer the
  // continuous optimum was kept (WinnerOf).
  const auto same_but_vco = [&](const CircuitDesign& a) {
    const std::vector<Component> x = a.Components(r.check.spec), y = r.chosen.snapped.Components(r.check.spec);
    if (x.size() != y.size()) return false;
    for (size_t i = 0; i < x.size(); ++i) {
      if (x[i].ref != y[i].ref) return false;
      if (x[i].ref != "R1" && x[i].ref != "C1" && x[i].value != y[i].value) return false;
    }
    return true;
  };
  const bool equivalent = std::any_of(r.alternatives.begin(), r.alternatives.end(), [&](const Alternative& a) {
    return CostsTie(a.cost, r.chosen.cost) && same_but_vco(a.design);
  });
  if (r.chosen.snapped.trim.present() && equivalent) {
    md += "\nA set of the chosen one's cost that differs only in R1 and C1 is equivalent: RV1 sets the VCO's R1·C1 "
          "at bring-up, so either split reads the same (of sets whose costs tie the search keeps the one nearer "
          "its continuous optimum).\n";
  }
  return md;
}

}  // namespace

std::string ReportMarkdown(const DesignResult& r) {
  std::string md = Header(r) + SpecSection(r.check.spec) + WindowSection(r);
  if (!r.feasible) return md + RemediesSection(r);
  return md + CircuitSection(r) + FrontEndSection(r) + OperatingPointSection(r) + ValidationSection(r) +
         MethodTableMarkdown(r.methods, r.check.spec.encoder.holes) + LowSpeedSection(r) + StandstillSection(r) +
         TemperatureSection(r) + ToleranceSection(r) + DiscSection(r) + CalibrationSection(r) + BoardSection(r) + AlternativesSection(r);
}

}  // namespace tachopll
