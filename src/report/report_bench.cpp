#include "report/report_bench.hpp"

#include <fmt/format.h>

#include <cmath>

#include "design/board.hpp"
#include "design/calibration.hpp"
#include "design/requirements.hpp"
#include "design/standstill.hpp"
#include "design/vco_range.hpp"
#include "sim/experiment.hpp"
#include "sim/metrics.hpp"
#include "units/engineering_notation.hpp"

namespace tachopll {
namespace {

// `text` with its first letter upper-case (a sentence from a message that starts mid-sentence).
std::string Capitalised(std::string text) {
  if (!text.empty() && text[0] >= 'a' && text[0] <= 'z') text[0] = static_cast<char>(text[0] - 'a' + 'A');
  return text;
}


// The logic inputs on pin 14's net besides the PLL's own (the standstill detector's), as
// "U6 pin 4 and U7 pin 3"; empty when there are none.
std::string OtherSigInputs(const DesignResult& r) {
  const Board board = BuildBoard(r);
  std::vector<std::string> out;
  for (const auto& [net, pins] : board.Nets()) {
    bool pin14 = false;
    for (const auto& [ref, number] : pins) pin14 = pin14 || (ref == "U1" && number == "14");
    if (!pin14) continue;
    for (const auto& [ref, number] : pins) {
      if (ref != "U1" && ref.rfind("U", 0) == 0) out.push_back(fmt::format("{} pin {}", ref, number));
    }
  }
  std::string text;
  for (size_t i = 0; i < out.size(); ++i) text += (i == 0 ? "" : i + 1 == out.size() ? " and " : ", ") + out[i];
  return text;
}

// The monostable's pulse-width band as datasheets/logic.json gives it.
std::string MonostableBand() {
  const PulseWidthLaw& law = MonostableLaw();
  std::string points;
  for (size_t i = 0; i < law.points.size(); ++i) {
    const PulseWidthPoint& p = law.points[i];
    points += fmt::format("{}{:.2f} … {:.2f}{} at {}", i == 0 ? "" : ", ", p.min_ratio, p.max_ratio,
                          i == 0 ? " × R·C" : "", FormatSi(p.cx_f, "F"));
  }
  return fmt::format("PW = R_X·C_X within the band the data sheet gives at each C_X ({}, {}: the limits at 5, 10 and "
                     "15 V and 25 °C, taken as they are at this board's VDD; between the points linear in log C_X), "
                     "widened by R's and C's tolerances and the chip's typical ±{:.0f} % over temperature.",
                     law.source + " in datasheets/logic.json", points, 100 * law.temperature_error);
}

// What drives pin 14 on the board: the encoder, or the front end's XOR output.
std::string SigDriver(const Spec& s) {
  return Multiplier(s.pll.front_end) > 1 ? "the front end's output (U4)" : "the Schmitt trigger's output (U5B)";
}

// What the bench reads with a generator on pin 14 at both ends of the SIG range, with the
// range the Monte Carlo's builds span: a reading outside it is a wrong part or a wiring fault.
// The first step on a new board: power it from a current-limited supply and check Q1 (the
// reverse protection), with what each connector must carry.
std::string PowerUpCheck(const DesignResult& r) {
  const Spec& s = r.check.spec;
  const Board board = BuildBoard(r);
  if (board.parts.empty()) return "";
  const bool u3 = board.Find("U3") != nullptr;
  const std::string q1 = board.Find("Q1") != nullptr
                             ? "Q1 (reverse protection) must drop under 10 mV from J2 pin 1 to VDD (C11 at U1); with the "
                               "supply reversed VDD stays at 0 V. The protection holds while J2 is the only path to "
                               "ground: a host on J3 that shares the battery's negative makes a return path of its own."
                             : "The board has no reverse protection at this supply (beyond Q1's rating): check the "
                               "polarity before switching on.";
  std::string md = fmt::format(
      "Power-up first, from a current-limited supply (20 mA, the encoder unplugged): {:g} V into J2 (pin 1 +, pin 2 "
      "ground){}. {} J1 pin {} carries VDD to the encoder: a 5 V encoder on a higher VDD needs its own supply and a "
      "level shifter.\n\n",
      s.pll.supply.value(),
      u3 ? fmt::format(", and the ADC's supply ({:g} V) into J3 pin 3 with ground on J3 pin 2 (U3 runs from it; "
                       "without it the ADC pin reads 0 V)",
                       s.adc.vref.value())
         : "",
      q1, [&] {
        const BoardPart* j1 = board.Find("J1");
        for (const BoardPin& p : j1 ? j1->pins : std::vector<BoardPin>{}) {
          if (p.net == "VDD") return p.number;
        }
        return std::string("-");
      }());
  if (board.Find("R26") != nullptr) {
    md.erase(md.rfind(" J1 pin"));
    md += " J1 feeds the slot sensor's LED through R26 (R27); its phototransistor pulls ENC_A (ENC_B) low when lit.\n\n";
  }
  return md;
}

std::string BringUpChecks(const DesignResult& r) {
  const BringUpBands& b = r.bring_up;
  if (b.builds == 0) return "";
  const Spec& s = r.check.spec;
  auto band = [](const BringUpFigure& f) { return fmt::format("{:.3f} V ({:.3f} … {:.3f} V)", f.nominal, f.lo, f.hi); };
  std::string md;
  md += fmt::format(
      "Checks at bring-up{}: open JP1 and feed the generator into TP4 (pin 14; 0 … {:g} V square wave). Expected: "
      "the nominal board, and in brackets the range of {} Monte Carlo builds at {} °C (every part at its tolerance, "
      "the chip's spread, knee and bow, the supply{}). A reading outside the range is a wrong part "
      "or a wiring fault.\n\n"
      "| generator on pin 14 | pin 4 (counter) | pin 1 (scope) | pin 13 (scope) | VCO_IN, pin 9 (DMM) | ADC pin, J3 (DMM) |\n"
      "|---|---|---|---|---|---|\n",
      r.chosen.snapped.trim.present() ? ", after the trim" : " (no trimmer: right after power-up)", s.pll.supply.value(),
      b.builds, s.environment.calibration_c,
      r.chosen.snapped.trim.present() ? "; RV1 set to anywhere within the trim's tolerance above" : "");
  const char* lock = "high, short low pulses at the edges (locked)";
  const char* pc = "3-state, short pulses at SIG's rising edges";
  md += fmt::format("| {} (lowest speed) | {} | {} | {} | {} | {} |\n", FormatSi(b.f_min_hz, "Hz"),
                    FormatSi(b.f_min_hz, "Hz"), lock, pc, band(b.vco_in_min), band(b.adc_min));
  md += fmt::format("| {} (top speed) | {} | {} | {} | {} | {} |\n\n", FormatSi(b.f_max_hz, "Hz"),
                    FormatSi(b.f_max_hz, "Hz"), lock, pc, band(b.vco_in_max), band(b.adc_max));
  // A reference error scales the ADC's code: the calibration's speed at the code the board gives
  // at each end of the range, read against a reference 1 % low (the code 1 % high). The reading's
  // offset (VCO_IN at zero speed is not 0 V) makes it more than 1 % of the speed.
  const CircuitDesign& d = r.chosen.snapped;
  auto ref_error = [&](MetresPerSecond u) { return d.calibration.Speed(1.01 * LockedReadoutVoltage(s, d, u)) - u.value(); };
  md += fmt::format(
      "The ADC reads the voltage against its own reference: keep that reference as steady as the reading must be "
      "(a reference 1 % low reads {:+.4f} m/s at {} m/s and {:+.4f} m/s at {} m/s: more than 1 % of the speed, "
      "since the reading does not start at 0 V), or calibrate against it. Keep JP1 open for what follows.\n\n",
      ref_error(s.motion.max_speed), s.motion.max_speed.value(), ref_error(s.motion.min_speed),
      s.motion.min_speed.value());
  if (r.standstill.present) {
    const StandstillDesign& ss = r.standstill;
    md += fmt::format(
        "Standstill detector (TP7, MOVING; scope with TP4). With JP1 open the generator also drives U6 and U7: use a "
        "DC-coupled 0 … VDD square wave here, as for the trim. At {} MOVING is high. Stop "
        "the generator by setting it to 0 V DC, or disconnect it and then clip TP4 to TP6 (clipping with the generator "
        "still on shorts its output; an output switched off floats and can make a false edge): MOVING falls {} ({} … {}) after the last rising edge. Start it again: MOVING stays low for the "
        "first interval and then for T_b = {} ({} … {}). If MOVING never rises, probe U7 pin 1 (the rate check: high "
        "after the second edge), U6 pins 6 and 9, and R32 with VADC on J3 pin 3; if it never falls, U6 pin 6 (Q_a) "
        "and D2.\n\n",
        FormatSi(b.f_min_hz, "Hz"), FormatSi(ss.timeout.nominal_s, "s"), FormatSi(ss.timeout.min_s, "s"),
        FormatSi(ss.timeout.max_s, "s"), FormatSi(ss.holdoff.nominal_s, "s"), FormatSi(ss.holdoff.min_s, "s"),
        FormatSi(ss.holdoff.max_s, "s"));
    if (r.direction.present) {
      md += "Direction (J3 pin 5, DIR), last, after the calibration: with JP1 closed and the encoder connected (the "
            "generator removed), turn the wheel forward by hand: DIR "
            "is high; backward: low. Forward is the way B lags A; on the mirrored wheel of a differential drive swap A "
            "and B at J1 (or invert the sign in the host).\n\n";
    }
  }
  return md;
}

}  // namespace

std::string OperatingPointSection(const DesignResult& r) {
  const Spec& s = r.check.spec;
  const CircuitDesign& d = r.chosen.snapped;
  const VcoConditions cond = ConditionsFor(s, *d.chip, d.trim.present());
  const VcoOperatingRange op = OperatingRange(*d.chip, cond, r.check.window, d.vco);
  const auto [lo, hi] = UsableSpan(*d.chip, cond);
  double adc_max = 0.0;
  for (const ProfileScore& x : r.validation.scores) adc_max = std::max(adc_max, x.adc_in_max_v);
  const double vt0 = d.chip->vco.CoefficientsAt(d.vdd).threshold.value();  // the nominal knee
  std::string md = "## Operating point and bring-up\n\n";
  md += fmt::format(
      "VCO_IN over the speed range at every corner ({} … {} °C, supply ±{:g} %, the {}'s threshold {:.2f} … "
      "{:.2f} V and bow ±{:.1f} %{}): {:.2f} V at {} m/s ({}) to {:.2f} V at {} m/s ({}), inside the "
      "usable {:.2f} … {:.2f} V at the low supply ({}, vco.usable_input_v).\n\n",
      s.environment.temperature_min_c, s.environment.temperature_max_c, 100 * s.pll.supply_tolerance, d.chip->part,
      vt0 + cond.threshold_shift_min_v, vt0 + cond.threshold_shift_max_v, 100 * cond.bow,
      d.trim.present() ? ", after the trim"
                       : fmt::format(", the chip ±{:.0f} % part to part", 100 * std::max(cond.spread_fast, cond.spread_slow)),
      op.v_min, s.motion.min_speed.value(), op.v_min_corner, op.v_max, s.motion.max_speed.value(), op.v_max_corner,
      lo, hi, d.chip->datasheet);
  if (d.trim.present()) {
    // OperatingRange varies the threshold, bow and supply around the nominal R1 after the trim:
    // a bound the design keeps, looser than the trimmed board (whose trim takes those out at f_emax).
    md += fmt::format("This range is the design's bound: it does not credit the trim with taking out the threshold, "
                      "the bow and the supply at the top speed, where a trimmed board reads {:.3f} V ± the trim's "
                      "tolerance at {} °C (the bring-up table below) and moves only with temperature.\n\n",
                      d.trim.target_v.value(), s.environment.calibration_c);
  }
  if (d.chip->family == "4000B" && op.v_min < 0.2 * d.vdd.value()) {
    md += fmt::format("At the lowest speed VCO_IN sits below 20 % of VDD ({:.2f} V < {:.2f} V), where the 4000B's curve "
                      "is known to leave its line (Flind; ON specifies linearity only from 2.5 V): the model draws the "
                      "knee's threshold and the bow there, and the multi-point calibration measures the board's own "
                      "curve at bring-up.\n\n",
                      op.v_min, 0.2 * d.vdd.value());
  }
  md += fmt::format("The ADC input peaks at {:.3f} V over the validation runs (ADC reference {:g} V{}).\n\n", adc_max,
                    s.adc.vref.value(),
                    s.pll.supply > s.adc.vref ? "; the readout divider scales VCO_IN into it and the output buffer, "
                                                "on the ADC's supply, cannot drive past its rail"
                                              : "");
  // Over-speed (a wheel spinning free off the ground, a slope): the nominal board follows up to
  // the VCO's top, VCO_IN at VDD; faster, PC2 holds VCO_IN at VDD and the reading stops rising.
  {
    const VcoCurve vco = d.Vco();
    const double per_hz = s.motion.max_speed.value() / r.check.window.f_emax.value();  // m/s per SIG Hz
    const double at_usable = vco.FrequencyHz(hi) * per_hz, at_top = vco.FrequencyHz(d.vdd.value()) * per_hz;
    md += fmt::format(
        "Above the top speed (a wheel spinning free off the ground, a slope): the nominal board's VCO_IN leaves the "
        "usable range ({:.2f} V) at {:.3g} m/s and reaches VDD at {:.3g} m/s; faster, the VCO cannot follow, PC2 "
        "holds VCO_IN at VDD and the ADC reads {:.2f} V. Readings above the calibration's top point ({:g} m/s) are "
        "extrapolated outside the datasheet's range: take them as \"at least {:g} m/s\".\n\n",
        hi, at_usable, at_top, LockedReadoutVoltage(s, d, MetresPerSecond(1e3)), s.motion.max_speed.value(),
        s.motion.max_speed.value());
  }
  md += PowerUpCheck(r);
  if (!d.trim.present()) return md + BringUpChecks(r);
  // The trimmer's setting resolution leaves trim_residual of f: ΔV = residual·(V − V_t), the
  // largest at the lowest threshold a chip may have (the bring-up table's band uses the same).
  const double vt = d.chip->vco.CoefficientsAt(d.vdd).threshold.value() + cond.threshold_shift_min_v;
  const double dv = cond.trim_residual * std::max(d.trim.target_v.value() - vt, 0.1);
  const double preset = d.vco.r1.value() - d.trim.fixed.value();
  double k = 1.0;
  for (const PostFilterStage& p : d.filter.post) k *= p.Gain();
  const std::string others = OtherSigInputs(r);
  md += fmt::format(
      "Bring-up, before the calibration (RV1 takes out the {}'s ±{:.0f} % part-to-part spread and the R1 and C1 "
      "tolerances):\n\n"
      "1. RV1 is wired as a rheostat in series with R1 (its wiper, pin 2, tied to pin 3 and ground on the board): "
      "preset it to {} measured from pin 1 to pin 2 (the nominal chip's setting) before soldering it in (in "
      "circuit the meter also sees R1 and U1 pin 11's protection diodes into the unpowered supply and reads low).\n"
      "2. Power the board at {:g} V from a regulator (as in the power-up check above). Open JP1 (it joins {} to pin 14) and feed a {:.5g} Hz square "
      "wave into TP4 (pin 14): 0 to {:g} V DC-coupled (the 4000B reads ≤ 30 % of VDD as 0 and ≥ 70 % as 1{}).\n"
      "3. Let the loop settle (a second or two), then turn RV1 until VCO_IN reads {:.3f} V ± {:.0f} mV{} on a "
      "DMM (its average: pin 9 carries the comparator's pulses through R4). More resistance raises VCO_IN.\n"
      "4. Check the table below, the standstill detector and the calibration (below), all with JP1 still open and "
      "the generator on TP4; close JP1 last ({} drives pin 14 again; a generator on TP4 with JP1 closed fights "
      "that output).\n\n",
      d.chip->part, 100 * std::max(d.chip->spread_fast, d.chip->spread_slow), FormatSi(preset, "\xCE\xA9"),
      s.pll.supply.value(), SigDriver(s), d.trim.target_hz.value(), s.pll.supply.value(),
      // Pin 14 biases itself and takes a small AC-coupled signal; the standstill detector's inputs on
      // the same net (U6 +TR, U7 CLK) do not, and would sit at the bias between the thresholds.
      !others.empty() ? fmt::format("; not AC-coupled: with JP1 open TP4 also drives {}, which have no bias of "
                                    "their own and would sit between their thresholds",
                                    others)
                      : fmt::format("; or through a 1 µF film capacitor at 1.1 V p-p or more: pin 14's "
                                    "self-biasing amplifier, onsemi's worst sensitivity at 15 V"),
      d.trim.target_v.value(),
      1e3 * dv, k < 1.0 ? fmt::format(" (U2 pin 1, BUF, reads the same), {:.3f} V at the ADC input", k * d.trim.target_v.value()) : "",
      SigDriver(s));
  md += BringUpChecks(r);
  // How much a supply that moves after the calibration moves the reading (VDD must be regulated).
  CircuitDesign moved = d;
  moved.vdd = d.vdd * 1.01;
  const double top = s.motion.max_speed.value(), low = s.motion.min_speed.value();
  const double at_top = d.calibration.Speed(LockedReadoutVoltage(s, moved, s.motion.max_speed)) - top;
  const double at_low = d.calibration.Speed(LockedReadoutVoltage(s, moved, s.motion.min_speed)) - low;
  md += fmt::format("The supply must be regulated: a 1 % change of VDD after the calibration moves the reading by "
                    "{:+.4f} m/s at {} m/s and {:+.4f} m/s at {} m/s (the VCO's gain scales with VDD).\n\n",
                    at_top, top, at_low, low);
  return md;
}

std::string TemperatureSection(const DesignResult& r) {
  const Spec& s = r.check.spec;
  const ChipModel& chip = *r.chosen.snapped.chip;
  const double vdd = r.chosen.snapped.vdd.value();
  std::string md = "## Temperature\n\n";
  md += fmt::format(
      "Calibrated at {} °C and run at the ends of the spec's range: the {}'s VCO drifts {:+.3f} … {:+.3f} %/°C at "
      "{:g} V ({}), taken at its worst sign at each end; the resistors and capacitors by their own tempco "
      "(datasheets/passives.json).\n\n| profile | RMSE at {} °C | at {} °C | at {} °C |\n|---|---|---|---|\n",
      s.environment.calibration_c, chip.part, 100 * chip.tempco_min(vdd), 100 * chip.tempco_max(vdd), vdd,
      chip.tempco_source, s.environment.calibration_c, s.environment.temperature_min_c,
      s.environment.temperature_max_c);
  for (const ProfileScore& base : r.validation.scores) {
    if (!std::isnan(base.temperature_c)) continue;
    const ProfileScore *cold = nullptr, *hot = nullptr;
    for (const ProfileScore& x : r.validation.scores) {
      if (x.id != base.id || std::isnan(x.temperature_c)) continue;
      (x.temperature_c < s.environment.calibration_c ? cold : hot) = &x;
    }
    if (cold == nullptr && hot == nullptr) continue;
    const auto cell = [](const ProfileScore* x) { return x ? fmt::format("{:.4f} m/s", x->metrics.rmse_m_s) : "-"; };
    md += fmt::format("| {} | {:.4f} m/s | {} | {} |\n", base.profile, base.metrics.rmse_m_s, cell(cold), cell(hot));
  }
  return md + fmt::format("\nrequirements.max_error_m_s is {:g} m/s at every temperature.\n\n",
                          s.requirements.max_error.value());
}

std::string StandstillSection(const DesignResult& r) {
  const StandstillDesign& d = r.standstill;
  if (!d.present && d.message.empty()) return "";
  std::string md =
      "## Standstill and restart\n\nBelow the lowest speed the PLL cannot track (PC2 drives VCO_IN to 0 V when SIG stops, and "
      "the first edges after a stop come too far apart for the loop), so the board tells the host when the reading "
      "means nothing: **MOVING** (J3) is high while the wheel turns fast enough, and the host does not use the reading "
      "while it is low. U6 (CD4538B) half A is retriggered by every SIG rising edge and stays high for T_a = R30·C30 after the "
      "last one; U7 (CD4013B) samples it at each SIG rising edge, so it is high only when the last interval was shorter "
      "than T_a (the speed is back above the threshold, not just one edge after a stop); U6 half B holds MOVING low for "
      "T_b = R31·C31 after that, while the loop settles. D2–D4 and R32 AND the three into MOVING at the host's logic "
      "supply (VADC); C32 and R34 reset U7 at power-up, so that MOVING waits for the rate check and the hold-off. ";
  md += MonostableBand() + "\n\n";
  if (!d.present) return md + d.message + "\n\n";
  md += fmt::format(
      "| monostable | R | C | nominal | range: chip × R·C, then ± {:.0f} % (R, C, temperature) | the shortest reaches |\n"
      "|---|---|---|---|---|---|\n"
      "| timeout T_a (R30, C30) | {} | {} | {} | {} … {} ({:.3f} … {:.3f}) | {:.2f} × the longest SIG interval at the "
      "lowest speed, {} (hold-min-speed, this disc) |\n"
      "| hold-off T_b (R31, C31) | {} | {} | {} | {} … {} ({:.3f} … {:.3f}) | {} |\n\n",
      100 * d.tolerance, FormatPartValue(d.timeout.r.value(), true), FormatPartValue(d.timeout.c.value(), false),
      FormatSi(d.timeout.nominal_s, "s"), FormatSi(d.timeout.min_s, "s"), FormatSi(d.timeout.max_s, "s"),
      d.timeout.chip_min_ratio, d.timeout.chip_max_ratio, kTimeoutMargin, FormatSi(d.longest_interval_s, "s"),
      FormatPartValue(d.holdoff.r.value(), true), FormatPartValue(d.holdoff.c.value(), false),
      FormatSi(d.holdoff.nominal_s, "s"), FormatSi(d.holdoff.min_s, "s"), FormatSi(d.holdoff.max_s, "s"),
      d.holdoff.chip_min_ratio, d.holdoff.chip_max_ratio,
      // The larger of the two sets the target (standstill.cpp), which the shortest pulse the chip and
      // the tolerances allow must still reach; then the next RC up.
      kHoldoffMargin * d.settle_s >= 2.0 * d.longest_interval_s
          ? fmt::format("{:.2f} × the reading's settling once the rate check passes, {} (more than two intervals, "
                        "{})",
                        kHoldoffMargin, FormatSi(d.settle_s, "s"), FormatSi(2.0 * d.longest_interval_s, "s"))
          : d.settle_s <= 0.0
                ? fmt::format("two of the longest SIG intervals, {} (the reading has already settled when the rate "
                              "check passes)",
                              FormatSi(2.0 * d.longest_interval_s, "s"))
                : fmt::format("two of the longest SIG intervals, {} (more than {:.2f} × the reading's settling once "
                              "the rate check passes, {})",
                              FormatSi(2.0 * d.longest_interval_s, "s"), kHoldoffMargin, FormatSi(d.settle_s, "s")));
  md += fmt::format(
      "The `stop` run (the wheel decelerates to rest at {:.3g} s, restarts at {:.3g} s) and the `reverse` run, each "
      "figure the worst over their stops, at its worst tolerance corner:\n\n| check | result | limit |\n|---|---|---|\n"
      "| MOVING low, relative to the wheel coming to rest (longest T_a) | {} | ≤ {} after (two periods of the disc's "
      "channel A at the lowest speed, {}) |\n"
      "| MOVING back after the restart (shortest T_a, longest T_b) | {} | ≤ {:g} s |\n"
      "| reading above the true speed while MOVING | {:.3g} m/s | ≤ {:g} m/s |\n"
      "| the same without the hold-off | {:.3g} m/s | |\n| the same with a bare edge timeout (no U7) | {:.3g} m/s | |\n\n"
      "{}.\n\n",
      d.stop_at_s, d.restart_at_s,
      d.time_to_zero_s < 0 ? fmt::format("{} before", FormatSi(-d.time_to_zero_s, "s"))
                           : fmt::format("{} after", FormatSi(d.time_to_zero_s, "s")),
      FormatSi(d.time_to_zero_limit_s, "s"), FormatSi(d.f_emin_hz, "Hz"), std::isfinite(d.reacquire_s) ? FormatSi(d.reacquire_s, "s") : "never",
      kReacquireLimitS, d.peak_excess_m_s, kPeakExcessLimitMps, d.ungated_peak_excess_m_s, d.bare_peak_excess_m_s,
      d.meets ? "All three limits are met" : "**Not met**: " + d.message);
  md += "The stop and the `reverse` run (forward, stop, backward at the same speed, stop, forward) both size the "
        "hold-off and are both checked: the second restart, after the backward leg, is the slower one. These three "
        "limits are tachopll's targets for a stop (issue 14), not keys of the spec: a miss is a warning and the verdict "
        "above stands. The return time is the loop's settling after a long standstill (T_b masks it); a faster loop "
        "shortens it.\n\n";
  // What MOVING low means: the rate check passes once an interval is shorter than T_a, i.e.
  // above v_min × (the longest interval at v_min) / T_a.
  const double vmin = r.check.spec.motion.min_speed.value();
  md += fmt::format(
      "MOVING low does not mean stopped: it falls once the intervals grow past T_a, below about {:.3g} … {:.3g} m/s "
      "(over T_a's tolerance; the reading is specified from {:g} m/s), and stays low through the restart until the "
      "loop has settled. While it is low, count the encoder's edges in the host (the M method) for odometry and the "
      "speed controller rather than taking the speed as zero.\n\n",
      vmin * d.longest_interval_s / d.timeout.max_s, vmin * d.longest_interval_s / d.timeout.min_s, vmin);
  if (r.direction.present) {
    const DirectionCheck& dir = r.direction;
    md += fmt::format(
        "**Direction** (two-channel encoder): U7's second flip-flop stores B at A's falling edges (clocked by U5A's "
        "output, D from U5D), and DIR = /Q (J3, through D5 and R33 at VADC) is high forward: B lags A by a quarter "
        "cycle forward, so A falls inside B's high half, and inside its low half backward. The host reads "
        "+speed or -speed while MOVING is high. {}{}.\n\n",
        Capitalised(dir.message), dir.meets ? "" : " (**not met**)");
  }
  return md;
}

std::string LowSpeedSection(const DesignResult& r) {
  const Spec& s = r.check.spec;
  const std::vector<ProfileScore>& v = r.validation.scores;
  const ProfileScore* slow = FindScore(v, ProfileId::kStepMinSpeed);
  const ProfileScore* mid = FindScore(v, ProfileId::kStep);
  const ProfileScore* kick = FindScore(v, ProfileId::kPhaseKickMinSpeed);
  std::string md = fmt::format(
      "## Low-speed dynamics\n\nPC2 compares phases once per SIG period (per hole × the front end's pulses), so the loop is weakest at the lowest "
      "speed ({} at {} m/s): its gain falls with the VCO's slope there and each correction waits a period.\n\n",
      FormatSi(r.check.window.f_emin.value(), "Hz"), s.motion.min_speed.value());
  if (slow != nullptr && mid != nullptr) {
    md += fmt::format(
        "| step | RMSE m/s | max abs error m/s | lag s |\n|---|---|---|---|\n| {} → {} m/s (step-min-speed) | "
        "{:.4f} | {:.4f} | {:.4f} |\n| across the range (step) | {:.4f} | {:.4f} | {:.4f} |\n\n",
        s.motion.min_speed.value(), 2 * s.motion.min_speed.value(), slow->metrics.rmse_m_s,
        slow->metrics.max_abs_error_m_s, slow->metrics.lag_s, mid->metrics.rmse_m_s, mid->metrics.max_abs_error_m_s,
        mid->metrics.lag_s);
  }
  if (kick != nullptr && kick->ringing.kicked) {
    const Ringing& k = kick->ringing;
    const bool harmless = k.peak_m_s <= 0.25 * s.requirements.max_error.value();
    const std::string limit = fmt::format("{:.3f} s", KickSettleLimitS(k.input_hz, s.requirements.max_lag.value()));
    const std::string most =
        fmt::format("{:.3f} s", KickDenseSpan(0.0, kKickCycles, k.input_hz, s.requirements.max_lag.value()).until_s);
    const std::string read =
        k.read_s > 0
            ? fmt::format("The response is read for {:.3f} s after the kick (at most {}: {:g} settle limits plus the "
                          "kick's shift and two SIG periods; less where the run ends sooner). A swing that begins "
                          "later is not seen. A reading still outside its band then counts as never settling, as any "
                          "settling past twice the limit does for the optimiser and the Monte Carlo.",
                          k.read_s, most, kKickReadLimits)
            : std::string("No reading followed the kick before the run ended, so its response was not read.");
    md += fmt::format(
        "A quarter-cycle phase kick of the disc at {} m/s (a bump, a slipping wheel): averaged over one SIG period "
        "(the comparator's ripple removed; the validation table's max abs error includes it) the reading deviates by "
        "{:.4f} m/s at most, settles in {} and swings with an effective damping ratio of {:.2f} ({}). This is the "
        "large-signal response of the sampled loop where PC2 acts least often, which the linear ζ {:.2f} of the "
        "circuit section does not describe. Requirement: harmless below a quarter of max_error_m_s ({:.4f} m/s), "
        "otherwise ζ ≥ {:g} and settling within the longer of {:g} SIG periods and 2 × max_lag_s ({} here). {}\n\n",
        s.motion.min_speed.value(), k.peak_m_s, k.settle_s >= 0 ? fmt::format("{:.3f} s", k.settle_s) : "never",
        k.damping, harmless ? "harmless" : (KickOk(s, k) ? "met" : "NOT met"), r.chosen.loop.damping_ratio,
        0.25 * s.requirements.max_error.value(), kMinKickDamping, kMaxKickSettleCycles, limit, read);
  }
  return md;
}

std::string DiscSection(const DesignResult& r) {
  const Spec& s = r.check.spec;
  std::string md = fmt::format(
      "## Disc sensitivity\n\nThe chosen parts on discs whose holes sit off their nominal angle by the RMS error "
      "below (each hole's error drawn once: the pattern repeats every turn of the disc, in the reading at the "
      "turn rate and its harmonics). The spec's disc: {:g} rad.\n\n"
      "| hole error rad | of the hole pitch | RMSE at the lowest speed held m/s | worst RMSE m/s | on | meets the "
      "requirements |\n|---|---|---|---|---|---|\n",
      s.encoder.hole_position_error_rad);
  for (const DiscPoint& p : r.disc.points) {
    md += fmt::format("| {:.3g}{} | {:.2f} % | {:.4f} | {:.4f} | {} | {} |\n", p.hole_error_rad,
                      std::abs(p.hole_error_rad - s.encoder.hole_position_error_rad) < 1e-15 ? " (spec)" : "",
                      100 * p.pitch_fraction, p.hold_min_rmse_m_s, p.worst_rmse_m_s, p.worst_profile,
                      p.meets ? "yes" : "no");
  }
  md += r.disc.largest_ok_rad > 0
            ? fmt::format("\nUp to {:.3g} rad RMS ({:.2f} % of the pitch) the design meets the requirements on every "
                          "design profile.\n\n",
                          r.disc.largest_ok_rad, 100 * r.disc.largest_ok_rad / (2 * kPi / s.encoder.holes))
            : std::string("\nNot even a perfect disc meets the requirements on every design profile.\n\n");
  return md;
}

}  // namespace tachopll
