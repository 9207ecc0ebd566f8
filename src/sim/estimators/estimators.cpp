#include "sim/estimators/estimators.hpp"

#include <algorithm>
#include <cmath>

namespace tachopll {

std::vector<double> MMethod(const std::vector<EncoderEdge>& edges, const std::vector<double>& times,
                            double cpm, double window) {
  std::vector<double> out;
  out.reserve(times.size());
  std::vector<double> rises;
  for (const EncoderEdge& e : edges) {
    if (e.rising) rises.push_back(e.t);
  }
  for (double t : times) {
    // The latest complete window ends at floor(t/W)·W (a window ending exactly at t is complete).
    const double end = std::floor(t / window + 1e-9) * window;
    const double begin = end - window;
    const auto a = std::lower_bound(rises.begin(), rises.end(), begin);
    const auto b = std::lower_bound(rises.begin(), rises.end(), end);
    out.push_back(static_cast<double>(b - a) / (window * cpm));
  }
  return out;
}

namespace {

double Tick(double t, double clock_hz) { return std::floor(t * clock_hz) / clock_hz; }

}  // namespace

std::vector<double> TMethod(const std::vector<EncoderEdge>& edges, const std::vector<double>& times,
                            double cpm, double clock_hz) {
  std::vector<double> out;
  out.reserve(times.size());
  size_t i = 0;
  double last_rise = NAN, last_fall = NAN, last_edge = NAN, period = NAN;
  for (double t : times) {
    for (; i < edges.size() && edges[i].t <= t; ++i) {
      const double stamp = Tick(edges[i].t, clock_hz);
      double& previous = edges[i].rising ? last_rise : last_fall;
      if (!std::isnan(previous) && stamp > previous) period = stamp - previous;
      previous = stamp;
      last_edge = stamp;
    }
    double v = std::isnan(period) ? 0.0 : 1.0 / (period * cpm);
    if (!std::isnan(last_edge)) {
      const double elapsed = Tick(t, clock_hz) - last_edge;
      if (!std::isnan(period) && elapsed > period) v = std::min(v, 1.0 / (elapsed * cpm));
    }
    out.push_back(v);
  }
  return out;
}

std::vector<double> TMethodLastInterval(const std::vector<EncoderEdge>& edges,
                                        const std::vector<double>& times, double cpm,
                                        double clock_hz) {
  std::vector<double> out;
  out.reserve(times.size());
  size_t i = 0;
  double last_edge = NAN, interval = NAN;
  for (double t : times) {
    for (; i < edges.size() && edges[i].t <= t; ++i) {
      const double stamp = Tick(edges[i].t, clock_hz);
      // Two edges in one tick give no interval: keep the previous one (a capture unit sees one).
      if (!std::isnan(last_edge) && stamp > last_edge) interval = stamp - last_edge;
      last_edge = stamp;
    }
    double v = std::isnan(interval) ? 0.0 : 1.0 / (2.0 * interval * cpm);
    if (!std::isnan(last_edge) && !std::isnan(interval)) {
      const double elapsed = Tick(t, clock_hz) - last_edge;
      if (elapsed > interval) v = std::min(v, 1.0 / (2.0 * elapsed * cpm));
    }
    out.push_back(v);
  }
  return out;
}

std::vector<double> MtMethod(const std::vector<EncoderEdge>& edges,
                             const std::vector<double>& times, double cpm, double clock_hz) {
  std::vector<double> out;
  out.reserve(times.size());
  std::vector<double> rises;
  for (const EncoderEdge& e : edges) {
    if (e.rising) rises.push_back(Tick(e.t, clock_hz));
  }
  double v = 0.0;
  long previous_last = -1;
  bool first = true;
  for (double t : times) {
    const long last =
        static_cast<long>(std::upper_bound(rises.begin(), rises.end(), t) - rises.begin()) - 1;
    if (!first && last > previous_last && previous_last >= 0) {
      const double td = rises[static_cast<size_t>(last)] - rises[static_cast<size_t>(previous_last)];
      if (td > 0) v = static_cast<double>(last - previous_last) / (td * cpm);
    } else if (first && last >= 1) {
      const double td = rises[static_cast<size_t>(last)] - rises[static_cast<size_t>(last - 1)];
      if (td > 0) v = 1.0 / (td * cpm);
    } else if (last >= 0) {
      const double elapsed = Tick(t, clock_hz) - rises[static_cast<size_t>(last)];
      if (elapsed > 0) v = std::min(v, 1.0 / (elapsed * cpm));
    }
    previous_last = last;
    first = false;
    out.push_back(v);
  }
  return out;
}

std::vector<double> TrackingPll(const std::vector<EncoderEdge>& edges,
                                const std::vector<double>& times, double cpm, double bw,
                                double initial_speed) {
  std::vector<double> out;
  out.reserve(times.size());
  if (times.empty()) return out;
  const double ts = times.size() > 1 ? times[1] - times[0] : 1e-3;
  const double kp = 2.0 * bw, ki = bw * bw;
  const double counts_per_metre = 2.0 * cpm;
  size_t i = 0;
  long count = 0;
  for (; i < edges.size() && edges[i].t <= times.front() - ts; ++i) ++count;
  double pos = static_cast<double>(count);
  double vel = initial_speed * counts_per_metre;
  for (double t : times) {
    for (; i < edges.size() && edges[i].t <= t; ++i) ++count;
    pos += ts * vel;
    const double e = static_cast<double>(count) - std::floor(pos);
    pos += ts * kp * e;
    vel += ts * ki * e;
    if (std::abs(vel) < 0.5 * ts * ki) vel = 0.0;
    out.push_back(vel / counts_per_metre);
  }
  return out;
}

}  // namespace tachopll
