#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "design/method_choice.hpp"

namespace tachopll {

/// design.json `methods` and compare --json `methods`: {profiles, rows[{method, label,
/// front_end, holes, chosen, same_disc, locked, mean_relative_error[], rmse_m_s[], score, parts,
/// ics, cost_class, needs}], recommended, capture_wins, edge_rate_hz, reason}.
nlohmann::json MethodTableJson(const MethodTable& t);

/// The table as `compare` prints it (fixed-width text), then the recommendation.
std::string FormatMethodTable(const MethodTable& t, int holes);

/// The report's section "Which method to build".
std::string MethodTableMarkdown(const MethodTable& t, int holes);

}  // namespace tachopll
