#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "chips/eseries.hpp"

namespace tachopll {

/// A capacitor dielectric as its datasheets describe it (datasheets/passives.json).
struct Dielectric {
  std::string name;            ///< "C0G", "PP film", "PET film", ...
  double min_f{0.0};           ///< the smallest value sold, F
  double max_tht_f{0.0};       ///< the largest value sold through-hole, F
  double max_smd_f{0.0};       ///< ... and in SMD (0 when none)
  double tempco_min_ppm{0.0};  ///< ΔC/C per °C, ppm, over the operating range
  double tempco_max_ppm{0.0};
  double dielectric_absorption{0.0};  ///< relative
  double rating_v{0.0};        ///< the lowest DC voltage rating the series is sold at, V
  double insulation_s{0.0};    ///< the guaranteed minimum R_is·C, s: the leakage is C·V/this
  double dc_bias_loss{0.0};    ///< relative capacitance lost at the rated voltage
  /// The series of its maker's standard range (WIMA film: E6, E12 on request); nullopt: any series.
  std::optional<ESeries> stock_series;
  std::string source;
};

/// A through-hole film capacitor of known box (datasheets/passives.json film_boxes): the value,
/// rating and ordering code of one row of its maker's value table, with the box it comes in.
struct FilmBox {
  std::string series;      ///< "MKS 2", "MKP 2"
  std::string dielectric;  ///< the Dielectric::name it is made of
  double rating_v{0.0};    ///< DC rating, V
  double farad{0.0};       ///< the value, F
  std::string code;        ///< WIMA's ordering code without tolerance and packing (14 characters)
  double w_mm{0.0}, h_mm{0.0}, l_mm{0.0};  ///< the box: width (across the leads' line), height, length (along it)
  std::string source;
};

/// A resistor technology.
struct ResistorTechnology {
  std::string name;          ///< "metal film", "thick film"
  double tempco_ppm{0.0};    ///< ± ppm/°C
  std::string source;
};

/// The trimmer R1 may use: a multi-turn cermet part.
struct TrimmerModel {
  std::string name;
  std::vector<double> values_ohm;  ///< the values sold
  double tolerance{0.1};
  double tempco_ppm{100.0};
  std::string source;
};

/// The passives tachopll may put in a design: which dielectric a capacitor of each role may be,
/// and the data behind the tolerance analysis (datasheets/passives.json, each row with its source).
class PassiveLibrary {
 public:
  /// The library compiled into the binary (parsed once).
  static const PassiveLibrary& Builtin();
  /// @throws InputError naming datasheets/<file> and the JSON path of each problem.
  static PassiveLibrary Parse(std::string_view file, std::string_view text);

  /// The dielectric a capacitor of `role` ("C1" timing, "C2" loop, "C3" post-filter) and value
  /// gets: the first of the role's preferences that is sold at that value for the mounting
  /// (`smd`) and rated for 1.25 × `vdd_max` (it sees at most VDD), or nullptr when none is.
  const Dielectric* DielectricFor(const std::string& role, double farad, bool smd, double vdd_max) const;
  /// The series a capacitor of `role` near `farad` is snapped to: `wanted` (the spec's
  /// capacitor_series), or the dielectric's stock series where that is coarser (WIMA film: E6),
  /// so that every value the design names is in its maker's standard range.
  ESeries StockSeries(const std::string& role, double farad, bool smd, double vdd_max, ESeries wanted) const;
  /// x rounded down (or up) to the stock series of the value it lands on (StockSeries), inside
  /// [lo, hi]: first in `wanted`; where that value's dielectric is stocked in a coarser series,
  /// again in that series.
  double SnapCapacitor(const std::string& role, double x, bool up, double lo, double hi, bool smd, double vdd_max,
                       ESeries wanted) const;
  /// The derating: a capacitor is rated for this × the highest supply.
  static constexpr double kVoltageDerating = 1.25;
  /// The largest value any allowed dielectric of `role` rated for 1.25 × `vdd_max` reaches (F).
  double MaxValue(const std::string& role, bool smd, double vdd_max) const;
  const ResistorTechnology& Resistors(bool smd) const { return smd ? thick_film_ : metal_film_; }
  const TrimmerModel& Trimmer() const { return trimmer_; }
  const Dielectric* Find(std::string_view name) const;
  /// The known box a film capacitor of `series` ("MKS 2") and value `farad` fits in: the row of
  /// that value, else the next larger known value's (boxes grow with the value at a rating),
  /// nullptr above the largest known one (then the series' largest 5 mm box, LargestFilmBoxW).
  const FilmBox* FilmBoxFor(std::string_view series, double farad) const;
  /// The widest 5 mm-pitch film box (mm): the footprint for a value above every known box.
  double LargestFilmBoxW() const { return largest_film_box_w_mm_; }
  /// The role of a capacitor by its reference designator: "C1" timing, "C2" loop, the others
  /// (the post-filter's) post.
  static const char* RoleOf(std::string_view ref);

 private:
  std::vector<Dielectric> dielectrics_;
  std::vector<FilmBox> film_boxes_;  ///< by series, ascending in value
  double largest_film_box_w_mm_{11.0};
  std::vector<std::pair<std::string, std::vector<std::string>>> roles_;
  ResistorTechnology metal_film_, thick_film_;
  TrimmerModel trimmer_;
};

}  // namespace tachopll
