#pragma once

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
