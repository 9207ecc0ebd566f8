#include "report/report_board.hpp"

#include <fmt/format.h>

#include "design/board.hpp"

namespace tachopll {
namespace {

std::string OpAmpTable(const OpAmpChoice& c) {
  const OpAmpDuty& u = c.duty;
  std::string md = fmt::format(
      "**{}** — {}: supply {:.2f} … {:.2f} V, input and output {:.2f} … {:.2f} V, load {:.3g} kΩ, one ADC LSB "
      "= {:.3g} mV at its input. {}.\n\n",
      u.ref, u.role, u.rail_min_v, u.rail_max_v, u.in_min_v, u.in_max_v, 1e-3 * u.load_ohm, 1e3 * u.lsb_at_input_v,
      c.ok() ? fmt::format("Chosen: **{} ({})**, {}", c.chosen->ic.part, c.package->mpn,
                           "the first of datasheets/opamps.json's list (commodity first) that passes every check")
             : "No catalogued op-amp passes every check");
  md += "| op-amp |";
  const std::vector<OpAmpCheck>& first = c.candidates.front().checks;
  for (const OpAmpCheck& k : first) md += fmt::format(" {} |", k.name);
  md += "\n|---|";
  for (size_t i = 0; i < first.size(); ++i) md += "---|";
  md += "\n";
  for (const OpAmpCandidate& cand : c.candidates) {
    md += fmt::format("| {}{} |", cand.model->ic.part, cand.model == c.chosen ? " **(chosen)**" : "");
    for (const OpAmpCheck& k : cand.checks) md += fmt::format(" {} {} |", k.pass ? "✓" : "✗", k.text);
    md += "\n";
  }
  md += "\nFigures are the data sheets' guaranteed limits at 25 °C except where datasheets/opamps.json marks them "
        "typical or takes a conservative bound";
  md += c.ok() && !c.chosen->typical.empty() ? fmt::format(" ({}: {}).\n\n", c.chosen->ic.part, c.chosen->typical)
                                             : std::string(".\n\n");
  return md;
}

// The number of J3's pin on `net` ("?" where it has none).
std::string J3Pin(const Board& b, const std::string& net) {
  if (const BoardPart* j3 = b.Find("J3")) {
    for (const BoardPin& p : j3->pins) {
      if (p.net == net) return p.number;
    }
  }
  return "?";
}

}  // namespace

std::string BoardSection(const DesignResult& r) {
  const Board b = BuildBoard(r);
  if (b.parts.empty()) return "";
  std::string md = "## The board\n\n";
  md += "Every part is in bom.csv (KiCad's grouped convention: footprint, manufacturer, part number). Beyond the "
        "loop: a Schmitt inverter (U5) squares the encoder before pin 14 (PC2 counts every extra edge a slow slot-sensor "
        "edge would make); 100 nF at every IC and 10 µF at the supply connector; INH (pin 5) to VSS; the unused gate "
        "inputs and op-amp sections tied off; R20 and C17 at the ADC pin; JP1 between the front end and pin 14 (opened "
        "at bring-up to feed the generator into TP4); test points at pins 4, 9, 13, 14 and 1; reverse-polarity "
        "protection behind J2 (P-MOSFET Q1, drain to J2, gate to ground through R25";
  md += b.Find("D1") != nullptr ? ", zener D1 holding its gate within 10 V of the source"  : "";
  md += "; reversed, the supply is blocked; forward, the drop is the board's current x at most 135 mOhm).";
  if (const BoardPart* led = b.Find("R26")) {
    md += fmt::format(" J1 takes a bare slot sensor: {} {} sets its LED current, {} {} is its phototransistor's load "
                      "(the BOM's rationale column gives the currents and the edge time).",
                      led->ref, led->value, "R21", b.Find("R21")->value);
  }
  if (b.Find("U4") != nullptr) {
    md += fmt::format(" U4 ({}) with {}U5's spare inverters makes the front end's pulses (section SIG front end).",
                      b.Find("U4")->mpn, b.Find("R10") != nullptr ? "R10, C10 and " : "");
  }
  if (b.Find("U6") != nullptr) {
    const bool dir = b.Find("D5") != nullptr;
    md += fmt::format(" U6 (CD4538B), U7 (CD4013B), D2–D4 and R32 make MOVING for the host (section Standstill and "
                      "restart){}; J3 carries {} with the reading, ground and the host's logic supply VADC.",
                      dir ? "; U7's second flip-flop, clocked by A and reading B, makes DIR through D5, pulled up to "
                            "VADC by R33"
                          : "",
                      dir ? fmt::format("MOVING (pin {}) and DIR (pin {})", J3Pin(b, "MOVING"), J3Pin(b, "DIR")) : "it");
  }
  md += " The same board is in design.kicad_sch (KiCad 6 schematic: stock symbols, a net label on every pin) and "
        "design.net (KiCad netlist). The drawing keeps its size (scroll sideways).\n\n"
        "![The whole circuit: every part with its reference and value](schematic.svg)\n\n";
  if (!b.opamps.empty()) {
    md += "### Readout op-amps\n\n";
    for (const OpAmpChoice& c : b.opamps) md += OpAmpTable(c);
  }
  md += "### Pin tables\n\n";
  for (const BoardPart& p : b.parts) {
    if (p.ref.rfind("U", 0) != 0) continue;
    md += fmt::format("**{} {}** ({}, {})\n\n| pin | name | net |\n|---|---|---|\n", p.ref, p.value, p.mpn.empty() ? "-" : p.mpn,
                      p.footprint);
    for (const BoardPin& pin : p.pins) {
      md += fmt::format("| {} | {} | {} |\n", pin.number, pin.name, pin.net.empty() ? "open" : pin.net);
    }
    md += "\n";
  }
  md += "### Nets\n\n| net | pins |\n|---|---|\n";
  for (const auto& [net, pins] : b.Nets()) {
    std::string list;
    for (const auto& [ref, pin] : pins) list += fmt::format("{}{}.{}", list.empty() ? "" : ", ", ref, pin);
    md += fmt::format("| {} | {} |\n", net, list);
  }
  return md + "\n";
}

}  // namespace tachopll
