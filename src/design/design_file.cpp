#include "design/design_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "spec/input_error.hpp"
#include "spec/spec_json.hpp"
#include "units/engineering_notation.hpp"

namespace tachopll {

using nlohmann::json;

namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, {{"", "cannot be opened for reading", "", ""}});
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

json ParseJson(const std::string& path) {
  const std::string text = ReadText(path);
  json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded()) throw InputError(path, {{"", "malformed JSON", "", "a JSON object"}});
  return doc;
}

}  // namespace

bool IsDesignFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  const json doc = json::parse(s.str(), nullptr, false);
  return doc.is_object() && doc.contains("components");
}

std::vector<InputProblem> CheckPartRanges(const ChipModel& chip, const VcoParts& p, Volt vdd) {
  std::vector<InputProblem> problems;
  auto range = [&](const char* ref, double value, const PartRange& r, double lo, const char* unit) {
    if (!std::isfinite(value) && r.may_be_open) return;
    if (!(value >= lo * (1 - 1e-9) && value <= r.max * (1 + 1e-9))) {
      problems.push_back({fmt::format("components.{}", ref),
                          fmt::format("outside the {}'s range", chip.part),
                          FormatSi(value, unit),
                          fmt::format("{} to {} ({})", FormatSi(lo, unit), FormatSi(r.max, unit),
                                      r.source)});
    }
  };
  range("R1", p.r1.value(), chip.r1, chip.r1.min, "\xCE\xA9");
  range("R2", p.r2.value(), chip.r2, chip.r2.min, "\xCE\xA9");
  range("C1", p.c1.value(), chip.c1, chip.C1Min(vdd).value(), "F");
  if (chip.r1_parallel_r2_min_ohm > 0 && std::isfinite(p.r2.value())) {
    const double par = 1.0 / (1.0 / p.r1.value() + 1.0 / p.r2.value());
    if (par < chip.r1_parallel_r2_min_ohm) {
      problems.push_back({"components.R2", fmt::format("R1 || R2 is below the {}'s minimum", chip.part),
                          FormatSi(par, "\xCE\xA9"),
                          fmt::format("> {} (datasheet)", FormatSi(chip.r1_parallel_r2_min_ohm, "\xCE\xA9"))});
    }
  }
  return problems;
}

namespace {

LoadedDesign LoadDesignDocument(const std::string& path, const json& doc, const ChipLibrary& chips);

}  // namespace

LoadedDesign LoadDesignFile(const std::string& path, const ChipLibrary& chips) {
  const json doc = ParseJson(path);
  // A value of the wrong JSON type deep in the file (say "pll": 5) surfaces as a json type error;
  // it is bad input like any other.
  try {
    return LoadDesignDocument(path, doc, chips);
  } catch (const json::exception& e) {
    throw InputError(path, {{"", std::string("malformed design file: ") + e.what(), "",
                             "a design.json as tachopll design writes it"}});
  }
}

namespace {

LoadedDesign LoadDesignDocument(const std::string& path, const json& doc, const ChipLibrary& chips) {
  std::vector<InputProblem> problems;
  if (!doc.is_object()) throw InputError(path, {{"", "a design must be a JSON object", "", ""}});
  LoadedDesign out;
  // The spec: inline, or a file next to the design.
  if (!doc.contains("spec")) {
    throw InputError(path, {{"spec", "required key is missing", "", "the spec object or its path"}});
  }
  const json& spec_json = doc.at("spec");
  if (spec_json.is_string()) {
    const std::filesystem::path spec_path =
        std::filesystem::path(path).parent_path() / spec_json.get<std::string>();
    out.spec = LoadSpecFile(spec_path.string());
  } else {
    try {
      out.spec = ParseSpec(spec_json.dump(), path);
    } catch (const InputError& e) {
      std::vector<InputProblem> prefixed = e.problems();
      for (InputProblem& p : prefixed) p.path = p.path.empty() ? "spec" : "spec." + p.path;
      throw InputError(path, prefixed);
    }
  }
  const json pll = doc.value("pll", json::object());
  const std::string chip_name = pll.value("chip", out.spec.pll.chip);
  CircuitDesign& d = out.design;
  d.chip = &chips.Resolve(chip_name, path);
  d.vdd = out.spec.pll.supply;
  d.method = "given parts (design.json)";
  d.comparator = pll.value("phase_comparator", "PC2");
  if (!d.chip->phase_comparators.count(d.comparator)) {
    problems.push_back({"pll.phase_comparator", "not a comparator of this chip",
                        json(d.comparator).dump(), "PC1 or PC2"});
  }
  const std::string lf = pll.value("loop_filter", "lag-lead");
  if (lf != "rc" && lf != "lag-lead") {
    problems.push_back({"pll.loop_filter", "unknown value", json(lf).dump(), "rc or lag-lead"});
  }
  d.filter.kind = lf == "rc" ? LoopFilterKind::kRc : LoopFilterKind::kLagLead;
  const std::string readout = pll.value("readout", "buffered-pin9");
  if (readout != "pin10" && readout != "buffered-pin9") {
    problems.push_back({"pll.readout", "unknown value", json(readout).dump(), "pin10 or buffered-pin9"});
  }
  d.readout = readout == "pin10" ? Readout::kPin10 : Readout::kBufferedPin9;

  std::map<std::string, double> values;
  const json comps = doc.at("components");
  if (!comps.is_array()) {
    problems.push_back({"components", "must be an array", comps.dump().substr(0, 60), "[{\"ref\": \"R1\", \"value\": \"220k\"}, ...]"});
  } else {
    for (size_t i = 0; i < comps.size(); ++i) {
      const json& c = comps[i];
      const std::string where = fmt::format("components[{}]", i);
      if (!c.is_object() || !c.contains("ref") || !c["ref"].is_string() || !c.contains("value")) {
        problems.push_back({where, "needs \"ref\" and \"value\"", c.dump().substr(0, 60), ""});
        continue;
      }
      const std::string ref = c["ref"].get<std::string>();
      const json& v = c["value"];
      double x = NAN;
      if (v.is_number()) {
        x = v.get<double>();
      } else if (v.is_string()) {
        try {
          x = ParseEngineering(v.get<std::string>());
        } catch (const std::invalid_argument& e) {
          problems.push_back({fmt::format("components.{}", ref), e.what(), v.dump(), "e.g. 220k, 1u"});
          continue;
        }
      }
      if (!(x > 0) || !std::isfinite(x)) {
        problems.push_back({fmt::format("components.{}", ref), "must be a positive value", v.dump(), "> 0"});
        continue;
      }
      values[ref] = x;
    }
  }
  auto need = [&](const char* ref) {
    if (values.count(ref)) return values[ref];
    problems.push_back({fmt::format("components.{}", ref), "required part is missing", "", ""});
    return 1.0;
  };
  d.vco.r1 = Ohm(need("R1"));
  d.vco.c1 = Farad(need("C1"));
  if (values.count("R2")) d.vco.r2 = Ohm(values["R2"]);
  d.filter.r3 = Ohm(need("R3"));
  d.filter.c2 = Farad(need("C2"));
  if (d.filter.kind == LoopFilterKind::kLagLead) d.filter.r4 = Ohm(need("R4"));
  for (int k = 0; k < 3; ++k) {
    const std::string r = fmt::format("R{}", 5 + 2 * k), c = fmt::format("C{}", 3 + k);
    if (values.count(r) && values.count(c)) d.filter.post.push_back({Ohm(values[r]), Farad(values[c])});
  }
  if (values.count("RS")) d.rs = Ohm(values["RS"]);
  if (problems.empty()) {
    std::vector<InputProblem> range = CheckPartRanges(*d.chip, d.vco, d.vdd);
    problems.insert(problems.end(), range.begin(), range.end());
    if (d.readout == Readout::kPin10 && d.rs < d.chip->demodulator.min_load) {
      problems.push_back({"components.RS", "below the demodulator's minimum load",
                          FormatSi(d.rs.value(), "\xCE\xA9"),
                          fmt::format("\xE2\x89\xA5 {} ({})", FormatSi(d.chip->demodulator.min_load.value(), "\xCE\xA9"),
                                      d.chip->demodulator.source)});
    }
  }
  if (!problems.empty()) throw InputError(path, std::move(problems));
  if (doc.contains("calibration") && doc["calibration"].is_object()) {
    d.calibration.speed_m_s_per_v = doc["calibration"].value("speed_m_s_per_v", 0.0);
    d.calibration.offset_v = doc["calibration"].value("offset_v", 0.0);
  }
  if (d.calibration.speed_m_s_per_v == 0.0) d.calibration = TwoPointCalibration(out.spec, d);
  return out;
}

}  // namespace

}  // namespace tachopll
