#pragma once

#include <algorithm>
#include <vector>

namespace tachopll {

/// Accuracy of a speed estimate against the true speed at the same instants (velocity.md §4).
struct Metrics {
  int samples{0};
  double correlation{0.0};           ///< Pearson r
  double mean_relative_error{0.0};   ///< Σ|e|/Σ|v| (the contract's definition)
  double mean_relative_error_pointwise{0.0};  ///< mean of |e|/|v| over |v| > threshold
  double rmse_m_s{0.0};
  double max_abs_error_m_s{0.0};
  double lag_s{0.0};         ///< shift of the estimate that maximises the cross-correlation (> 0: late)
  double effective_bits{0.0};  ///< log2((max v − min v)/(RMSE·√12))
};

/// @param truth true speeds (m/s), @param measured estimates at the same instants,
/// @param sample_period_s spacing of the instants, @param threshold_m_s for the pointwise error,
/// @param max_lag_s largest shift searched for the lag.
Metrics ComputeMetrics(const std::vector<double>& truth, const std::vector<double>& measured,
                       double sample_period_s, double threshold_m_s, double max_lag_s);

/// The time after `t_step` from which `measured` stays within ±band·|final| of `final`
/// (−1 if it never settles). Times and values aligned.
double SettlingTime(const std::vector<double>& times, const std::vector<double>& measured,
                    double t_step, double final_value, double band);

/// The response to a disturbance while the speed holds (the phase kick, a step): the reading's
/// deviation from the true speed, smoothed over one ripple period.
struct Ringing {
  double peak_m_s{0.0};    ///< largest |deviation| after the disturbance
  double settle_s{-1.0};   ///< from the disturbance until the deviation stays within 10 % of the
                           ///< peak (−1: never)
  double damping{1.0};     ///< effective ζ from the log decrement of successive same-sign peaks
                           ///< (1 when the response does not oscillate)
  double input_hz{0.0};    ///< the input's frequency during the hold
  double read_s{0.0};      ///< how long after the disturbance the response was read (s): to its
                           ///< dense stretch's end (KickDenseSpan) or the run's, whichever is sooner
  bool kicked{false};      ///< a disturbance was measured (a kick profile)
};

/// The longest a phase kick's response may take to settle (the requirement, design/requirements.hpp):
/// kMaxKickSettleCycles input periods or twice the lag allowance max_lag_s, whichever is longer (s).
inline constexpr double kMaxKickSettleCycles = 10.0;
inline double KickSettleLimitS(double input_hz, double max_lag_s) {
  return std::max(kMaxKickSettleCycles / std::max(input_hz, 1e-9), 2.0 * max_lag_s);
}
/// A kick's response is read for this many settle limits after it (PreparedProfile::dense_until_s):
/// the optimiser's shortfall for settling (KickShortfall) and the Monte Carlo's margin (KickMargin)
/// are the same for any settling time past twice the limit as for none.
inline constexpr double kKickReadLimits = 2.0;

/// The response of a reading to a disturbance at `t_event` while the true speed holds: the
/// deviation (measured − truth, less its mean over [t_event/2, t_event)) smoothed over one
/// period of `ripple_hz`; its peak, the time until
/// it stays within 10 % of the peak (or `floor_m_s`, if larger), and the effective damping ratio from the log decrement
/// δ = ln(x₁/x₂) of the first two peaks of the same sign, ζ = δ/√(4π² + δ²) (1 when the
/// deviation does not swing back).
Ringing ComputeRinging(const std::vector<double>& times, const std::vector<double>& measured,
                       const std::vector<double>& truth, double t_event, double ripple_hz,
                       double floor_m_s = 0.0);

/// Dead-reckoning drift that a speed error causes on one wheel (the other taken as exact):
/// distance error ∫e dt, heading drift ∫e dt/b and lateral drift ∫v·θ dt.
struct PoseDrift {
  double distance_error_m{0.0};
  double heading_drift_rad{0.0};
  double lateral_drift_m{0.0};
};
PoseDrift ComputePoseDrift(const std::vector<double>& truth, const std::vector<double>& measured,
                           double sample_period_s, double wheelbase_m);

}  // namespace tachopll
