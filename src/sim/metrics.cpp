#include "sim/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace tachopll {

Metrics ComputeMetrics(const std::vector<double>& truth, const std::vector<double>& measured,
                       double ts, double threshold, double max_lag_s) {
  Metrics m;
  const size_t n = std::min(truth.size(), measured.size());
  m.samples = static_cast<int>(n);
  if (n < 2) return m;
  double sum_abs_e = 0, sum_abs_v = 0, sum_e2 = 0, max_e = 0, sum_rel = 0;
  int rel_count = 0;
  double mt = 0, mm = 0;
  for (size_t i = 0; i < n; ++i) {
    const double e = measured[i] - truth[i];
    sum_abs_e += std::abs(e);
    sum_abs_v += std::abs(truth[i]);
    sum_e2 += e * e;
    max_e = std::max(max_e, std::abs(e));
    if (std::abs(truth[i]) > threshold) {
      sum_rel += std::abs(e) / std::abs(truth[i]);
      ++rel_count;
    }
    mt += truth[i];
    mm += measured[i];
  }
  mt /= static_cast<double>(n);
  mm /= static_cast<double>(n);
  double stt = 0, smm = 0, stm = 0;
  for (size_t i = 0; i < n; ++i) {
    stt += (truth[i] - mt) * (truth[i] - mt);
    smm += (measured[i] - mm) * (measured[i] - mm);
    stm += (truth[i] - mt) * (measured[i] - mm);
  }
  m.correlation = (stt > 0 && smm > 0) ? stm / std::sqrt(stt * smm) : 0.0;
  m.mean_relative_error = sum_abs_v > 0 ? sum_abs_e / sum_abs_v : 0.0;
  m.mean_relative_error_pointwise = rel_count ? sum_rel / rel_count : 0.0;
  m.rmse_m_s = std::sqrt(sum_e2 / static_cast<double>(n));
  m.max_abs_error_m_s = max_e;
  const auto [lo, hi] = std::minmax_element(truth.begin(), truth.begin() + static_cast<long>(n));
  m.effective_bits = m.rmse_m_s > 0 && *hi > *lo
                         ? std::log2((*hi - *lo) / (m.rmse_m_s * std::sqrt(12.0)))
                         : 0.0;
  // Lag: the shift k (samples) maximising the mean of (t_i − m_t)(m_{i+k} − m_m) over the
  // overlap (a plain sum would favour small shifts), refined by a parabola. Searched coarse to
  // fine (every 4th shift, then around the best) since the correlation peak is broad.
  const long max_shift = std::min(static_cast<long>(max_lag_s / ts), static_cast<long>(n) / 4);
  auto correlation = [&](long k) {
    double s = 0;
    long count = 0;
    for (long i = std::max(0L, -k); i < static_cast<long>(n) && i + k < static_cast<long>(n); ++i) {
      s += (truth[static_cast<size_t>(i)] - mt) * (measured[static_cast<size_t>(i + k)] - mm);
      ++count;
    }
    return count ? s / static_cast<double>(count) : 0.0;
  };
  long best = 0;
  double best_c = correlation(0);
  for (long k = -max_shift; k <= max_shift; k += 4) {
    const double ck = correlation(k);
    if (ck > best_c) {
      best_c = ck;
      best = k;
    }
  }
  for (long k = std::max(-max_shift, best - 4); k <= std::min(max_shift, best + 4); ++k) {
    const double ck = correlation(k);
    if (ck > best_c) {
      best_c = ck;
      best = k;
    }
  }
  double shift = static_cast<double>(best);
  if (best > -max_shift && best < max_shift) {
    const double y0 = correlation(best - 1), y1 = best_c, y2 = correlation(best + 1);
    const double denom = y0 - 2 * y1 + y2;
    if (denom < 0) shift += 0.5 * (y0 - y2) / denom;
  }
  m.lag_s = shift * ts;
  return m;
}

double SettlingTime(const std::vector<double>& times, const std::vector<double>& measured,
                    double t_step, double final_value, double band) {
  const double tol = band * std::abs(final_value);
  double last_outside = t_step;
  bool any = false;
  for (size_t i = 0; i < times.size() && i < measured.size(); ++i) {
    if (times[i] < t_step) continue;
    any = true;
    if (std::abs(measured[i] - final_value) > tol) last_outside = times[i];
  }
  if (!any || last_outside >= times.back()) return -1.0;
  return last_outside - t_step;
}

PoseDrift ComputePoseDrift(const std::vector<double>& truth, const std::vector<double>& measured,
                           double ts, double wheelbase) {
  PoseDrift d;
  double distance = 0, heading = 0, lateral = 0;
  for (size_t i = 0; i < truth.size() && i < measured.size(); ++i) {
    const double e = measured[i] - truth[i];
    distance += e * ts;
    heading = distance / wheelbase;
    lateral += truth[i] * std::sin(heading) * ts;
  }
  d.distance_error_m = distance;
  d.heading_drift_rad = heading;
  d.lateral_drift_m = lateral;
  return d;
}

}  // namespace tachopll
