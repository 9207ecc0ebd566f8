#include "chips/chip_library.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "chips/embedded_datasheets.hpp"
#include "spec/input_error.hpp"
#include "spec/spec_json.hpp"

namespace tachopll {

using nlohmann::json;

namespace {

std::string Lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

Table1D Row(const json& block, const char* values_key) {
  Table1D t;
  t.x = block.at("supply_v").get<std::vector<double>>();
  t.y = block.at(values_key).get<std::vector<double>>();
  if (t.x.size() != t.y.size() || t.x.empty()) {
    throw std::runtime_error(fmt::format("'{}' has {} values for {} supplies", values_key,
                                         t.y.size(), t.x.size()));
  }
  return t;
}

Table1D Zeros(const Table1D& like) { return Table1D{like.x, std::vector<double>(like.x.size())}; }

PartRange ReadRange(const json& j, const char* min_key, const char* max_key) {
  PartRange r;
  r.min = j.at(min_key).get<double>();
  r.max = j.at(max_key).get<double>();
  r.may_be_open = j.value("may_be_open", false);
  r.source = j.value("source", "");
  return r;
}

double OhmsOrOpen(const json& v) {
  return v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>();
}

ChipModel ParseChecked(const json& d) {
  ChipModel m;
  m.part = d.at("part").get<std::string>();
  m.aliases = d.value("aliases", std::vector<std::string>{});
  m.family = d.at("family").get<std::string>();
  m.description = d.value("description", "");
  m.sources = d.at("sources").get<std::map<std::string, std::string>>();

  const json& supply = d.at("supply_v");
  m.supply_min_v = supply.at("min").get<double>();
  m.supply_max_v = supply.at("max").get<double>();
  m.pll_supply_min_v = supply.at("pll_min").get<double>();
  m.pll_supply_max_v = supply.at("pll_max").get<double>();
  m.supply_source = supply.at("source").get<std::string>();

  const json& comp = d.at("components");
  m.r1 = ReadRange(comp.at("R1"), "min_ohm", "max_ohm");
  m.r2 = ReadRange(comp.at("R2"), "min_ohm", "max_ohm");
  m.c1 = ReadRange(comp.at("C1"), "min_f", "max_f");
  m.c1_min_at_10v_f = comp.at("C1").at("min_f_at_10v").get<double>();
  m.r1_parallel_r2_min_ohm = comp.at("R1_parallel_R2_min_ohm").get<double>();

  const json& vco = d.at("vco");
  const std::string law = vco.at("law").get<std::string>();
  const json& fit = vco.at("fit");
  VcoLawKind kind;
  Table1D k1_or_a, zero_v;
  if (law == "4000B") {
    kind = VcoLawKind::k4000B;
    k1_or_a = Row(fit, "k1");
    zero_v = Zeros(k1_or_a);
  } else if (law == "74HC") {
    kind = VcoLawKind::k74HC;
    k1_or_a = Row(fit, "a");
    zero_v = Row(fit, "v0");
  } else {
    throw std::runtime_error(fmt::format("vco.law '{}' is not 4000B or 74HC", law));
  }
  m.vco = VcoLaw(kind, k1_or_a, zero_v, Row(fit, "ron1_ohm"), Row(fit, "cp1_f"), Row(fit, "k2"),
                 Row(fit, "ron2_ohm"), Row(fit, "cp2_f"), Row(fit, "td_s"));
  m.fit_max_rel_error = fit.at("max_rel_error").get<double>();
  m.fit_stated_bound = fit.at("stated_bound").get<double>();
  m.fit_offset_max_rel_error = fit.at("offset_max_rel_error").get<double>();
  m.fit_offset_stated_bound = fit.at("offset_stated_bound").get<double>();
  m.vco_law_text = vco.at("law_text").get<std::string>();
  m.vco_source = vco.at("source").get<std::string>();
  const json& lin = vco.at("linear_input_v");
  m.linear_low_v = lin.at("low_v").get<double>();
  m.linear_high_below_vdd_v = lin.at("high_below_vdd_v").get<double>();
  m.linear_source = lin.at("source").get<std::string>();
  m.f_max_typ = Row(vco.at("f_max_hz"), "typ");
  m.f_max_min = Row(vco.at("f_max_hz"), "min");
  m.f_max_source = vco.at("f_max_hz").at("source").get<std::string>();
  m.part_to_part_spread = vco.at("part_to_part_spread").at("value").get<double>();
  m.spread_source = vco.at("part_to_part_spread").at("source").get<std::string>();
  m.temperature_coefficient = Row(vco.at("temperature_coefficient_per_c"), "value");
  m.tempco_source = vco.at("temperature_coefficient_per_c").at("source").get<std::string>();
  m.linearity = Row(vco.at("linearity"), "value");
  m.vco_input_resistance = Ohm(vco.at("input_resistance_ohm").at("value").get<double>());

  for (const auto& [name, pc] : d.at("phase_comparators").items()) {
    PhaseComparatorModel p;
    p.name = name;
    const std::string k = pc.at("kind").get<std::string>();
    p.kind = k == "xor"   ? PhaseComparatorKind::kXor
             : k == "pfd" ? PhaseComparatorKind::kPfd
             : k == "rs"  ? PhaseComparatorKind::kRs
                          : throw std::runtime_error(fmt::format("phase comparator kind '{}'", k));
    p.gain_pi_divisor = pc.at("gain_pi_divisor").get<double>();
    p.ripple_multiple = pc.at("ripple_multiple").get<double>();
    p.needs_50_percent_duty = pc.at("needs_50_percent_duty").get<bool>();
    p.tristate_leakage = Ampere(pc.value("tristate_leakage_a", 0.0));
    p.source = pc.at("source").get<std::string>();
    m.phase_comparators[name] = p;
  }

  const json& dem = d.at("demodulator");
  m.demodulator.kind = dem.at("kind").get<std::string>();
  m.demodulator.min_load = Ohm(dem.at("min_load_ohm").get<double>());
  m.demodulator.max_load = Ohm(dem.value("max_load_ohm", 0.0));
  m.demodulator.offset_10k = Row(dem.at("offset_v"), "load_10k");
  m.demodulator.offset_50k = Row(dem.at("offset_v"), "load_50k");
  m.demodulator.offset_max = Volt(dem.at("offset_max_v").at("value").get<double>());
  m.demodulator.source = dem.at("offset_v").at("source").get<std::string>() + "; " +
                         dem.at("load_source").get<std::string>();

  const json& dig = d.at("digitised");
  m.digitised_source = dig.at("source").get<std::string>();
  const json& dom = dig.at("fit_domain");
  m.fit_domain = {dom.at("r_min_ohm").get<double>(),      dom.at("r_max_ohm").get<double>(),
                  dom.at("c1_min_f").get<double>(),       dom.at("vco_in_min_v").get<double>(),
                  dom.at("vco_in_max_below_vdd_v").get<double>(), dom.at("text").get<std::string>()};
  for (const json& c : dig.at("curves")) {
    DigitisedCurve curve;
    curve.figure = c.at("figure").get<std::string>();
    curve.parts.r1 = Ohm(OhmsOrOpen(c.at("r1_ohm")));
    curve.parts.r2 = Ohm(OhmsOrOpen(c.at("r2_ohm")));
    curve.supply = Volt(c.at("supply_v").get<double>());
    curve.x_is_c1 = c.at("x").get<std::string>() == "c1_f";
    if (curve.x_is_c1) {
      const json& vin = c.at("vco_in_v");
      curve.vco_in_half_supply = vin.is_string() && vin.get<std::string>() == "half_supply";
      if (!curve.vco_in_half_supply) curve.vco_in = Volt(vin.get<double>());
    } else {
      curve.parts.c1 = Farad(c.at("c1_f").get<double>());
    }
    for (const json& p : c.at("points")) {
      curve.points.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
    }
    m.digitised.push_back(std::move(curve));
  }
  return m;
}

}  // namespace

ChipModel ParseChipModel(std::string_view file, std::string_view text) {
  try {
    return ParseChecked(json::parse(text.begin(), text.end()));
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("datasheets/{}: {}", file, e.what()));
  }
}

const ChipLibrary& ChipLibrary::Builtin() {
  static const ChipLibrary library = FromTexts(EmbeddedDatasheets());
  return library;
}

ChipLibrary ChipLibrary::FromTexts(
    const std::vector<std::pair<std::string_view, std::string_view>>& documents) {
  ChipLibrary lib;
  for (const auto& [file, text] : documents) lib.chips_.push_back(ParseChipModel(file, text));
  return lib;
}

const ChipModel* ChipLibrary::Find(std::string_view name) const {
  const std::string wanted = Lower(name);
  for (const ChipModel& c : chips_) {
    if (Lower(c.part) == wanted) return &c;
    for (const std::string& a : c.aliases) {
      if (Lower(a) == wanted) return &c;
    }
  }
  return nullptr;
}

std::vector<std::string> ChipLibrary::Names() const {
  std::vector<std::string> names;
  for (const ChipModel& c : chips_) names.push_back(c.part);
  return names;
}

const ChipModel& ChipLibrary::Resolve(const std::string& name, const std::string& source) const {
  if (const ChipModel* c = Find(name)) return *c;
  std::vector<std::string> all;
  for (const ChipModel& c : chips_) {
    all.push_back(c.part);
    all.insert(all.end(), c.aliases.begin(), c.aliases.end());
  }
  std::string best;
  int best_d = std::numeric_limits<int>::max();
  for (const std::string& n : all) {
    const int d = EditDistance(Lower(name), Lower(n));
    if (d < best_d) {
      best_d = d;
      best = n;
    }
  }
  std::string message = "unknown chip (no datasheets/*.json describes it)";
  if (best_d <= 3) message += fmt::format(" (did you mean \"{}\"?)", best);
  std::string allowed;
  for (const ChipModel& c : chips_) {
    if (!allowed.empty()) allowed += ", ";
    allowed += c.part;
    for (const std::string& a : c.aliases) allowed += "/" + a;
  }
  throw InputError(source, {{"pll.chip", message, json(name).dump(), allowed}});
}

}  // namespace tachopll
