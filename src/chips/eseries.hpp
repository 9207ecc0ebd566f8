#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tachopll {

/// The IEC 60063 preferred-number series.
enum class ESeries { kE6, kE12, kE24, kE48, kE96, kE192 };

/// "E6" … "E192" → series; nullopt for anything else.
std::optional<ESeries> ParseESeries(std::string_view name);
std::string ToString(ESeries series);

/// The series' values in one decade, as printed by IEC 60063: E6…E24 with two significant
/// digits in [1.0, 9.1], E48…E192 with three in [1.00, 9.88].
const std::vector<double>& DecadeValues(ESeries series);

/// A series value and its neighbours.
struct ESeriesNeighbours {
  double below;  ///< the largest series value ≤ x.
  double above;  ///< the smallest series value ≥ x (equal to `below` when x is in the series).
};

/// The series values that bracket `x` (x > 0).
ESeriesNeighbours Neighbours(double x, ESeries series);

/// The series value nearest to `x` on a logarithmic scale (x > 0).
double Nearest(double x, ESeries series);

/// Whether `x` (> 0) is a value of the series (to 1e-9 relative).
bool InSeries(double x, ESeries series);

/// The series value `steps` places above (steps > 0) or below (steps < 0) the series value `x`.
double Step(double x, ESeries series, int steps);

/// All series values in [lo, hi].
std::vector<double> ValuesBetween(double lo, double hi, ESeries series);

/// The interval a part of nominal value `nominal` and relative tolerance `tolerance` can take:
/// [nominal·(1 − tolerance), nominal·(1 + tolerance)].
struct ToleranceInterval {
  double low;
  double high;
};
ToleranceInterval Covered(double nominal, double tolerance);

}  // namespace tachopll
