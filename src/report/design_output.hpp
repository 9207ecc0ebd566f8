#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "design/designer.hpp"
#include "report/spice_netlist.hpp"
#include "sim/scenario.hpp"

namespace tachopll {

/// The hole count of the fine encoder the report compares with: 4096 edges per wheel turn
/// (the paper's best M-method encoder) at the spec's gearing.
int FineEncoderHoles(const Spec& spec);

/// The validation runs of a chosen design with the M-method comparison (the spec's encoder and
/// the fine one).
std::vector<ScenarioResult> ValidationRuns(const Spec& spec, const CircuitDesign& design,
                                           std::uint64_t seed);

/// design.json: the contract's keys (feasible, reasons, bounds, components, pll, calibration,
/// validation, tolerance) plus the spec itself (so that `simulate design.json` reruns it), the
/// readout, the candidates and why they lost, the hand design, and the optimiser's summaries.
nlohmann::json DesignJson(const DesignResult& result, const nlohmann::json& spec_json,
                          const std::vector<ScenarioResult>& runs);

/// bom.csv: Reference,Value,Quantity,Tolerance,Description,Rationale (+ Series, Ideal).
std::string BomCsv(const DesignResult& result);

/// report.md: the design report (spec and provenance, window, parts and why, margins,
/// validation against the M method, tolerance analysis, calibration, alternatives).
std::string ReportMarkdown(const DesignResult& result, const std::vector<ScenarioResult>& runs);

/// The report's plots as (file name, SVG): window.svg, transient_<profile>.svg (true speed, PLL,
/// M method with the spec's encoder), error_<profile>.svg, tolerance.svg.
std::vector<std::pair<std::string, std::string>> ReportPlots(const DesignResult& result,
                                                             const std::vector<ScenarioResult>& runs);

/// The stimulus and start of netlist.cir: the first seconds (≤ 3 s) of the square profile from
/// the locked state, with the same encoder edges the built-in simulator sees.
SpiceRun NetlistRun(const Spec& spec, const CircuitDesign& design, std::uint64_t seed);

/// The command-line summary of a design run.
std::string DesignSummary(const DesignResult& result, const std::string& out_dir);

}  // namespace tachopll
