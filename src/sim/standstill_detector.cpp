#include "sim/standstill_detector.hpp"

#include <algorithm>
#include <limits>

namespace tachopll {
namespace {

// The detector's state after the rising edges up to some instant.
struct State {
  double last_rise{0.0};
  bool ff{true};  // Q_ff
  double holdoff_until{-std::numeric_limits<double>::infinity()};
  bool Moving(double t, const StandstillTiming& timing) const {
    return t < last_rise + timing.timeout_s && ff && !(t < holdoff_until);
  }
  void Rise(double r, const StandstillTiming& timing) {
    const bool qa_before = r < last_rise + timing.timeout_s;  // Q_a is high on [last, last + T_a)
    if (!timing.rate_check) {
      if (!qa_before) holdoff_until = r + timing.holdoff_s;  // Q_a rises here
      ff = true;
      last_rise = r;
      return;
    }
    if (qa_before && !ff) holdoff_until = r + timing.holdoff_s;
    ff = qa_before;
    last_rise = r;
  }
};

}  // namespace

StandstillFlags DetectStandstill(const std::vector<EncoderEdge>& edges, double t_begin,
                                 const std::vector<double>& times, const StandstillTiming& timing) {
  StandstillFlags out;
  out.moving.reserve(times.size());
  State s;
  s.last_rise = t_begin;
  size_t e = 0;
  while (e < edges.size() && edges[e].t < t_begin) ++e;
  // The flag at the requested instants.
  {
    State q = s;
    size_t k = e;
    for (double t : times) {
      for (; k < edges.size() && edges[k].t <= t; ++k) {
        if (edges[k].rising) q.Rise(edges[k].t, timing);
      }
      out.moving.push_back(q.Moving(t, timing));
    }
  }
  // Its transitions: MOVING can change only at a rising edge, at a Q_a fall and at a Q_b end.
  bool moving = true;
  const auto at = [&](double t, const State& st) {
    const bool m = st.Moving(t, timing);
    if (m != moving) (m ? out.rises : out.falls).push_back(t);
    moving = m;
  };
  const double t_last = times.empty() ? t_begin : times.back();
  for (size_t k = e; k < edges.size() && edges[k].t <= t_last; ++k) {
    if (!edges[k].rising) continue;
    const double r = edges[k].t;
    // The Q_a fall and the Q_b end before this edge, in time order.
    const double qa_fall = s.last_rise + timing.timeout_s;
    const double qb_end = s.holdoff_until;
    for (double t : {std::min(qa_fall, qb_end), std::max(qa_fall, qb_end)}) {
      if (t > s.last_rise && t < r) at(t, s);
    }
    s.Rise(r, timing);
    at(r, s);
  }
  for (double t : {std::min(s.last_rise + timing.timeout_s, s.holdoff_until),
                   std::max(s.last_rise + timing.timeout_s, s.holdoff_until)}) {
    if (t > s.last_rise && t <= t_last) at(t, s);
  }
  return out;
}

double LongestRiseInterval(const std::vector<EncoderEdge>& edges, double t0, double t1) {
  double longest = 0.0, previous = std::numeric_limits<double>::quiet_NaN();
  for (const EncoderEdge& e : edges) {
    if (!e.rising || e.t < t0 || e.t > t1) continue;
    if (previous == previous) longest = std::max(longest, e.t - previous);
    previous = e.t;
  }
  return longest;
}

}  // namespace tachopll
