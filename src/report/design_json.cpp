#include "report/design_json.hpp"

#include "report/method_table_output.hpp"

#include "sim/encoder.hpp"

#include <algorithm>
#include <cmath>

#include "design/sig_front_end.hpp"
#include "design/vco_range.hpp"
#include "report/check_output.hpp"
#include "report/design_text.hpp"

namespace tachopll {

using nlohmann::json;

json MetricsJson(const std::string& profile, const Metrics& m, bool locked) {
  return {{"profile", profile},
          {"correlation", m.correlation},
          {"mean_relative_error", m.mean_relative_error},
          {"mean_relative_error_pointwise", m.mean_relative_error_pointwise},
          {"rmse_m_s", m.rmse_m_s},
          {"max_abs_error_m_s", m.max_abs_error_m_s},
          {"lag_s", m.lag_s},
          {"locked", locked}};
}

namespace {

json ComponentsJson(const std::vector<Component>& components) {
  json comps = json::array();
  for (const Component& c : components) {
    comps.push_back({{"ref", c.ref},
                     {"value", c.value},
                     {"ideal", c.ideal},
                     {"unit", c.unit},
                     {"series", c.series},
                     {"tolerance", c.tolerance},
                     {"role", c.role}});
  }
  return comps;
}

json PllJson(const DesignResult& r) {
  const CircuitDesign& d = r.chosen.snapped;
  const Volt vdd = d.vdd;
  return {{"chip", d.chip->part},
          {"phase_comparator", ToString(d.comparator)},
          {"loop_filter", ToString(d.filter.kind)},
          {"topology", ToString(r.chosen.topology)},
          {"front_end", ToString(r.check.spec.pll.front_end)},
          {"front_end_pulse_s", DesignSigFrontEnd(r.check.spec).pulse_s},  // as built: ln 2 R10 C10
          {"readout", ToString(d.readout)},
          {"f_c_hz", r.chosen.loop.f_c_hz},
          {"vco_f_min_hz", d.chip->vco.Frequency(Volt(0.0), d.vco, vdd).value()},
          {"vco_f_max_hz", d.chip->vco.Frequency(vdd, d.vco, vdd).value()},
          {"vco_gain_hz_per_v", r.chosen.loop.vco_gain_hz_per_v},
          {"natural_frequency_hz", r.chosen.loop.natural_frequency_hz},
          {"damping_ratio", r.chosen.loop.damping_ratio},
          {"ripple_attenuation_db", r.chosen.loop.ripple_attenuation_db},
          {"peaking_db", r.chosen.loop.peaking_db}};
}

json ValidationJson(const Validation& v) {
  json out = json::array();
  for (const ProfileScore& s : v.scores) {
    json row = MetricsJson(s.profile, s.metrics, s.locked);
    if (s.steady) row["steady"] = true;  // constant speed: correlation and lag carry no meaning
    if (s.id == ProfileId::kPhaseKickMinSpeed) {
      row["ringing"] = {{"peak_m_s", s.ringing.peak_m_s}, {"settle_s", s.ringing.settle_s}, {"damping", s.ringing.damping}};
    }
    if (!std::isnan(s.temperature_c)) row["temperature_c"] = s.temperature_c;
    row["adc_in_max_v"] = s.adc_in_max_v;
    out.push_back(row);
  }
  return out;
}

json ComparisonJson(const Validation& v) {
  json comparison = json::array();
  for (const ScenarioResult& run : v.runs) {
    for (const MethodResult& b : run.baselines) {
      json m = MetricsJson(run.profile, b.metrics, true);
      m["method"] = b.method;
      m["holes"] = b.holes;
      comparison.push_back(m);
    }
  }
  return comparison;
}

json CalibrationJson(const DesignResult& r) {
  const CircuitDesign& d = r.chosen.snapped;
  const Spec& spec = r.check.spec;
  json j = {{"speed_m_s_per_v", d.calibration.speed_m_s_per_v},
            {"offset_v", d.calibration.offset_v},
            {"points", r.calibration.points},
            {"residual_m_s", r.calibration.worst_m_s},
            {"residual_nominal_m_s", r.calibration.nominal_m_s},
            {"adc_lsb_v", spec.adc.vref.value() / std::ldexp(1.0, spec.adc.bits)}};
  if (!d.calibration.table.empty()) {
    json table = json::array();
    for (const auto& [v, u] : d.calibration.table) table.push_back({{"adc_v", v}, {"speed_m_s", u}});
    j["table"] = table;
  }
  return j;
}

// The bring-up trim: R1 = fixed + the setting of RV1 that puts target_v on VCO_IN at target_hz.
json TrimJson(const CircuitDesign& d) {
  if (!d.trim.present()) return nullptr;
  return {{"fixed_ohm", d.trim.fixed.value()},
          {"pot_ohm", d.trim.pot.value()},
          {"pot_needed_ohm", d.trim.pot_needed.value()},
          {"set_r1_ohm", d.vco.r1.value()},
          {"target_hz", d.trim.target_hz.value()},
          {"target_vco_in_v", d.trim.target_v.value()}};
}

// Where VCO_IN sits over the speed range at every corner, against the chip's usable span.
json OperatingPointJson(const DesignResult& r) {
  const CircuitDesign& d = r.chosen.snapped;
  const Spec& spec = r.check.spec;
  const VcoConditions cond = ConditionsFor(spec, *d.chip, d.trim.present());
  const VcoOperatingRange op = OperatingRange(*d.chip, cond, r.check.window, d.vco);
  const auto [lo, hi] = UsableSpan(*d.chip, cond);
  double adc_max = 0.0;
  for (const ProfileScore& s : r.validation.scores) adc_max = std::max(adc_max, s.adc_in_max_v);
  return {{"vco_in_min_v", op.v_min},
          {"vco_in_min_corner", op.v_min_corner},
          {"vco_in_max_v", op.v_max},
          {"vco_in_max_corner", op.v_max_corner},
          {"usable_vco_in_v", {lo, hi}},
          {"usable_source", d.chip->usable_source},
          {"adc_in_max_v", adc_max},
          {"adc_vref_v", spec.adc.vref.value()},
          {"temperature_c", {spec.environment.temperature_min_c, spec.environment.temperature_max_c}},
          {"calibration_temperature_c", spec.environment.calibration_c}};
}

json DiscJson(const DiscSensitivity& disc) {
  json points = json::array();
  for (const DiscPoint& p : disc.points) {
    points.push_back({{"hole_error_rad", p.hole_error_rad},
                      {"pitch_fraction", p.pitch_fraction},
                      {"hold_min_speed_rmse_m_s", p.hold_min_rmse_m_s},
                      {"worst_rmse_m_s", p.worst_rmse_m_s},
                      {"worst_profile", p.worst_profile},
                      {"meets", p.meets}});
  }
  return {{"points", points}, {"largest_ok_rad", disc.largest_ok_rad}};
}

json ToleranceJson(const MonteCarloResult& mc) {
  return {{"yield", mc.yield},
          {"samples", mc.builds},
          {"passed", mc.passed},
          {"worst_rmse_m_s", mc.worst_rmse_m_s},
          {"p95_rmse_m_s", mc.p95_rmse_m_s},
          {"worst_lag_s", mc.worst_lag_s},
          {"unlocked_builds", mc.unlocked_builds},
          {"constraint_builds", mc.constraint_builds},
          {"includes", mc.includes},
          {"failures", mc.failures},
          {"fidelity",
           {{"model", mc.fidelity.model},
            {"reason", mc.fidelity.reason},
            {"model_runs", mc.fidelity.model_runs},
            {"checked_builds", mc.fidelity.checked_builds},
            {"exact_builds", mc.fidelity.exact_builds},
            {"max_margin_difference", mc.fidelity.max_margin_difference},
            {"max_rel_difference", mc.fidelity.max_rel_difference},
            {"bound", mc.fidelity.bound},
            {"kick_exact_builds", mc.fidelity.kick_exact_builds},
            {"margin_difference_with_kick", mc.fidelity.margin_difference_with_kick}}}};
}

// The SIG front ends compared: each one's best design on the design profiles.
json FrontEndsJson(const DesignResult& r) {
  json out = json::array();
  for (const FrontEndOption& o : r.front_ends) {
    json scores = json::array();
    for (const ProfileScore& s : o.scores) scores.push_back(MetricsJson(s.profile, s.metrics, s.locked));
    out.push_back({{"front_end", ToString(o.front_end)},
                   {"feasible", o.feasible},
                   {"chosen", o.chosen},
                   {"topology", o.topology},
                   {"cost", std::isfinite(o.cost) ? json(o.cost) : json(nullptr)},
                   {"searched_in_full", o.topology.empty() ? json(nullptr) : json(!o.cut_short)},
                   {"scores", scores}});
  }
  return out;
}

// The fidelities the design ran at (issue 12's contract): the chosen topology's search (its global
// stage on the small-signal model, or exact where that fell back or was not asked for); the Monte
// Carlo's builds as tolerance.fidelity says. exact_runs counts evaluations of the whole design
// experiment (every profile) on the exact simulator; search_rel_difference is
// |exact − small-signal|/exact of the chosen set's cost.
json FidelityJson(const DesignResult& r) {
  int search = 0;
  for (const Candidate& c : r.candidates) search += c.summary.evaluations;
  const MonteCarloFidelity& f = r.tolerance.fidelity;
  const SearchFidelity& s = r.chosen.fidelity;
  const char* model = s.averaged          ? "averaged where it holds and pays, finalists exact"
                      : !s.small_signal    ? "exact event-driven"
                      : s.global_fallback ? "exact event-driven (the small-signal global stage disagreed beyond its bound)"
                                          : "small-signal global stage, exact local stage and E-series screen";
  json out{{"search_model", model},
           {"monte_carlo_model", f.model},
           {"max_rel_difference", f.max_rel_difference},
           {"exact_runs", search + f.model_runs + f.exact_builds}};
  if (s.small_signal) {
    out["search_rel_difference"] = s.winner_rel_difference;
    out["search_global_rel_difference"] = s.global_rel_difference;
    out["search_small_signal_runs"] = s.small_signal_runs;
  }
  return out;
}

// The standstill detector: its timing parts and its stop run (design/standstill.hpp).
json StandstillJson(const StandstillDesign& s) {
  const auto mono = [](const MonostableParts& m) {
    return json{{"r_ohm", m.r.value()}, {"c_f", m.c.value()}, {"nominal_s", m.nominal_s},
                {"chip_min_ratio", m.chip_min_ratio}, {"chip_max_ratio", m.chip_max_ratio},
                {"min_s", m.min_s}, {"max_s", m.max_s}};
  };
  const auto finite = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  return {{"present", s.present},
          {"meets", s.meets},
          {"message", s.message},
          {"longest_interval_s", s.longest_interval_s},
          {"timeout", mono(s.timeout)},
          {"holdoff", mono(s.holdoff)},
          {"tolerance", s.tolerance},
          {"settle_s", s.settle_s},
          {"stop_at_s", s.stop_at_s},
          {"restart_at_s", s.restart_at_s},
          {"time_to_zero_s", finite(s.time_to_zero_s)},
          {"time_to_zero_limit_s", s.time_to_zero_limit_s},
          {"reacquire_s", finite(s.reacquire_s)},
          {"reacquire_limit_s", kReacquireLimitS},
          {"peak_excess_m_s", s.peak_excess_m_s},
          {"peak_excess_limit_m_s", kPeakExcessLimitMps},
          {"without_holdoff_peak_excess_m_s", s.ungated_peak_excess_m_s},
          {"bare_timeout_peak_excess_m_s", s.bare_peak_excess_m_s}};
}

json CandidatesJson(const std::vector<Candidate>& candidates) {
  json out = json::array();
  for (const Candidate& c : candidates) {
    json scores = json::array();
    for (const ProfileScore& s : c.scores) scores.push_back(MetricsJson(s.profile, s.metrics, s.locked));
    json violations = json::array();
    for (const Finding& f : c.violations) violations.push_back(f.message);
    out.push_back({{"topology", ToString(c.topology)},
                   {"cost", c.cost},
                   {"ideal_cost", c.ideal_cost},
                   {"optimiser", c.summary.BriefReport()},
                   {"violations", violations},
                   {"natural_frequency_hz", c.loop.natural_frequency_hz},
                   {"damping_ratio", c.loop.damping_ratio},
                   {"scores", scores}});
  }
  return out;
}

json AlternativesJson(const Spec& spec, const std::vector<Alternative>& alternatives) {
  json out = json::array();
  for (const Alternative& alt : alternatives) {
    json parts = json::object();
    for (const Component& c : alt.design.Components(spec)) parts[c.ref] = c.value;
    out.push_back({{"cost", alt.cost},
                   {"phase_comparator", ToString(alt.design.comparator)},
                   {"loop_filter", ToString(alt.design.filter.kind)},
                   {"parts", parts}});
  }
  return out;
}

}  // namespace

json DesignJson(const DesignResult& r, const json& spec_json) {
  json j = CheckJson(r.check);
  j.erase("defaults_used");
  j["feasible"] = r.feasible;
  j["meets_spec"] = r.meets_spec;
  j["reasons"] = ReasonTexts(r.findings);
  j["spec"] = spec_json;
  if (!r.feasible) return j;
  const Spec& spec = r.check.spec;
  j["components"] = ComponentsJson(r.components);
  j["pll"] = PllJson(r);
  if (r.chosen.snapped.trim.present()) j["trim"] = TrimJson(r.chosen.snapped);
  j["operating_point"] = OperatingPointJson(r);
  j["calibration"] = CalibrationJson(r);
  j["validation"] = ValidationJson(r.validation);
  j["comparison"] = ComparisonJson(r.validation);
  j["tolerance"] = ToleranceJson(r.tolerance);
  j["fidelity"] = FidelityJson(r);
  j["front_ends"] = FrontEndsJson(r);
  j["methods"] = MethodTableJson(r.methods);
  j["disc_sensitivity"] = DiscJson(r.disc);
  {
    const BringUpBands& b = r.bring_up;
    auto fig = [](const BringUpFigure& f) { return nlohmann::json{{"nominal", f.nominal}, {"min", f.lo}, {"max", f.hi}}; };
    j["bring_up"] = {{"builds", b.builds},
                     {"sig_hz", {b.f_min_hz, b.f_max_hz}},
                     {"vco_in_v", {fig(b.vco_in_min), fig(b.vco_in_max)}},
                     {"adc_v", {fig(b.adc_min), fig(b.adc_max)}}};
  }
  j["standstill"] = StandstillJson(r.standstill);
  if (r.direction.present) {
    const DirectionCheck& d = r.direction;
    j["direction"] = {{"meets", d.meets},
                      {"message", d.message},
                      {"duration_s", d.duration_s},
                      {"wrong_sign_s", d.wrong_sign_s},
                      {"peak_excess_m_s", d.peak_excess_m_s},
                      {"rmse_signed_m_s", d.rmse_signed_m_s},
                      {"rmse_unsigned_m_s", d.rmse_unsigned_m_s}};
  }
  j["candidates"] = CandidatesJson(r.candidates);
  j["alternatives"] = AlternativesJson(spec, r.alternatives);
  j["hand_design"] = {{"topology", ToString(r.hand.topology)}, {"cost", r.hand.cost}};
  j["tradeoff"] = TradeoffText(r.chosen.loop);
  return j;
}

}  // namespace tachopll
