#include "design/board.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "chips/ic_catalog.hpp"
#include "chips/passive_library.hpp"
#include "design/sensor_interface.hpp"
#include "design/sig_front_end.hpp"
#include "units/engineering_notation.hpp"

namespace tachopll {
namespace {

// ---- Ordering codes (the schemes and their sources: datasheets/passives.json "ordering") ----

// Vishay MRS25: three significant digits and a multiplier digit (1002 = 10 kΩ, 4999 = 49.9 Ω).
std::string Mrs25Code(double ohm) {
  int e = static_cast<int>(std::floor(std::log10(ohm) + 1e-9)) - 2;
  double m = std::round(ohm / std::pow(10.0, e));
  if (m >= 1000) {
    m /= 10;
    ++e;
  }
  const int digit = e >= 0 ? e : 10 + e;  // 9 = ×0.1, 8 = ×0.01
  return fmt::format("{:03.0f}{}", m, digit);
}

// Yageo RC: the value with R/K/M as its decimal point (470R, 6K2, 240K, 1M).
std::string YageoCode(double ohm) {
  const char* letter = "R";
  double v = ohm;
  if (ohm >= 1e6) {
    letter = "M";
    v = ohm / 1e6;
  } else if (ohm >= 1e3) {
    letter = "K";
    v = ohm / 1e3;
  }
  std::string s = fmt::format("{:.3g}", v);
  const size_t dot = s.find('.');
  if (dot == std::string::npos) return s + letter;
  return s.substr(0, dot) + letter + s.substr(dot + 1);
}

// Three-digit EIA code: two significant digits and the number of zeros, in pF (ohms for
// trimmers): 183 = 18 nF, 504 = 500 kΩ.
std::string EiaCode(double x) {
  int zeros = static_cast<int>(std::floor(std::log10(x) + 1e-9)) - 1;
  double m = std::round(x / std::pow(10.0, zeros));
  if (m >= 100) {
    m /= 10;
    ++zeros;
  }
  return fmt::format("{:02.0f}{}", m, std::max(zeros, 0));
}

std::string Percent(double t) { return t > 0 ? fmt::format("{:g}%", 100 * t) : ""; }

BoardPart TwoPin(std::string ref, std::string value, const std::string& a, const std::string& b) {
  BoardPart p;
  p.ref = std::move(ref);
  p.value = std::move(value);
  p.pins = {{"1", "~", a}, {"2", "~", b}};
  p.symbol = p.ref[0] == 'R' ? "Device:R" : "Device:C";
  return p;
}

void OrderResistor(BoardPart& p, double ohm, double tolerance, bool smd) {
  const ResistorTechnology& t = PassiveLibrary::Builtin().Resistors(smd);
  p.tolerance = Percent(tolerance);
  if (smd) {
    p.footprint = "Resistor_SMD:R_0805_2012Metric";
    p.manufacturer = "Yageo";
    p.mpn = fmt::format("RC0805FR-07{}L", YageoCode(ohm));
    p.datasheet = "Yageo RC series (RC_L) data sheet";
    p.voltage = "150V";
  } else {
    p.footprint = "Resistor_THT:R_Axial_DIN0207_L6.3mm_D2.5mm_P10.16mm_Horizontal";
    p.manufacturer = "Vishay";
    p.mpn = fmt::format("MRS25000C{}FC100", Mrs25Code(ohm));
    p.datasheet = "Vishay BCcomponents MRS16/MRS25, document 28724";
    p.voltage = "350V";
  }
  p.description = fmt::format("resistor, {}, {}, +/-{:g} ppm/degC", t.name, smd ? "0805" : "0207 axial", t.tempco_ppm);
}

// A value its series does not stock (a design read back from a file): said on the row, since
// WIMA makes it only on request.
std::string ToOrder(double farad, const Dielectric* d) {
  if (d == nullptr || !d->stock_series || InSeries(farad, *d->stock_series)) return "";
  return fmt::format("; not in WIMA's standard {} range: an E12 step, on request from WIMA", ToString(*d->stock_series));
}

// A capacitor of the loop or readout: the dielectric the passive table gives its role.
void OrderCapacitor(BoardPart& p, double farad, const Dielectric* d, double tolerance, bool smd, const char* why) {
  p.tolerance = Percent(tolerance);
  if (d == nullptr) {
    p.description = "capacitor (no allowed dielectric is sold at this value: see datasheets/passives.json)";
    return;
  }
  p.dielectric = d->name;
  const std::string code = EiaCode(farad * 1e12);
  const char tol = tolerance <= 0.02 ? 'G' : tolerance <= 0.05 ? 'J' : 'K';
  const std::string tc = fmt::format("{:+g} ... {:+g} ppm/degC", d->tempco_min_ppm, d->tempco_max_ppm);
  if (d->name == "C0G") {
    p.voltage = "50V";
    p.manufacturer = "KEMET";
    if (smd) {
      const bool small = farad <= 22e-9 * (1 + 1e-9);
      p.footprint = small ? "Capacitor_SMD:C_0805_2012Metric" : "Capacitor_SMD:C_1206_3216Metric";
      p.mpn = fmt::format("C{}C{}{}5GACTU", small ? "0805" : "1206", code, tol);
      p.datasheet = "KEMET C0G SMD (KEM_C1003)";
    } else {
      p.footprint = "Capacitor_THT:C_Rect_L7.0mm_W3.5mm_P5.00mm";  // Goldmax C322: ~5.1 x 3.2 mm body, 5.08 mm leads
      p.mpn = fmt::format("C322C{}{}5G5TA", code, tol);
      p.datasheet = "KEMET Goldmax 300 C0G radial";
    }
    p.description = fmt::format("capacitor, C0G, 50 V, {} ({})", tc, why);
    return;
  }
  if (d->name == "PPS film") {
    p.voltage = "16V";
    p.manufacturer = "Panasonic";
    p.mpn = fmt::format("ECH-U1C{}{}X5", code, tol == 'K' ? 'J' : tol);
    p.footprint = "Capacitor_SMD:C_1210_3225Metric";
    p.datasheet = "Panasonic ECHU(X) PPS film chip";
    p.description = fmt::format("capacitor, PPS film chip (ECHU), 16 V, {} ({}; case size by value: check the series "
                                "table, 1210 assumed)", tc, why);
    return;
  }
  // Film capacitors through-hole: WIMA's ordering code carries a box-size letter that its value
  // table gives and datasheets/passives.json does not: the row names the series and the value.
  p.voltage = "63V";
  p.manufacturer = "WIMA";
  const bool pet = d->name == "PET film";
  if (smd) {
    p.footprint = "Capacitor_SMD:C_1812_4532Metric";
    p.description = fmt::format("capacitor, {} (WIMA SMD-{}, {}, 63 V, +/-{:g} %; order code by box size from the "
                                "series table, 1812 assumed), {} ({}){}",
                                d->name, pet ? "PET" : "PP", FormatSi(farad, "F"), 100 * tolerance, tc, why,
                                ToOrder(farad, d));
    return;
  }
  const bool mkp4 = !pet && farad > 1e-6 * (1 + 1e-9);
  const std::string series = pet ? "MKS 2" : mkp4 ? "MKP 4" : "MKP 2";
  p.datasheet = "WIMA " + series;
  if (mkp4) {
    // MKP 4 is rated from 100 V (datasheets/passives.json WIMA-FKP02).
    p.voltage = "100V";
    p.footprint = "Capacitor_THT:C_Rect_L13.0mm_W5.0mm_P10.00mm_FKS3_FKP3_MKS4";
    p.description = fmt::format("capacitor, {} (WIMA MKP 4, {}, 100 V, +/-{:g} %, 10 mm pitch; order code and box by value "
                                "from the series table: the footprint is MKP 4's smallest 10 mm box, check it before "
                                "layout), {} ({}){}",
                                d->name, FormatSi(farad, "F"), 100 * tolerance, tc, why, ToOrder(farad, d));
    return;
  }
  // The 5 mm box: the value's own where datasheets/passives.json knows it, else the next larger
  // known value's (a footprint never smaller than the part), else the series' largest; KiCad's
  // FKS2/MKS2 footprints come in these widths.
  const PassiveLibrary& lib = PassiveLibrary::Builtin();
  const FilmBox* box = lib.FilmBoxFor(series, farad);
  const double box_w = box != nullptr ? box->w_mm : lib.LargestFilmBoxW();
  double w = 11.0;
  for (const double kicad_w : {2.5, 3.0, 3.5, 4.5, 5.5, 7.2, 8.5, 11.0}) {
    if (kicad_w >= box_w - 1e-9) {
      w = kicad_w;
      break;
    }
  }
  p.footprint = fmt::format("Capacitor_THT:C_Rect_L7.2mm_W{:.1f}mm_P5.00mm_FKS2_FKP2_MKS2_MKP2", w);
  // WIMA's tolerances are J, K and M: a tighter one has no standard code.
  const bool exact = box != nullptr && std::abs(box->farad - farad) <= 1e-9 * farad && box->rating_v == 63.0 &&
                     tol != 'G';
  double rating_v = 63.0;  // the row's rating: MKS 2 / MKP 2 at 63 V, where the known boxes are
  std::string order;
  if (exact) {
    p.mpn = fmt::format("{}{}SSD", box->code, tol);
    order = fmt::format("box {:g} x {:g} x {:g} mm", box->w_mm, box->h_mm, box->l_mm);
  } else if (box != nullptr) {
    order = fmt::format("order code by box size from the series table; footprint for the box of {} ({:g} x {:g} x "
                        "{:g} mm), which this value's does not exceed",
                        FormatSi(box->farad, "F"), box->w_mm, box->h_mm, box->l_mm);
  } else {
    // Above every known 63 V box: a series reaches its largest values at its lowest rating (MKS 2:
    // 50 V, the dielectric's rating_v, which the rating check already holds against 1.25 × VDD),
    // so the row asks for that rating; a higher one fits the same holes if the box does.
    rating_v = d->rating_v;
    order = fmt::format("order code by box size from the series table; footprint for the series' widest 5 mm box "
                        "(W {:g} mm); rated {:g} V, the series' lowest, at which its largest values come",
                        lib.LargestFilmBoxW(), rating_v);
  }
  p.voltage = fmt::format("{:g}V", rating_v);
  p.description = fmt::format("capacitor, {} (WIMA {}, {}, {:g} V, +/-{:g} %, 5 mm pitch; {}), {} ({}){}", d->name,
                              series, FormatSi(farad, "F"), rating_v, 100 * tolerance, order, tc, why, ToOrder(farad, d));
}

void OrderDecoupling(BoardPart& p, bool smd) {
  p.value = "100n";
  p.tolerance = "10%";
  p.voltage = "50V";
  p.dielectric = "X7R";
  p.manufacturer = "KEMET";
  p.mpn = smd ? "C0805C104K5RACTU" : "C322C104K5R5TA";
  p.footprint = smd ? "Capacitor_SMD:C_0805_2012Metric" : "Capacitor_THT:C_Rect_L7.0mm_W3.5mm_P5.00mm";
  p.datasheet = smd ? "KEMET X7R SMD (KEM_C1002)" : "KEMET Goldmax 300 X7R radial";
  p.description = "capacitor, X7R, 50 V, decoupling";
  p.rationale = "100 nF from each IC's supply pin to VSS, at the pins (class 2 is right here: only its high-frequency "
                "impedance matters)";
}

void OrderIc(BoardPart& p, const IcPart& ic, bool smd) {
  const IcPackage* pkg = ic.PackageFor(smd);
  if (pkg == nullptr) pkg = &ic.packages.front();
  p.value = ic.part;
  p.footprint = pkg->footprint;
  p.symbol = ic.symbol;
  p.manufacturer = ic.manufacturer;
  p.mpn = pkg->mpn;
  p.datasheet = ic.datasheet;
  p.description = fmt::format("{}, {}", ic.function, pkg->name);
}

// Pins of an IC wired by name: `nets` maps a pin name to its net; the supply pins by family.
std::vector<BoardPin> IcPins(const IcPart& ic, const std::map<std::string, std::string>& nets) {
  std::vector<BoardPin> pins;
  for (size_t i = 0; i < ic.pins.size(); ++i) {
    const std::string& name = ic.pins[i];
    auto it = nets.find(name);
    pins.push_back({std::to_string(i + 1), name, it == nets.end() ? "" : it->second});
  }
  return pins;
}

// A 1N4148 switching diode (SOD-123 or DO-35), cathode on `cathode`, anode on `anode`.
BoardPart SwitchingDiode(const std::string& ref, const std::string& cathode, const std::string& anode, bool smd,
                         std::string rationale) {
  BoardPart d;
  d.ref = ref;
  d.value = "1N4148";
  d.symbol = "Device:D";
  d.voltage = "75V";
  d.pins = {{"1", "K", cathode}, {"2", "A", anode}};
  d.footprint = smd ? "Diode_SMD:D_SOD-123" : "Diode_THT:D_DO-35_SOD27_P7.62mm_Horizontal";
  d.manufacturer = smd ? "Diodes Incorporated" : "onsemi";
  d.mpn = smd ? "1N4148W-7-F" : "1N4148TR";
  d.datasheet = smd ? "https://www.diodes.com/assets/Datasheets/ds30086.pdf" : "https://www.onsemi.com/pdf/datasheet/1n914-d.pdf";
  d.description = smd ? "switching diode, 75 V, SOD-123" : "switching diode, 75 V, DO-35";
  d.rationale = std::move(rationale);
  return d;
}

// A keyed JST header: XH (2.5 mm) for the encoder and the supply, PH (2.0 mm) for the ADC, so
// that the encoder's and the ADC's cables cannot be swapped.
void Connector(Board& b, const std::string& ref, const std::vector<std::string>& nets, bool ph, const std::string& why) {
  BoardPart p;
  p.ref = ref;
  const size_t n = nets.size();
  p.value = fmt::format("Conn_01x{:02d}", n);
  p.footprint = ph ? fmt::format("Connector_JST:JST_PH_B{0}B-PH-K_1x{0:02d}_P2.00mm_Vertical", n)
                   : fmt::format("Connector_JST:JST_XH_B{0}B-XH-A_1x{0:02d}_P2.50mm_Vertical", n);
  p.symbol = fmt::format("Connector_Generic:Conn_01x{:02d}", n);
  p.manufacturer = "JST";
  p.mpn = ph ? fmt::format("B{}B-PH-K-S(LF)(SN)", n) : fmt::format("B{}B-XH-A(LF)(SN)", n);
  p.datasheet = ph ? "JST PH connector" : "JST XH connector";
  p.description = ph ? fmt::format("header, JST PH 2.0 mm, {} pins, keyed; mates with PHR-{} and SPH-002T-P0.5S crimps", n, n)
                     : fmt::format("header, JST XH 2.5 mm, {} pins, keyed; mates with XHP-{} and SXH-001T-P0.6 crimps", n, n);
  std::string order;
  for (size_t i = 0; i < n; ++i) {
    p.pins.push_back({std::to_string(i + 1), nets[i], nets[i]});
    order += fmt::format("{}{} {}", i ? ", " : "", i + 1, nets[i]);
  }
  p.rationale = fmt::format("{} (pins: {})", why, order);
  b.parts.push_back(p);
  // The cable side, ordered with the board: the mating housing and one crimp contact per pin.
  BoardPart housing;
  housing.ref = ref + "-HOUSING";
  housing.value = ph ? fmt::format("PHR-{}", n) : fmt::format("XHP-{}", n);
  housing.manufacturer = "JST";
  housing.mpn = housing.value;
  housing.datasheet = p.datasheet;
  housing.description = fmt::format("mating housing for {} (cable side), {} pins", ref, n);
  housing.rationale = "the cable to " + ref;
  b.accessories.push_back(housing);
  // One reference per contact (J1-CRIMP1 ...), so that a grouped row's quantity is its number of
  // references, as on every other row.
  BoardPart crimp;
  crimp.value = ph ? "SPH-002T-P0.5S" : "SXH-001T-P0.6";
  crimp.manufacturer = "JST";
  crimp.mpn = crimp.value;
  crimp.datasheet = p.datasheet;
  crimp.description = fmt::format("crimp contact, JST {} ({} AWG wire), one per connector pin", ph ? "PH" : "XH",
                                  ph ? "24-32" : "22-28");
  crimp.rationale = ph ? "the ADC cable" : "the encoder and supply cables";
  for (size_t i = 0; i < n; ++i) {
    crimp.ref = fmt::format("{}-CRIMP{}", ref, i + 1);
    b.accessories.push_back(crimp);
  }
}

}  // namespace

const BoardPart* Board::Find(const std::string& ref) const {
  for (const BoardPart& p : parts) {
    if (p.ref == ref) return &p;
  }
  return nullptr;
}

std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> Board::Nets() const {
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> nets;
  for (const BoardPart& p : parts) {
    for (const BoardPin& pin : p.pins) {
      if (!pin.net.empty()) nets[pin.net].emplace_back(p.ref, pin.number);
    }
  }
  return {nets.begin(), nets.end()};
}

Board BuildBoard(const DesignResult& r) {
  Board b;
  if (!r.feasible || r.chosen.snapped.chip == nullptr) return b;
  const Spec& s = r.check.spec;
  const CircuitDesign& d = r.chosen.snapped;
  const bool smd = s.parts.smd;
  const IcCatalog& cat = IcCatalog::Builtin();
  const PassiveLibrary& lib = PassiveLibrary::Builtin();
  const double vmax = s.SupplyMaxV();
  const bool pc2 = d.comparator == PhaseComparator::kPc2;
  const bool buffered = d.readout == Readout::kBufferedPin9;
  const bool post = !d.filter.post.empty();
  const SigFrontEnd fe = DesignSigFrontEnd(s);
  const bool hc = vmax <= 6.0;
  // B is wired whenever the encoder has it: the 4× front end doubles it, the direction
  // flip-flop (U7's second half) reads it at every front end.
  const bool two_channels = s.encoder.channels == 2;

  // U1: the PLL. Pin names are the data sheet's; INH (5) to VSS enables the VCO and follower.
  {
    const IcPart* ic = cat.Find(d.chip->part);
    BoardPart u1;
    u1.ref = "U1";
    OrderIc(u1, *ic, smd);
    u1.rationale = fmt::format("the PLL ({} {}, {}): VCO_IN (pin 9) is the speed; INH (5) to VSS enables it", ToString(d.comparator),
                               ToString(d.filter.kind), buffered ? "pin 10 open: U2 reads pin 9" : "pin 10 into RS");
    std::map<std::string, std::string> n{{"PCP_OUT", "LOCK"},     {"COMP_IN", "VCO_OUT"}, {"VCO_OUT", "VCO_OUT"},
                                         {"INH", "GND"},          {"C1A", "C1A"},         {"C1B", "C1B"},
                                         {"VSS", "GND"},          {"GND", "GND"},         {"VCO_IN", "VCO_IN"},
                                         {"R1", "VCO_R1"},        {"SIG_IN", "SIG"},      {"VDD", "VDD"},
                                         {"VCC", "VDD"}};
    n[pc2 ? "PC2_OUT" : "PC1_OUT"] = "PC_OUT";
    if (std::isfinite(d.vco.r2.value())) n["R2"] = "VCO_R2";
    if (!buffered) n[d.chip->family == "4000B" ? "SF_OUT" : "DEM_OUT"] = "BUF";
    u1.pins = IcPins(*ic, n);
    b.parts.push_back(u1);
  }
  // The VCO and loop parts, as the optimiser chose them (r.components: value, ideal, role). Nets
  // are not named after a part (R1's node is VCO_R1, the lag-lead's capacitor node LF_C2), so that
  // no net label on the sheet reads like a reference designator.
  for (const Component& c : r.components) {
    const bool res = c.unit == "ohm";
    std::string a, z;
    if (c.ref == "R1") { a = "VCO_R1"; z = d.trim.present() ? "R1_TRIM" : "GND"; }
    else if (c.ref == "RV1") { a = "R1_TRIM"; z = "GND"; }
    else if (c.ref == "R2") { a = "VCO_R2"; z = "GND"; }
    else if (c.ref == "C1") { a = "C1A"; z = "C1B"; }
    else if (c.ref == "R3") { a = "PC_OUT"; z = "VCO_IN"; }
    else if (c.ref == "R4") { a = "VCO_IN"; z = "LF_C2"; }
    else if (c.ref == "C2") { a = d.filter.kind == LoopFilterKind::kLagLead ? "LF_C2" : "VCO_IN"; z = "GND"; }
    else if (c.ref == "R5") { a = "BUF"; z = "POST"; }
    else if (c.ref == "R6") { a = "POST"; z = "GND"; }
    else if (c.ref == "C3") { a = "POST"; z = "GND"; }
    else if (c.ref == "RS") { a = "BUF"; z = "GND"; }
    else { a = c.ref + "_A"; z = c.ref + "_B"; }  // further post-filter sections (not produced by the optimiser)
    BoardPart p = TwoPin(c.ref, FormatPartValue(c.value, res, 3), a, z);
    p.rationale = c.role;
    p.series = c.series;
    p.ideal = c.ideal > 0 ? FormatPartValue(c.ideal, res, 3) : "";
    if (c.ref == "RV1") {
      const TrimmerModel& t = lib.Trimmer();
      p.pins = {{"1", "1", "R1_TRIM"}, {"2", "2", "GND"}, {"3", "3", "GND"}};  // a rheostat: wiper to one end
      p.symbol = "Device:R_Potentiometer_Trim";
      p.tolerance = Percent(t.tolerance);
      p.manufacturer = "Bourns";
      p.mpn = smd ? fmt::format("3224W-1-{}E", EiaCode(c.value)) : fmt::format("3296W-1-{}LF", EiaCode(c.value));
      p.footprint = smd ? "Potentiometer_SMD:Potentiometer_Bourns_3224W_Vertical"
                        : "Potentiometer_THT:Potentiometer_Bourns_3296W_Vertical";
      p.datasheet = smd ? "Bourns 3224 trimming potentiometer" : "Bourns 3296 trimming potentiometer";
      p.description = fmt::format("{}, +/-{:g} %, +/-{:g} ppm/degC, {} turns, wiper tied to pin 3 (a rheostat)", t.name,
                                  100 * t.tolerance, t.tempco_ppm, smd ? 12 : 25);
    } else if (res) {
      OrderResistor(p, c.value, c.tolerance, smd);
    } else {
      const std::string role = PassiveLibrary::RoleOf(c.ref);
      const char* why = role == "timing" ? "sets the reading's scale: the lowest drift sold at this value"
                        : role == "loop" ? "holds VCO_IN between the PC2 pulses: non-polarised, no class-2 ceramic"
                                         : "non-polarised, no class-2 ceramic (DC-bias loss, piezo)";
      OrderCapacitor(p, c.value, lib.DielectricFor(role, c.value, smd, vmax), c.tolerance, smd, why);
    }
    b.parts.push_back(p);
  }

  // U5: the Schmitt-trigger inverter that squares the encoder (a slot sensor's edge lasts
  // milliseconds at low speed and PC2 counts every extra edge), and, behind 2×/4×, the RC ramp.
  const IcPart* schmitt = cat.Find(hc ? "74HC14" : "CD40106B");
  const IcPart* xr = cat.Find(hc ? "74HC86" : "CD4070B");
  {
    // Sections: U5A (1A/1Y) squares A; behind 2×/4× U5B and U5C (2, 3) square the R10-C10
    // ramp and U5D (4) squares B; at 1× U5B re-inverts A, so that pin 14 sees A's rising edges
    // as the simulation does.
    std::map<std::string, std::string> n{{"1A", "A_IN"}, {"1Y", "A_SQ"}, {"GND", "GND"},
                                         {"VSS", "GND"},  {"VCC", "VDD"}, {"VDD", "VDD"}};
    std::string role = "U5A squares A";
    if (fe.present()) {
      n["2A"] = "DLY_RC";
      n["2Y"] = "DLY_N";
      n["3A"] = "DLY_N";
      n["3Y"] = "DLY";
      role += ", U5B and U5C in series the R10-C10 ramp (the XOR has no hysteresis)";
    } else {
      n["2A"] = "A_SQ";
      n["2Y"] = "SIG_FE";
      role += ", U5B inverts it back (pin 14 sees A's rising edges)";
    }
    if (two_channels) {
      n["4A"] = "B_IN";
      n["4Y"] = "B_SQ";
      role += fe.kind == FrontEnd::k4x ? ", U5D squares B" : ", U5D squares B (for the direction flip-flop)";
    }
    for (const char* in : {"2A", "3A", "4A", "5A", "6A"}) n.emplace(in, "GND");  // unused inputs to VSS
    BoardPart u5;
    u5.ref = "U5";
    OrderIc(u5, *schmitt, smd);
    u5.rationale = fmt::format("{}: a clean edge into {}; unused inputs tied to VSS", role,
                               fe.present() ? "the doubler" : "SIG_IN (pin 14)");
    u5.pins = IcPins(*schmitt, n);
    b.parts.push_back(u5);
  }
  if (fe.present()) {
    const bool quad = fe.kind == FrontEnd::k4x;
    std::map<std::string, std::string> n{{"GND", "GND"}, {"VSS", "GND"}, {"VCC", "VDD"}, {"VDD", "VDD"}};
    const std::string src = quad ? "AB" : "A_SQ";
    if (quad) {
      n["1A"] = "A_SQ";
      n["1B"] = "B_SQ";
      n["1Y"] = "AB";
      n["2A"] = "AB";
      n["2B"] = "DLY";
      n["2Y"] = "SIG_FE";
    } else {
      n["1A"] = "A_SQ";
      n["1B"] = "DLY";
      n["1Y"] = "SIG_FE";
    }
    for (const char* in : {"2A", "2B", "3A", "3B", "4A", "4B"}) n.emplace(in, "GND");
    BoardPart u4;
    u4.ref = "U4";
    OrderIc(u4, *xr, smd);
    u4.rationale = fmt::format("SIG front end {}: {}; unused gates' inputs to VSS", ToString(fe.kind),
                               quad ? "gate 1 makes A xor B, gate 2 doubles it: a pulse at every edge of A and B into pin 14"
                                    : "gate 1 doubles A: a pulse at every edge of A into pin 14");
    u4.pins = IcPins(*xr, n);
    b.parts.push_back(u4);
    BoardPart r10 = TwoPin("R10", FormatPartValue(fe.r10_ohm, true, 3), src, "DLY_RC");
    OrderResistor(r10, fe.r10_ohm, s.parts.resistor_tolerance, smd);
    r10.series = "E24";
    r10.rationale = fmt::format("doubler delay with C10: pulse {} at a VDD/2 threshold ({} ... {} over 30 ... 70 % of "
                                "VDD), a quarter of the shortest edge spacing at top speed nominal",
                                FormatSi(fe.pulse_s, "s"), FormatSi(0.357 * fe.r10_ohm * fe.c10_farad, "s"),
                                FormatSi(1.204 * fe.r10_ohm * fe.c10_farad, "s"));
    b.parts.push_back(r10);
    BoardPart c10 = TwoPin("C10", FormatPartValue(fe.c10_farad, false, 3), "DLY_RC", "GND");
    OrderCapacitor(c10, fe.c10_farad, lib.Find("C0G"), s.parts.capacitor_tolerance, smd, "the pulse width only");
    c10.series = "E12";
    c10.rationale = "doubler delay with R10 (the pulse width only: PC2 acts on the rising edges)";
    b.parts.push_back(c10);
  }

  // The readout buffers: op-amps chosen from datasheets/opamps.json against this design.
  b.opamps = ChooseReadoutOpAmps(r);
  auto opamp = [&](const std::string& ref) -> const OpAmpChoice* {
    for (const OpAmpChoice& c : b.opamps) {
      if (c.duty.ref == ref) return &c;
    }
    return nullptr;
  };
  auto add_opamp = [&](const std::string& ref, const std::string& in, const std::string& out, const std::string& rail) {
    const OpAmpChoice* c = opamp(ref);
    BoardPart u;
    u.ref = ref;
    if (c != nullptr && c->ok()) {
      OrderIc(u, c->chosen->ic, smd);
      u.rationale = fmt::format("{}; {}; section B unused: a follower of section A's output", c->duty.role, c->reason);
    } else {
      u.value = "op-amp (none of datasheets/opamps.json fits)";
      u.description = "no catalogued op-amp passes the checks: see the report's op-amp table";
      u.rationale = c ? c->duty.role : "";
    }
    // Section B unused: a follower of section A's output (inside the input range whatever the
    // part; a follower held at a rail would sit in its output stage's saturation).
    std::map<std::string, std::string> n{{"+INA", in},  {"-INA", out},       {"OUTA", out},       {"V-", "GND"},
                                         {"+INB", out}, {"-INB", ref + "B"}, {"OUTB", ref + "B"}, {"V+", rail}};
    IcPart dual;
    dual.pins = cat.DualOpAmpPins();
    if (u.symbol.empty()) u.symbol = "Amplifier_Operational:LM358";  // the dual pinout, for the drawing
    u.pins = IcPins(dual, n);
    b.parts.push_back(u);
  };
  const std::string adc_src = post ? "ADC_BUF" : "BUF";
  if (buffered) add_opamp("U2", d.filter.read_c2_node ? "LF_C2" : "VCO_IN", "BUF", "VDD");
  if (post) add_opamp("U3", "POST", "ADC_BUF", "VADC");

  // The ADC interface: R20 isolates the buffer from the ADC's sampling capacitor, C17 supplies
  // the sample's charge (its step is C_sample/C17 of the last change, ≤ 0.3 % for 30 pF).
  {
    constexpr double kR20 = 470.0, kC17 = 10e-9;
    BoardPart r20 = TwoPin("R20", FormatPartValue(kR20, true, 3), adc_src, "ADC");
    OrderResistor(r20, kR20, s.parts.resistor_tolerance, smd);
    r20.rationale = fmt::format("ADC series resistor: isolates the buffer from the ADC's sampling capacitor; with C17 a "
                                "pole at {} ({:.0f}x the reading bandwidth f_c {}: not simulated)",
                                FormatSi(1 / (2 * kPi * kR20 * kC17), "Hz"),
                                1 / (2 * kPi * kR20 * kC17) / r.chosen.loop.f_c_hz, FormatSi(r.chosen.loop.f_c_hz, "Hz"));
    b.parts.push_back(r20);
    BoardPart c17 = TwoPin("C17", "10n", "ADC", "GND");
    OrderCapacitor(c17, kC17, lib.Find("C0G"), s.parts.capacitor_tolerance, smd, "ADC charge reservoir");
    c17.rationale = "at the ADC pin: holds the charge the ADC's sample takes (kickback step <= 0.3 % of the last change for "
                    "a 30 pF sampling capacitor)";
    b.parts.push_back(c17);
  }

  // The encoder inputs: a 10 kΩ pull-up (an open-collector sensor works, an unplugged cable
  // reads high instead of floating) and 1 kΩ in series (limits the current into U5's input
  // diodes when the cable carries a spike or the encoder is powered before the board).
  const std::vector<std::array<std::string, 4>> channels =
      two_channels ? std::vector<std::array<std::string, 4>>{{"R21", "R22", "ENC_A", "A_IN"}, {"R23", "R24", "ENC_B", "B_IN"}}
                               : std::vector<std::array<std::string, 4>>{{"R21", "R22", "ENC_A", "A_IN"}};
  // A bare slot sensor: R21 (R23) is its phototransistor's load, sized to saturate it in every
  // lit hole, and R26 (R27) sets its LED's current (DesignSensorInterface).
  const SensorInterface sensor = DesignSensorInterface(s, r.check.window);
  for (const auto& [pull, series, enc_net, in_net] : channels) {
    const bool a = enc_net == "ENC_A";
    if (sensor.slot) {
      BoardPart up = TwoPin(pull, FormatPartValue(sensor.r_load_ohm, true), enc_net, "VDD");
      OrderResistor(up, sensor.r_load_ohm, s.parts.resistor_tolerance, smd);
      up.rationale = fmt::format(
          "phototransistor load: saturates it (<= {:.1f} V) at {:.3g} mA, the least lit collector current (CTR {:g} x "
          "{:.3g} mA at the lowest supply, half kept for ageing); edges ~{:.3g} us (limit {:.3g} us)",
          SensorInterface::kSaturation, 1e3 * sensor.collector_current_min_a, s.encoder.sensor.ctr_min,
          1e3 * sensor.led_current_min_a, 1e6 * sensor.edge_time_s, 1e6 * sensor.edge_limit_s);
      b.parts.push_back(up);
      if (a || s.encoder.sensor.emitters == 2) {  // else one LED lights both detectors
        BoardPart led = TwoPin(a ? "R26" : "R27", FormatPartValue(sensor.r_led_ohm, true), "VDD", a ? "LED_A" : "LED_B");
        OrderResistor(led, sensor.r_led_ohm, s.parts.resistor_tolerance, smd);
        if (smd && sensor.r_led_power_w > 0.5 * 0.125) {  // over half an 0805's 125 mW: a 1206 (250 mW)
          led.footprint = "Resistor_SMD:R_1206_3216Metric";
          led.mpn = fmt::format("RC1206FR-07{}L", YageoCode(sensor.r_led_ohm));
          led.description += ", 1206 (250 mW) for the LED current";
        }
        led.rationale = fmt::format(
            "LED series resistor: (VDD - V_F) / I_F = ({:g} - {:g}) V / {:.3g} mA, next E24 up: {:.3g} mA nominal, "
            "{:.3g} ... {:.3g} mA over the supply and V_F, {:.0f} mW in the resistor",
            s.pll.supply.value(), s.encoder.sensor.led_forward.value(), 1e3 * s.encoder.sensor.led_current.value(),
            1e3 * sensor.led_current_a, 1e3 * sensor.led_current_min_a, 1e3 * sensor.led_current_max_a,
            1e3 * sensor.r_led_power_w);
        b.parts.push_back(led);
      }
    } else {
      BoardPart up = TwoPin(pull, "10k", enc_net, "VDD");
      OrderResistor(up, 10e3, s.parts.resistor_tolerance, smd);
      up.rationale = "encoder pull-up to VDD: an open-collector sensor works, an unplugged cable reads high";
      b.parts.push_back(up);
    }
    BoardPart ser = TwoPin(series, "1k", enc_net, in_net);
    OrderResistor(ser, 1e3, s.parts.resistor_tolerance, smd);
    ser.rationale = "series resistor into U5: limits the current into its input diodes (cable spikes, power sequencing)";
    b.parts.push_back(ser);
  }
  {
    BoardPart jp;
    jp.ref = "JP1";
    jp.value = "Jumper";
    jp.symbol = "Jumper:Jumper_2_Bridged";
    jp.footprint = "Connector_PinHeader_2.54mm:PinHeader_1x02_P2.54mm_Vertical";
    jp.manufacturer = "Wurth Elektronik";
    jp.mpn = "61300211121";
    jp.datasheet = "Wurth Elektronik WR-PHD 2.54 mm single-row pin header";
    jp.description = "pin header 1x2, 2.54 mm, with a shunt fitted (Sullins QPC02SXGN-RC)";
    jp.rationale = "joins the front end to pin 14; open it at bring-up to feed the signal generator into TP4 (pin 14)";
    jp.pins = {{"1", "1", "SIG_FE"}, {"2", "2", "SIG"}};
    b.parts.push_back(jp);
    BoardPart shunt;
    shunt.ref = "JP1-SHUNT";
    shunt.value = "Shunt";
    shunt.manufacturer = "Sullins";
    shunt.mpn = "QPC02SXGN-RC";
    shunt.datasheet = "Sullins QPC02 2.54 mm shunt";
    shunt.description = "jumper shunt, 2.54 mm, closed top";
    shunt.rationale = "closes JP1 (the front end to pin 14); without it pin 14 floats";
    b.accessories.push_back(shunt);
  }

  // The standstill detector (design/standstill.hpp): U6 half A times out T_a after the last SIG
  // rising edge, U7 half 1 checks the last interval was shorter (D = Q_a, clocked by SIG), U6
  // half B holds off T_b once it is; D2-D4 with R32 AND Q_a, Q_ff and /Q_b into MOVING at the
  // host's logic supply (VADC): an output low pulls MOVING to a diode drop (<= 0.7 V at 50 uA),
  // all high leave it at VADC through R32 (the diodes reverse-biased while VDD >= VADC).
  const StandstillDesign& ss = r.standstill;
  if (ss.present) {
    const IcPart* mono = cat.Find("CD4538B");
    const IcPart* ff = cat.Find("CD4013B");
    BoardPart u6;
    u6.ref = "U6";
    OrderIc(u6, *mono, smd);
    u6.rationale = fmt::format("standstill detector: half A times out {} after the last SIG rising edge (R30, C30), "
                               "half B holds MOVING low {} after the speed is back (R31, C31)",
                               FormatSi(ss.timeout.nominal_s, "s"), FormatSi(ss.holdoff.nominal_s, "s"));
    u6.pins = IcPins(*mono, {{"CX1", "GND"}, {"RXCX1", "SS_TA"}, {"R1", "VDD"}, {"TRP1", "SIG"}, {"TRN1", "VDD"},
                             {"Q1", "SS_QA"}, {"VSS", "GND"}, {"QN2", "SS_QBN"}, {"TRN2", "VDD"}, {"TRP2", "SS_FF"},
                             {"R2", "VDD"}, {"RXCX2", "SS_TB"}, {"CX2", "GND"}, {"VDD", "VDD"}});
    b.parts.push_back(u6);
    BoardPart u7;
    u7.ref = "U7";
    OrderIc(u7, *ff, smd);
    // Flip-flop 1's reset (active high) on C32/R34: a CMOS flip-flop powers up in either state, and
    // a set Q_ff at power-up would let MOVING rise without the hold-off while C2 still charges.
    std::map<std::string, std::string> n7{{"Q1", "SS_FF"}, {"CLK1", "SIG"}, {"R1", "U7_POR"}, {"D1", "SS_QA"}, {"S1", "GND"},
                                          {"VSS", "GND"},  {"S2", "GND"},   {"R2", "GND"}, {"VDD", "VDD"}};
    if (r.direction.present) {
      // Clocked by U5A's output (A's falling edges), D = U5D's (B inverted): Q = 1 backward, /Q = DIR.
      n7["CLK2"] = "A_SQ";
      n7["D2"] = "B_SQ";
      n7["QN2"] = "DIR_Q";
      u7.rationale = "flip-flop 1: the standstill rate check (samples U6's Q_a at each SIG rising edge: high when the "
                     "last interval was shorter than T_a); flip-flop 2: the direction (stores B at A's falling edges, "
                     "/Q high forward)";
    } else {
      n7["CLK2"] = "GND";
      n7["D2"] = "GND";
      u7.rationale = "standstill rate check: flip-flop 1 samples U6's Q_a at each SIG rising edge (high: the last "
                     "interval was shorter than T_a); flip-flop 2 unused, its inputs tied to VSS";
    }
    u7.pins = IcPins(*ff, n7);
    b.parts.push_back(u7);
    const auto timing = [&](const std::string& rref, const std::string& cref, const MonostableParts& m,
                            const std::string& node, const std::string& what) {
      BoardPart rx = TwoPin(rref, FormatPartValue(m.r.value(), true, 3), "VDD", node);
      OrderResistor(rx, m.r.value(), s.parts.resistor_tolerance, smd);
      rx.series = s.parts.resistor_series;
      rx.rationale = fmt::format("{}: R_X, with {} PW = R·C = {} ({} ... {} over tolerance)", what, cref,
                                 FormatSi(m.nominal_s, "s"), FormatSi(m.min_s, "s"), FormatSi(m.max_s, "s"));
      b.parts.push_back(rx);
      BoardPart cx = TwoPin(cref, FormatPartValue(m.c.value(), false, 3), node, "GND");
      OrderCapacitor(cx, m.c.value(), lib.DielectricFor("timing", m.c.value(), smd, vmax), s.parts.capacitor_tolerance, smd,
                     "sets a monostable's period: a stable dielectric");
      cx.series = ToString(lib.StockSeries("timing", m.c.value(), smd, vmax,
                                           ParseESeries(s.parts.capacitor_series).value_or(ESeries::kE12)));  // PickRc: stock values only
      cx.rationale = fmt::format("{}: C_X (between U6's Cx and RxCx pins, Cx at VSS)", what);
      b.parts.push_back(cx);
    };
    {
      BoardPart por_c = TwoPin("C32", "10n", "VDD", "U7_POR");
      OrderCapacitor(por_c, 10e-9, lib.Find("C0G"), s.parts.capacitor_tolerance, smd, "power-on reset");
      por_c.rationale = "U7's power-on reset with R34: pin 4 follows VDD up and decays with 10 ms, so flip-flop 1 "
                        "starts reset (Q_ff low: MOVING waits for the rate check and the hold-off)";
      b.parts.push_back(por_c);
      BoardPart por_r = TwoPin("R34", "1M", "U7_POR", "GND");
      OrderResistor(por_r, 1e6, s.parts.resistor_tolerance, smd);
      // A supply that falls from its highest value in 1 ms drives C·dV/dt through the clamp diode.
      por_r.rationale = fmt::format("U7's power-on reset with C32 (10 ms); at power-down C32 pulls pin 4 below VSS "
                                    "into its clamp diode, C·dV/dt (about {} for {:.3g} V in 1 ms)",
                                    FormatSi(10e-9 * s.SupplyMaxV() / 1e-3, "A"), s.SupplyMaxV());
      b.parts.push_back(por_r);
    }
    timing("R30", "C30", ss.timeout, "SS_TA", "standstill timeout T_a");
    timing("R31", "C31", ss.holdoff, "SS_TB", "restart hold-off T_b");
    int k = 2;
    for (const std::string& from : {std::string("SS_QA"), std::string("SS_FF"), std::string("SS_QBN")}) {
      b.parts.push_back(SwitchingDiode(fmt::format("D{}", k++), from, "MOVING", smd,
                                       fmt::format("MOVING's diode AND: {} low pulls MOVING low", from)));
    }
    if (r.direction.present) {
      b.parts.push_back(SwitchingDiode("D5", "DIR_Q", "DIR", smd,
                                       "DIR's level shift to the host: U7's /Q2 low pulls DIR low, high leaves it at "
                                       "VADC through R33"));
      BoardPart dpull = TwoPin("R33", "100k", "VADC", "DIR");
      OrderResistor(dpull, 100e3, s.parts.resistor_tolerance, smd);
      dpull.rationale = "DIR's pull-up to the host's logic supply VADC (J3): high forward";
      b.parts.push_back(dpull);
    }
    BoardPart pull = TwoPin("R32", "100k", "VADC", "MOVING");
    OrderResistor(pull, 100e3, s.parts.resistor_tolerance, smd);
    pull.rationale = fmt::format("MOVING's pull-up to the host's logic supply VADC (J3): {:.0f} uA at {:g} V when low; "
                                 "high at VADC while VDD >= VADC (else at VDD + a diode drop)",
                                 s.adc.vref.value() / 100e3 * 1e6, s.adc.vref.value());
    b.parts.push_back(pull);
  }

  // Decoupling: one 100 nF per IC, a bulk capacitor at the supply connector.
  for (const auto& [ref, ic] : std::vector<std::pair<std::string, std::string>>{{"C11", "U1"}, {"C12", "U2"}, {"C13", "U3"},
                                                                                 {"C14", "U4"}, {"C15", "U5"},
                                                                                 {"C18", "U6"}, {"C19", "U7"}}) {
    if (b.Find(ic) == nullptr) continue;
    BoardPart c = TwoPin(ref, "100n", ic == "U3" ? "VADC" : "VDD", "GND");
    OrderDecoupling(c, smd);
    b.parts.push_back(c);
  }
  {
    BoardPart c = TwoPin("C16", "10u", "VDD", "GND");
    c.tolerance = "20%";
    if (smd) {
      c.footprint = "Capacitor_SMD:C_1206_3216Metric";
      c.manufacturer = "Murata";
      c.mpn = "GRM31CR71E106KA12L";
      c.voltage = "25V";
      c.dielectric = "X7R";
      c.datasheet = "Murata GRM31CR71E106KA12";
      c.description = "capacitor, X7R, 25 V, 1206, bulk";
    } else {
      c.footprint = "Capacitor_THT:CP_Radial_D5.0mm_P2.00mm";
      c.symbol = "Device:C_Polarized";
      c.manufacturer = "Panasonic";
      c.mpn = "EEU-FR1H100";
      c.voltage = "50V";
      c.dielectric = "aluminium electrolytic";
      c.datasheet = "Panasonic FR (FR-A) radial aluminium electrolytic";
      c.description = "capacitor, aluminium electrolytic, 50 V, 5 x 11 mm, bulk (polarised: + to VDD, pin 1)";
    }
    c.rationale = "bulk decoupling at the supply connector J2, behind Q1";
    b.parts.push_back(c);
  }

  // Connectors and test points.
  // J1's first pins are the same on every board (A, then the sensor's supply and ground); B and
  // its LED come last, so that a one-channel harness fits a two-channel board's first pins.
  std::vector<std::string> enc{"ENC_A"};
  if (sensor.slot) {
    enc.insert(enc.end(), {"LED_A", "GND"});
    if (two_channels) enc.push_back("ENC_B");
    if (two_channels && s.encoder.sensor.emitters == 2) enc.push_back("LED_B");
    Connector(b, "J1", enc, false,
              two_channels ? "slot sensor: phototransistor collectors to ENC_A and ENC_B, IR LED anode(s) to LED_A "
                             "(LED_B), LED cathode(s) and emitters to GND"
                           : "slot sensor: phototransistor collector to ENC_A, IR LED anode to LED_A, LED cathode and "
                             "emitter to GND");
  } else {
    enc.insert(enc.end(), {"VDD", "GND"});
    if (two_channels) enc.push_back("ENC_B");
    Connector(b, "J1", enc, false,
              fmt::format("encoder: {} in, its supply out at VDD ({:g} V): the encoder must run from VDD and "
                          "swing 0 ... VDD (an open-collector output does, with {}){}",
                          two_channels ? "A and B" : "A", s.pll.supply.value(),
                          two_channels ? "R21 and R23" : "R21",
                          s.SupplyMaxV() > 5.5 ? fmt::format("; a 5 V push-pull encoder does not (it cannot reach the "
                                                             "Schmitt trigger's upper threshold at {:g} V): it needs "
                                                             "its own 5 V supply and a level shifter",
                                                             s.pll.supply.value())
                                               : ""));
  }
  // Q1's V_DS is rated -20 V: a reversed supply above 80 % of it is not protected (none of the
  // 4046's recommended supplies, 15 V + 5 %, gets there).
  const bool protect = s.SupplyMaxV() <= 16.0;
  Connector(b, "J2", {protect ? "VIN" : "VDD", "GND"}, false,
            protect ? fmt::format("supply in: {:g} V +/-{:g} %, regulated (the reading scales with it); reversed, Q1 "
                                  "blocks it",
                                  s.pll.supply.value(), 100 * s.pll.supply_tolerance)
                    : fmt::format("supply in: {:g} V +/-{:g} %, regulated (the reading scales with it); NOT "
                                  "reverse-protected: {:.3g} V is beyond 80 % of the IRLML6402's 20 V",
                                  s.pll.supply.value(), 100 * s.pll.supply_tolerance, s.SupplyMaxV()));
  // Reverse-polarity protection without a diode's drop: a P-MOSFET in the supply line, drain to
  // J2, source to VDD, gate pulled to GND. Right way round its body diode conducts first, then
  // V_GS = −VDD turns the channel on (drop I × R_DS(on), millivolts); reversed, V_GS ≥ 0 and the
  // body diode blocks. A series Schottky would drop 0.2–0.4 V, and that drop moves with
  // current and temperature (≈ −2 mV/°C) — straight into VDD, which the VCO's offset current and
  // the buffer's reference follow. IRLML6402 (Infineon): V_DS −20 V, V_GS ±12 V, V_GS(th)
  // −0.4 … −1.2 V, R_DS(on) ≤ 65 mΩ at −4.5 V and ≤ 135 mΩ at −2.5 V; on a supply above 10 V
  // a 10 V zener from gate to source holds |V_GS| below its 12 V limit.
  if (protect) {
    const double vin_max = s.SupplyMaxV();
    BoardPart q;
    q.ref = "Q1";
    q.value = "IRLML6402";
    q.symbol = "Transistor_FET:IRLML6402";
    q.footprint = "Package_TO_SOT_SMD:SOT-23";
    q.manufacturer = "Infineon";
    q.mpn = "IRLML6402TRPBF";
    q.datasheet = "https://www.infineon.com/dgdl/irlml6402pbf.pdf?fileId=5546d462533600a401535668d5c2263c";
    q.voltage = "20V";
    q.description = smd ? "P-MOSFET, -20 V, 65 mOhm, SOT-23"
                        : "P-MOSFET, -20 V, 65 mOhm, SOT-23: the one surface-mount part of this through-hole board "
                          "(hand-solder it first): one part for every supply tachopll designs for, down to 3 V, "
                          "where the TO-92 P-MOSFETs are not specified on";
    q.rationale = fmt::format("reverse-polarity protection: drain to J2, source to VDD, gate to GND through R25; drop "
                              "<= 135 mOhm x I (<= 7 mV at 50 mA, encoder included); V_GS = -{:.3g} V at the highest "
                              "supply{}",
                              vin_max, vin_max > 10.0 ? ", |V_GS| held by D1 to its zener voltage (<= 10.5 V)"
                                                      : " (limit -12 V)");
    q.pins = {{"1", "G", "Q1_G"}, {"2", "S", "VDD"}, {"3", "D", "VIN"}};
    b.parts.push_back(q);
    BoardPart gate = TwoPin("R25", "100k", "Q1_G", "GND");
    OrderResistor(gate, 100e3, s.parts.resistor_tolerance, smd);
    gate.rationale = vin_max > 10.0 ? fmt::format("Q1's gate to GND; with D1 it carries (VDD - 10 V) / 100 kOhm = {:.0f} uA at "
                                            "the highest supply",
                                            (vin_max - 10.0) / 100e3 * 1e6)
                              : "Q1's gate to GND: turns Q1 on (no gate current flows)";
    b.parts.push_back(gate);
    if (vin_max > 10.0) {
      BoardPart z;
      z.ref = "D1";
      z.value = "10V";
      z.symbol = "Device:D_Zener";
      z.manufacturer = "onsemi";
      z.voltage = "10V";
      z.tolerance = "5%";
      if (smd) {
        z.footprint = "Diode_SMD:D_SOD-123";
        z.mpn = "MMSZ5240BT1G";
        z.datasheet = "https://www.onsemi.com/pdf/datasheet/mmsz5221bt1-d.pdf";
        z.description = "zener diode, 10 V, 500 mW, SOD-123";
      } else {
        z.footprint = "Diode_THT:D_DO-35_SOD27_P7.62mm_Horizontal";
        z.mpn = "1N5240BTR";
        z.datasheet = "https://www.onsemi.com/pdf/datasheet/1n5221b-d.pdf";
        z.description = "zener diode, 10 V, 500 mW, DO-35";
      }
      z.rationale = fmt::format("holds Q1's |V_GS| at its zener voltage (10 V +/-5 %, lower at its few-uA current): VDD "
                                "reaches {:.3g} V, Q1's gate is rated +/-12 V",
                                vin_max);
      z.pins = {{"1", "K", "VDD"}, {"2", "A", "Q1_G"}};
      b.parts.push_back(z);
    }
  }
  if (ss.present && r.direction.present) {
    Connector(b, "J3", {"ADC", "GND", "VADC", "MOVING", "DIR"}, true,
              fmt::format("to the host: the reading for its ADC, ground, the ADC's own supply ({:g} V){}, MOVING "
                          "(a logic input: low, the reading is not valid: take the speed from the encoder's edges) and DIR (high forward: the reading's sign)",
                          s.adc.vref.value(), post ? " for U3, R32 and R33" : " for R32 and R33"));
  } else if (ss.present) {
    Connector(b, "J3", {"ADC", "GND", "VADC", "MOVING"}, true,
              fmt::format("to the host: the reading for its ADC, ground, the ADC's own supply ({:g} V){} and MOVING "
                          "(a logic input: low, the reading is not valid: take the speed from the encoder's edges)",
                          s.adc.vref.value(), post ? " for U3 and R32" : " for R32"));
  } else if (post) {
    Connector(b, "J3", {"ADC", "GND", "VADC"}, true,
              fmt::format("to the host's ADC: the reading, ground, and the ADC's own supply ({:g} V) for U3",
                          s.adc.vref.value()));
  } else {
    Connector(b, "J3", {"ADC", "GND"}, true, "to the host's ADC: the reading and ground");
  }
  const std::vector<std::pair<std::string, std::string>> tps{
      {"TP1", "VCO_OUT"}, {"TP2", "VCO_IN"}, {"TP3", "PC_OUT"}, {"TP4", "SIG"}, {"TP5", "LOCK"}, {"TP6", "GND"},
      {"TP7", "MOVING"}};
  const std::map<std::string, std::string> why{{"VCO_OUT", "pin 4: the VCO frequency (frequency counter)"},
                                               {"VCO_IN", "pin 9: VCO_IN (DMM)"},
                                               {"PC_OUT", "pin 13: the comparator's pulses (scope)"},
                                               {"SIG", "pin 14: SIG_IN (signal generator in, scope)"},
                                               {"LOCK", "pin 1: phase pulses, high in lock (scope)"},
                                               {"GND", "ground for the probes"},
                                               {"MOVING", "MOVING: high while the wheel turns (scope, with SIG)"}};
  for (const auto& [ref, net] : tps) {
    if (net == "MOVING" && !ss.present) continue;
    BoardPart tp;
    tp.ref = ref;
    tp.value = "TestPoint";
    tp.symbol = "Connector:TestPoint";
    tp.footprint = smd ? "TestPoint:TestPoint_Keystone_5015_Micro-Minature" : "TestPoint:TestPoint_Keystone_5000-5004_Miniature";
    tp.manufacturer = "Keystone";
    tp.mpn = smd ? "5015" : (net == "GND" ? "5001" : "5000");
    tp.datasheet = smd ? "Keystone 5015 micro-miniature SMT test point" : "Keystone 5000-5004 miniature test point";
    tp.description = smd ? "test point, SMD, micro-miniature" : "test point, THT, miniature loop";
    tp.rationale = why.at(net);
    tp.pins = {{"1", "1", net}};
    b.parts.push_back(tp);
  }
  return b;
}

}  // namespace tachopll
