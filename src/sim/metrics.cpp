#include "sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "units/quantity.hpp"

namespace tachopll {

namespace {

// Σ|e|, Σ|v|, Σe², max|e|, the pointwise relative error and the means, in one pass.
void ErrorSums(const std::vector<double>& truth, const std::vector<double>& measured, size_t n,
               double threshold, Metrics& m, double& mean_t, double& mean_m) {
  double sum_abs_e = 0, sum_abs_v = 0, sum_e2 = 0, max_e = 0, sum_rel = 0;
  int rel_count = 0;
  mean_t = mean_m = 0;
  for (size_t i = 0; i < n; ++i) {
    const double e = measured[i] - truth[i];
    sum_abs_e += std::abs(e);
    sum_abs_v += std::abs(truth[i]);
    sum_e2 += e * e;
    max_e = std::max(max_e, std::abs(e));
    // At or above the threshold (the lowest speed measured, a hold there included).
    if (std::abs(truth[i]) >= threshold * (1 - 1e-9)) {
      sum_rel += std::abs(e) / std::abs(truth[i]);
      ++rel_count;
    }
    mean_t += truth[i];
    mean_m += measured[i];
  }
  mean_t /= static_cast<double>(n);
  mean_m /= static_cast<double>(n);
  m.mean_relative_error = sum_abs_v > 0 ? sum_abs_e / sum_abs_v : 0.0;
  m.mean_relative_error_pointwise = rel_count ? sum_rel / rel_count : 0.0;
  m.rmse_m_s = std::sqrt(sum_e2 / static_cast<double>(n));
  m.max_abs_error_m_s = max_e;
}

double Pearson(const std::vector<double>& truth, const std::vector<double>& measured, size_t n,
               double mt, double mm) {
  double stt = 0, smm = 0, stm = 0;
  for (size_t i = 0; i < n; ++i) {
    stt += (truth[i] - mt) * (truth[i] - mt);
    smm += (measured[i] - mm) * (measured[i] - mm);
    stm += (truth[i] - mt) * (measured[i] - mm);
  }
  return (stt > 0 && smm > 0) ? stm / std::sqrt(stt * smm) : 0.0;
}

// The mean of a_i·b_{i+k} over the overlap of the two records (a plain sum would favour small
// shifts); a and b are centred already (Centred), so that the loop is a bare dot product.
double MeanProduct(const std::vector<double>& a, const std::vector<double>& b, long k) {
  const long n = static_cast<long>(std::min(a.size(), b.size()));
  const long begin = std::max(0L, -k), end = std::min(n, n - k);
  if (end <= begin) return 0.0;
  const double* pa = a.data() + begin;
  const double* pb = b.data() + (begin + k);
  const long count = end - begin;
  // Four partial sums: one running sum is a chain of dependent additions that runs at the adder's
  // latency; four independent ones let the core overlap them (the lag search calls this ~500
  // times per run and was an eighth of the Pioneer's design time). The sum's rounding differs
  // from the single chain's in the last bits.
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  long i = 0;
  for (; i + 4 <= count; i += 4) {
    s0 += pa[i] * pb[i];
    s1 += pa[i + 1] * pb[i + 1];
    s2 += pa[i + 2] * pb[i + 2];
    s3 += pa[i + 3] * pb[i + 3];
  }
  for (; i < count; ++i) s0 += pa[i] * pb[i];
  return ((s0 + s1) + (s2 + s3)) / static_cast<double>(count);
}

// x_i − mean for i < n.
std::vector<double> Centred(const std::vector<double>& x, size_t n, double mean) {
  std::vector<double> out(std::min(n, x.size()));
  for (size_t i = 0; i < out.size(); ++i) out[i] = x[i] - mean;
  return out;
}

// The best shift in [lo, hi] stepping by `step`, keeping `best` unless a shift beats it.
void Scan(const std::vector<double>& a, const std::vector<double>& b, long lo, long hi, long step, long& best,
          double& best_c) {
  for (long k = lo; k <= hi; k += step) {
    const double ck = MeanProduct(a, b, k);
    if (ck > best_c) {
      best_c = ck;
      best = k;
    }
  }
}

// Block means of `x` over `factor` samples (the last block may be shorter).
std::vector<double> Decimate(const std::vector<double>& x, size_t n, long factor) {
  std::vector<double> out;
  for (size_t i = 0; i < n; i += static_cast<size_t>(factor)) {
    const size_t end = std::min(n, i + static_cast<size_t>(factor));
    double s = 0;
    for (size_t j = i; j < end; ++j) s += x[j];
    out.push_back(s / static_cast<double>(end - i));
  }
  return out;
}

// The shift k (samples) in [−max_shift, max_shift] maximising the cross-correlation, refined by
// a parabola. The peak of two velocity records is broad, so it is searched coarse to fine: every
// 4th shift, then around the best. When that would cost more than 2·10⁷ products (long records
// at high sample rates), the coarse stage runs on block means, decimated so that each level
// costs O(n), and each finer level searches ±2 of its blocks around the coarser best: the whole
// search stays linear in the record length.
double LagShift(const std::vector<double>& truth_raw, const std::vector<double>& measured_raw, size_t n,
                double mt, double mm, long max_shift) {
  const std::vector<double> truth = Centred(truth_raw, n, mt), measured = Centred(measured_raw, n, mm);
  long best = 0;
  double best_c = MeanProduct(truth, measured, 0);
  if (static_cast<double>(n) * static_cast<double>(2 * max_shift + 1) / 4 <= 2e7) {
    Scan(truth, measured, -max_shift, max_shift, 4, best, best_c);
  } else {
    long factor = 1;
    while (max_shift / factor > 64) factor *= 2;
    const std::vector<double> ta = Centred(Decimate(truth_raw, n, factor), n, mt);
    const std::vector<double> tb = Centred(Decimate(measured_raw, n, factor), n, mm);
    long coarse = 0;
    double coarse_c = MeanProduct(ta, tb, 0);
    Scan(ta, tb, -max_shift / factor, max_shift / factor, 1, coarse, coarse_c);
    best = coarse * factor;
    for (long f = factor / 2; f >= 1; f /= 2) {
      const std::vector<double> a = Centred(Decimate(truth_raw, n, f), n, mt);
      const std::vector<double> b = Centred(Decimate(measured_raw, n, f), n, mm);
      long k = best / f;
      double c = MeanProduct(a, b, k);
      Scan(a, b, std::max(-max_shift / f, k - 2), std::min(max_shift / f, k + 2), 1, k, c);
      best = k * f;
    }
    best_c = MeanProduct(truth, measured, best);
  }
  Scan(truth, measured, std::max(-max_shift, best - 4), std::min(max_shift, best + 4), 1, best, best_c);
  double shift = static_cast<double>(best);
  if (best > -max_shift && best < max_shift) {
    const double y0 = MeanProduct(truth, measured, best - 1), y1 = best_c;
    const double y2 = MeanProduct(truth, measured, best + 1);
    const double denom = y0 - 2 * y1 + y2;
    if (denom < 0) shift += 0.5 * (y0 - y2) / denom;
  }
  return shift;
}

}  // namespace

Metrics ComputeMetrics(const std::vector<double>& truth, const std::vector<double>& measured,
                       double ts, double threshold, double max_lag_s) {
  Metrics m;
  const size_t n = std::min(truth.size(), measured.size());
  m.samples = static_cast<int>(n);
  if (n < 2) return m;
  double mt = 0, mm = 0;
  ErrorSums(truth, measured, n, threshold, m, mt, mm);
  m.correlation = Pearson(truth, measured, n, mt, mm);
  const auto [lo, hi] = std::minmax_element(truth.begin(), truth.begin() + static_cast<long>(n));
  m.effective_bits = m.rmse_m_s > 0 && *hi > *lo
                         ? std::log2((*hi - *lo) / (m.rmse_m_s * std::sqrt(12.0)))
                         : 0.0;
  const long max_shift = std::min(static_cast<long>(max_lag_s / ts), static_cast<long>(n) / 4);
  m.lag_s = LagShift(truth, measured, n, mt, mm, max_shift) * ts;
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

Ringing ComputeRinging(const std::vector<double>& times, const std::vector<double>& measured,
                       const std::vector<double>& truth, double t_event, double ripple_hz,
                       double floor_m_s) {
  Ringing r;
  r.kicked = true;
  r.input_hz = ripple_hz;
  const size_t n = std::min({times.size(), measured.size(), truth.size()});
  if (n < 3) return r;
  const double ts = times[1] - times[0];
  const long width = std::max(1L, static_cast<long>(std::lround(1.0 / (ripple_hz * ts))));
  // The deviation after the event, a centred moving average over one ripple period.
  std::vector<double> t, dev;
  double sum = 0;
  // The deviation from what the reading showed before the event (its calibration offset and the
  // ripple's mean are not the response), over the half of the run before it.
  double before = 0.0;
  int count_before = 0;
  for (size_t i = 0; i < n; ++i) {
    if (times[i] >= 0.5 * t_event && times[i] < t_event) {
      before += measured[i] - truth[i];
      ++count_before;
    }
  }
  if (count_before > 0) before /= count_before;
  std::vector<double> raw(n);
  for (size_t i = 0; i < n; ++i) raw[i] = measured[i] - truth[i] - before;
  for (size_t i = 0; i < n; ++i) {
    sum += raw[i];
    if (i >= static_cast<size_t>(width)) sum -= raw[i - static_cast<size_t>(width)];
    const size_t count = std::min(i + 1, static_cast<size_t>(width));
    const double centre = times[i] - 0.5 * ts * static_cast<double>(count - 1);
    if (centre >= t_event) {
      t.push_back(centre);
      dev.push_back(sum / static_cast<double>(count));
    }
  }
  if (dev.size() < 3) return r;
  size_t at_peak = 0;
  for (size_t i = 0; i < dev.size(); ++i) {
    if (std::abs(dev[i]) > r.peak_m_s) {
      r.peak_m_s = std::abs(dev[i]);
      at_peak = i;
    }
  }
  size_t last_outside = 0;
  for (size_t i = 0; i < dev.size(); ++i) {
    if (std::abs(dev[i]) > std::max(0.1 * r.peak_m_s, floor_m_s)) last_outside = i;
  }
  r.settle_s = last_outside + 1 < dev.size() ? t[last_outside] - t_event : -1.0;
  // The next extremum of the same sign after the peak, past the first zero crossing and back.
  const double sign = dev[at_peak] > 0 ? 1.0 : -1.0;
  size_t i = at_peak;
  while (i < dev.size() && sign * dev[i] > 0) ++i;      // to the first crossing
  while (i < dev.size() && sign * dev[i] <= 0) ++i;     // through the opposite lobe
  double second = 0.0;
  for (; i < dev.size() && sign * dev[i] > 0; ++i) second = std::max(second, sign * dev[i]);
  if (second > 0.02 * r.peak_m_s) {
    const double delta = std::log(r.peak_m_s / second);
    r.damping = delta / std::sqrt(4 * kPi * kPi + delta * delta);
  }
  return r;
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
