#include "chips/passive_library.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "chips/embedded_datasheets.hpp"
#include "spec/json_reader.hpp"

namespace tachopll {

using nlohmann::json;

namespace {

constexpr Range kFarad = Closed(0.0, 1.0);
constexpr Range kPpm = Closed(-1e5, 1e5);

Dielectric ReadDielectric(const json& j, const std::string& path, Problems& problems) {
  ObjectReader r(&j, path, problems);
  Dielectric d;
  d.name = r.String("name", {}, true).value_or("?");
  d.min_f = r.Number("min_f", kFarad, true).value_or(0.0);
  d.max_tht_f = r.Number("max_tht_f", kFarad, true).value_or(0.0);
  d.max_smd_f = r.Number("max_smd_f", kFarad, true).value_or(0.0);
  d.tempco_min_ppm = r.Number("tempco_min_ppm", kPpm, true).value_or(0.0);
  d.tempco_max_ppm = r.Number("tempco_max_ppm", kPpm, true).value_or(0.0);
  d.dielectric_absorption = r.Number("dielectric_absorption", Closed(0.0, 1.0), true).value_or(0.0);
  d.rating_v = r.Number("rating_v", Closed(1.0, 1e4), true).value_or(0.0);
  d.insulation_s = r.Number("insulation_s", Closed(1.0, 1e9), true).value_or(1.0);
  d.dc_bias_loss = r.Number("dc_bias_loss", Closed(0.0, 1.0), true).value_or(0.0);
  if (auto series = r.String("stock_series", {"E6", "E12", "E24", "E48", "E96", "E192"}, false)) {
    d.stock_series = ParseESeries(*series);
  }
  d.source = r.String("source", {}, true).value_or("");
  r.RejectUnknownKeys();
  return d;
}

FilmBox ReadFilmBox(const json& j, const std::string& path, Problems& problems) {
  ObjectReader r(&j, path, problems);
  FilmBox b;
  b.series = r.String("series", {}, true).value_or("?");
  b.dielectric = r.String("dielectric", {}, true).value_or("?");
  b.rating_v = r.Number("rating_v", Closed(1.0, 1e4), true).value_or(0.0);
  b.farad = r.Number("farad", OpenLow(0.0, 1.0), true).value_or(0.0);
  b.code = r.String("code", {}, true).value_or("");
  const std::vector<double> box = r.Numbers("box_mm", OpenLow(0.0, 100.0), true).value_or(std::vector<double>{});
  if (box.size() == 3) {
    b.w_mm = box[0];
    b.h_mm = box[1];
    b.l_mm = box[2];
  } else {
    problems.Add(r.PathOf("box_mm"), "must hold three sizes", fmt::format("{} numbers", box.size()), "[W, H, L] in mm");
  }
  b.source = r.String("source", {}, true).value_or("");
  r.RejectUnknownKeys();
  return b;
}

ResistorTechnology ReadResistor(ObjectReader& parent, const char* key) {
  ObjectReader r(parent.Object(key, true), parent.PathOf(key), parent.problems());
  ResistorTechnology t;
  t.name = r.String("name", {}, true).value_or("?");
  t.tempco_ppm = r.Number("tempco_ppm", Closed(0.0, 1e4), true).value_or(100.0);
  t.source = r.String("source", {}, true).value_or("");
  r.RejectUnknownKeys();
  return t;
}

}  // namespace

PassiveLibrary PassiveLibrary::Parse(std::string_view file, std::string_view text) {
  const std::string source = fmt::format("datasheets/{}", file);
  const json doc = ParseJsonText(text, source);
  Problems problems;
  ObjectReader root(&doc, "", problems);
  PassiveLibrary lib;
  root.String("kind", {"passives"}, true);
  root.Object("sources", true);
  if (const json* list = root.Array("dielectrics", true)) {
    for (size_t i = 0; i < list->size(); ++i) {
      lib.dielectrics_.push_back(ReadDielectric((*list)[i], fmt::format("dielectrics[{}]", i), problems));
    }
  }
  {
    ObjectReader boxes(root.Object("film_boxes", true), "film_boxes", problems);
    boxes.Get("rule");
    lib.largest_film_box_w_mm_ = boxes.Number("largest_w_mm", OpenLow(0.0, 100.0), true).value_or(11.0);
    if (const json* list = boxes.Array("parts", true)) {
      for (size_t i = 0; i < list->size(); ++i) {
        const std::string path = fmt::format("film_boxes.parts[{}]", i);
        FilmBox b = ReadFilmBox((*list)[i], path, problems);
        if (lib.Find(b.dielectric) == nullptr) {
          problems.Add(path + ".dielectric", "names no dielectric of the table", b.dielectric, "a dielectrics[].name");
        }
        lib.film_boxes_.push_back(std::move(b));
      }
    }
    boxes.RejectUnknownKeys();
    std::stable_sort(lib.film_boxes_.begin(), lib.film_boxes_.end(),
                     [](const FilmBox& a, const FilmBox& b) { return a.series != b.series ? a.series < b.series : a.farad < b.farad; });
  }
  {
    ObjectReader roles(root.Object("roles", true), "roles", problems);
    for (const char* role : {"timing", "loop", "post"}) {
      std::vector<std::string> names;
      if (const json* l = roles.Array(role, true)) {
        for (const json& n : *l) {
          if (n.is_string() && lib.Find(n.get<std::string>())) {
            names.push_back(n.get<std::string>());
          } else {
            problems.Add(roles.PathOf(role), "names no dielectric of the table", Shown(n), "a dielectrics[].name");
          }
        }
      }
      lib.roles_.emplace_back(role, names);
    }
    roles.Get("choice");
    roles.RejectUnknownKeys();
  }
  root.Object("excluded", true);  // documentation: what may not be used, and why
  {
    ObjectReader res(root.Object("resistors", true), "resistors", problems);
    lib.metal_film_ = ReadResistor(res, "tht");
    lib.thick_film_ = ReadResistor(res, "smd");
    res.RejectUnknownKeys();
  }
  {
    ObjectReader t(root.Object("trimmer", true), "trimmer", problems);
    lib.trimmer_.name = t.String("name", {}, true).value_or("");
    lib.trimmer_.values_ohm = t.Numbers("values_ohm", OpenLow(0.0, 1e9), true).value_or(std::vector<double>{});
    lib.trimmer_.tolerance = t.Number("tolerance", Closed(0.0, 0.5), true).value_or(0.1);
    lib.trimmer_.tempco_ppm = t.Number("tempco_ppm", Closed(0.0, 1e4), true).value_or(100.0);
    lib.trimmer_.source = t.String("source", {}, true).value_or("");
    t.RejectUnknownKeys();
  }
  root.RejectUnknownKeys();
  problems.ThrowIfAny(source);
  return lib;
}

const PassiveLibrary& PassiveLibrary::Builtin() {
  static const PassiveLibrary library = [] {
    for (const auto& [file, text] : EmbeddedDatasheets()) {
      if (DocumentKind(file, text) == "passives") return Parse(file, text);
    }
    return PassiveLibrary{};
  }();
  return library;
}

const Dielectric* PassiveLibrary::Find(std::string_view name) const {
  for (const Dielectric& d : dielectrics_) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

ESeries PassiveLibrary::StockSeries(const std::string& role, double farad, bool smd, double vdd_max,
                                    ESeries wanted) const {
  const Dielectric* d = DielectricFor(role, farad, smd, vdd_max);
  // ESeries is ordered coarse to fine: the coarser of the two is the smaller.
  if (d == nullptr || !d->stock_series || *d->stock_series >= wanted) return wanted;
  return *d->stock_series;
}

double PassiveLibrary::SnapCapacitor(const std::string& role, double x, bool up, double lo, double hi, bool smd,
                                     double vdd_max, ESeries wanted) const {
  const auto snap = [&](ESeries s) {
    double v = up ? Neighbours(x, s).above : Neighbours(x, s).below;
    if (v < lo) v = Neighbours(lo, s).above;
    if (v > hi) v = Neighbours(hi, s).below;
    return v;
  };
  const double v = snap(wanted);
  const ESeries stock = StockSeries(role, v, smd, vdd_max, wanted);
  // A value only sold to order (an E12 step of an E6 film series): the stock value on the same
  // side. It may land on another dielectric (110 nF down: 100 nF C0G), which is sold at any step.
  return stock == wanted ? v : snap(stock);
}

const Dielectric* PassiveLibrary::DielectricFor(const std::string& role, double farad, bool smd,
                                                double vdd_max) const {
  for (const auto& [r, names] : roles_) {
    if (r != role) continue;
    for (const std::string& n : names) {
      const Dielectric* d = Find(n);
      const double max = smd ? d->max_smd_f : d->max_tht_f;
      if (d->rating_v < kVoltageDerating * vdd_max) continue;
      if (farad >= d->min_f * (1 - 1e-9) && farad <= max * (1 + 1e-9)) return d;
    }
  }
  return nullptr;
}

double PassiveLibrary::MaxValue(const std::string& role, bool smd, double vdd_max) const {
  double best = 0.0;
  for (const auto& [r, names] : roles_) {
    if (r != role) continue;
    for (const std::string& n : names) {
      const Dielectric* d = Find(n);
      if (d->rating_v >= kVoltageDerating * vdd_max) best = std::max(best, smd ? d->max_smd_f : d->max_tht_f);
    }
  }
  return best;
}

const char* PassiveLibrary::RoleOf(std::string_view ref) {
  return ref == "C1" ? "timing" : ref == "C2" ? "loop" : "post";
}

}  // namespace tachopll

namespace tachopll {

const FilmBox* PassiveLibrary::FilmBoxFor(std::string_view series, double farad) const {
  // Sorted by value within a series: the first row at or above the value (a relative 1e-9 for
  // values read back from E-series text).
  for (const FilmBox& b : film_boxes_) {
    if (b.series == series && b.farad >= farad * (1 - 1e-9)) return &b;
  }
  return nullptr;
}

}  // namespace tachopll
