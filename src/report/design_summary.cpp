#include "report/design_summary.hpp"

#include <fmt/format.h>

#include "report/design_text.hpp"
#include "report/sim_output.hpp"
#include "units/engineering_notation.hpp"

namespace tachopll {

std::string DesignSummary(const DesignResult& r, const std::string& out_dir) {
  std::string out;
  if (!r.feasible) {
    out += "INFEASIBLE: no design can meet this spec.\n";
    for (const Finding& f : r.findings) out += "  " + ReasonText(f) + "\n";
    return out;
  }
  const CircuitDesign& d = r.chosen.snapped;
  out += fmt::format("{}: {} {}\n", r.meets_spec ? "design meets the spec" : "design does NOT meet the spec",
                     d.chip->part, ToString(r.chosen.topology));
  for (const Component& c : r.components) {
    out += fmt::format("  {:<3} {:>9}  {}\n", c.ref, FormatSi(c.value, UnitSymbol(c)), c.role);
  }
  for (const ProfileScore& s : r.validation.scores) {
    // Lag means nothing at a constant speed.
    const std::string lag = s.steady ? "-" : fmt::format("{:.4f} s", Rounded(s.metrics.lag_s, 4));
    out += fmt::format("  {:<20} RMSE {:.4f} m/s, mean rel. error {:.5f}, lag {}, {}\n", s.profile,
                       s.metrics.rmse_m_s, s.metrics.mean_relative_error, lag, s.locked ? "locked" : "OUT OF LOCK");
  }
  out += fmt::format("  tolerance: yield {:.1f} % of {} builds, worst RMSE {:.4f} m/s ({})\n", 100 * r.tolerance.yield,
                     r.tolerance.builds, r.tolerance.worst_rmse_m_s,
                     r.tolerance.fidelity.model == "linearised"
                         ? fmt::format("linearised model, {} builds re-run exactly{}, margin bound {:.3f}",
                                       r.tolerance.fidelity.exact_builds,
                                       r.tolerance.fidelity.kick_exact_builds > 0
                                           ? fmt::format(" and {} with their phase kick run exactly", r.tolerance.fidelity.kick_exact_builds)
                                           : "",
                                       r.tolerance.fidelity.bound)
                         : "every build exact");
  if (r.standstill.present && r.standstill.meets) out += "  standstill (MOVING on J3): " + r.standstill.message + "\n";
  if (r.direction.present && r.direction.meets) out += "  direction (DIR on J3): " + r.direction.message + "\n";
  if (!r.methods.recommended.empty()) {
    out += fmt::format("  method: {} is the one to build{} (report: \"Which method to build\")\n", r.methods.recommended,
                       r.methods.capture_wins ? ", not this board: a microcontroller capture wins for this spec" : "");
  }
  for (const Finding& f : r.findings) out += "  " + ReasonText(f) + "\n";
  out += fmt::format("wrote {}/design.json, report.md, report.html, bom.csv, netlist.cir and the plots\n", out_dir);
  return out;
}

}  // namespace tachopll
