#include "report/method_table_output.hpp"

#include <cmath>

#include <fmt/format.h>

namespace tachopll {

namespace {

nlohmann::json Number(double x) { return std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x); }

std::string Percent(double x) { return std::isnan(x) ? "-" : fmt::format("{:.3f}", 100 * x); }

std::string Errors(const MethodRow& r, const char* separator) {
  std::string s;
  for (size_t i = 0; i < r.rel_error.size(); ++i) s += (i ? separator : "") + Percent(r.rel_error[i]);
  return s;
}

}  // namespace

nlohmann::json MethodTableJson(const MethodTable& t) {
  nlohmann::json rows = nlohmann::json::array();
  for (const MethodRow& r : t.rows) {
    nlohmann::json e = nlohmann::json::array(), rmse = nlohmann::json::array();
    for (double x : r.rel_error) e.push_back(Number(x));
    for (double x : r.rmse_m_s) rmse.push_back(Number(x));
    nlohmann::json row{{"method", r.method},
                       {"label", MethodLabel(r)},
                       {"holes", r.holes},
                       {"same_disc", r.same_disc},
                       {"mean_relative_error", e},
                       {"rmse_m_s", rmse},
                       {"score", Number(r.score)},
                       {"parts", r.parts},
                       {"ics", r.ics},
                       {"cost_class", r.cost_class},
                       {"needs", r.needs}};
    if (r.method == "PLL") {
      row["front_end"] = r.front_end;
      row["chosen"] = r.chosen;
      row["locked"] = r.locked;
    }
    rows.push_back(row);
  }
  return {{"profiles", t.profiles},          {"rows", rows},
          {"recommended", t.recommended},    {"capture_wins", t.capture_wins},
          {"edge_rate_hz", t.edge_rate_hz},  {"pll_must_win_by", kPllMustWinBy},
          {"seed", t.seed},
          {"reason", t.reason}};
}

std::string FormatMethodTable(const MethodTable& t, int holes) {
  std::string out = fmt::format(
      "\nWhich method to build (the same motion and disc imperfections, seed {}; mean relative error in %, "
      "{}; score = their mean; T (last interval) is shown, never recommended: it reads the duty as 1/2)\n",
      t.seed, fmt::join(t.profiles, " / "));
  out += fmt::format("  {:<19} {:>5}  {:<24}  {:>7}  {:>5}  {}\n", "method", "holes", "rel.error %", "score %",
                     "parts", "cost class");
  for (const MethodRow& r : t.rows) {
    const std::string name = MethodLabel(r) + (r.chosen ? " (built)" : "");
    out += fmt::format("  {:<19} {:>5}  {:<24}  {:>7}  {:>5}  {}\n", name, r.holes, Errors(r, " / "),
                       Percent(r.score), r.parts, r.cost_class);
  }
  out += fmt::format("  Recommended for the {}-hole disc: {}. {}\n", holes, t.recommended, t.reason);
  return out;
}

std::string MethodTableMarkdown(const MethodTable& t, int holes) {
  if (t.rows.empty()) return "";
  std::string md = "## Which method to build\n\n";
  md += fmt::format(
      "Every SIG front end the designer tried and the microcontroller methods, on the same motion and the same "
      "disc ({} holes, its duty and hole-position errors, seed {}; the finer encoder's errors scaled to its "
      "pitch), scored by the mean relative error Σ|e|/Σ|v| in % on the paper's profiles. T (full cycle) times "
      "each edge against the previous edge of the same direction (the duty cancels); T (last interval) against "
      "the edge just before it (half a period read as if the duty were ½: a duty D puts 1/(2D) and 1/(2(1 − D)) "
      "on alternate readings, so it is shown but never recommended); both with a 1 MHz timer. Parts: the PLL's "
      "whole board as the BOM lists it; a microcontroller method needs the Schmitt inverter, its 100 nF and the "
      "pull-up. The PLL must beat the best microcontroller method by more than {:.0f} % to be built (tachopll's "
      "margin for the board's parts, calibration and ADC channel; another draw of the disc's errors moves these "
      "figures: the hobby kit's T method reads 1.05 % with compare's seed 1 and 1.22 % with seed 42, so a verdict "
      "near the margin is a tie either way). Rows on a finer encoder are for reference: they change the robot, not the "
      "board.\n\n",
      holes, t.seed, 100 * kPllMustWinBy);
  md += "| method | holes | " + fmt::format("{}", fmt::join(t.profiles, " | ")) +
        " | score | parts (ICs) | cost class | needs |\n|---|---|";
  for (size_t i = 0; i < t.profiles.size(); ++i) md += "---|";
  md += "---|---|---|---|\n";
  for (const MethodRow& r : t.rows) {
    md += fmt::format("| {}{} | {} | {} | {} | {} ({}) | {} | {} |\n", MethodLabel(r), r.chosen ? " (built)" : "",
                      r.holes, Errors(r, " | "), Percent(r.score), r.parts, r.ics, r.cost_class, r.needs);
  }
  md += fmt::format("\n**Recommended: {}.** {}\n\n", t.recommended, t.reason);
  return md;
}

}  // namespace tachopll
