#include "design/standstill.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "chips/eseries.hpp"
#include "sim/experiment.hpp"

namespace tachopll {
namespace {

// The E-series R_X·C_X pair for `target_s`: among the pairs inside the ranges whose product is
// ≥ target and within 5 % of the smallest such product, the one with the smallest C_X (a film or
// C0G part stays small and cheap); R_X and C_X from the spec's series.
MonostableParts PickRc(double target_s, ESeries rseries, ESeries cseries, double tolerance) {
  MonostableParts m;
  m.target_s = target_s;
  std::vector<std::pair<double, double>> pairs;  // (R, C)
  for (double c : ValuesBetween(kMinCx, kMaxCx, cseries)) {
    const double r_needed = std::max(target_s / c, kMinRx);
    if (r_needed > kMaxRx) continue;
    double r = Nearest(r_needed, rseries);
    if (r < r_needed * (1 - 1e-12)) r = Step(r, rseries, 1);
    if (r > kMaxRx * (1 + 1e-12)) continue;
    pairs.push_back({r, c});
  }
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [r, c] : pairs) best = std::min(best, r * c);
  for (const auto& [r, c] : pairs) {
    if (r * c <= best * 1.05 && (m.c.value() == 0.0 || c < m.c.value())) {
      m.r = Ohm(r);
      m.c = Farad(c);
    }
  }
  m.nominal_s = m.r.value() * m.c.value();
  m.min_s = m.nominal_s * (1 - tolerance);
  m.max_s = m.nominal_s * (1 + tolerance);
  return m;
}

struct StopRun {
  std::vector<double> t, truth, reading;
  const std::vector<EncoderEdge>* edges{nullptr};
  double t_begin{0.0};
  double stop_at{0.0}, restart_at{0.0};
};

// MOVING over the stop run for one timing, and the figures it gives.
struct Gated {
  StandstillFlags flags;
  double last_fall_before_restart{NAN};
  double first_rise_after_restart{NAN};
  double peak_excess{0.0};
  double last_excess_at{NAN};  // the last sample after the restart reading too high while MOVING
};

Gated Gate(const StopRun& run, const StandstillTiming& timing) {
  Gated g;
  g.flags = DetectStandstill(*run.edges, run.t_begin, run.t, timing);
  for (double f : g.flags.falls) {
    if (f < run.restart_at) g.last_fall_before_restart = f;
  }
  for (double r : g.flags.rises) {
    if (r >= run.restart_at) {
      g.first_rise_after_restart = r;
      break;
    }
  }
  for (size_t k = 0; k < run.t.size(); ++k) {
    if (!g.flags.moving[k]) continue;
    const double excess = run.reading[k] - run.truth[k];
    g.peak_excess = std::max(g.peak_excess, excess);
    if (run.t[k] >= run.restart_at && excess > kPeakExcessLimitMps) g.last_excess_at = run.t[k];
  }
  return g;
}

}  // namespace

StandstillDesign DesignStandstill(const Spec& spec, const CircuitDesign& design, const FrequencyWindow& w,
                                  std::uint64_t seed) {
  StandstillDesign s;
  // The encoder's own frequency at the lowest speed (the window's is SIG's, ×2 or ×4 behind a doubler).
  s.f_emin_hz = DiscFrequency(spec, spec.motion.min_speed).value();
  s.time_to_zero_limit_s = kTimeToZeroPeriods / s.f_emin_hz;
  const ESeries rseries = ParseESeries(spec.parts.resistor_series).value_or(ESeries::kE24);
  const ESeries cseries = ParseESeries(spec.parts.capacitor_series).value_or(ESeries::kE12);
  s.tolerance = spec.parts.resistor_tolerance + spec.parts.capacitor_tolerance + kMonostableTolerance;

  const Experiment ex(spec, {NamedProfile(ProfileId::kHoldMinSpeed, spec, w), NamedProfile(ProfileId::kStop, spec, w)},
                      seed);
  const PllCircuit circuit = BuildCircuit(spec, design);
  // The timeout: above the longest interval at the lowest speed at its low corner, so that a
  // wheel at the lowest speed never reads as stopped.
  const PreparedProfile& hold = ex.at(0);
  s.longest_interval_s = LongestRiseInterval(hold.edges, 0.0, hold.t_end);
  s.timeout = PickRc(kTimeoutMargin * s.longest_interval_s / (1 - s.tolerance), rseries, cseries, s.tolerance);

  // The stop run, reading against truth.
  const PreparedProfile& stop = ex.at(1);
  const Experiment::Run run = ex.RunProfile(circuit, 1);
  StopRun r;
  r.t = stop.t;
  r.truth = stop.truth;
  r.reading = Speeds(run.pll);
  r.edges = &stop.edges;
  r.t_begin = stop.t_begin;
  const double vmin = spec.motion.min_speed.value();
  size_t k = 0;
  while (k < stop.reference.size() && stop.reference[k] > 0) ++k;
  while (k < stop.truth.size() && std::abs(stop.truth[k]) >= 0.01 * vmin) ++k;
  r.stop_at = k < stop.t.size() ? stop.t[k] : stop.t_end;
  while (k < stop.reference.size() && stop.reference[k] <= 0) ++k;
  r.restart_at = k < stop.t.size() ? stop.t[std::max<size_t>(k, 1) - 1] : stop.t_end;
  s.stop_at_s = r.stop_at;
  s.restart_at_s = r.restart_at;

  // The hold-off: long enough to mask the reading's settling once the rate check passes again
  // (earliest corner: the longest timeout passes it first), never shorter than two intervals.
  const Gated ungated = Gate(r, {s.timeout.max_s, 0.0});
  s.ungated_peak_excess_m_s = ungated.peak_excess;
  s.bare_peak_excess_m_s = Gate(r, {s.timeout.max_s, 0.0, false}).peak_excess;
  if (std::isfinite(ungated.last_excess_at) && std::isfinite(ungated.first_rise_after_restart)) {
    s.settle_s = std::max(0.0, ungated.last_excess_at - ungated.first_rise_after_restart);
  }
  const double holdoff_target = std::max(kHoldoffMargin * s.settle_s, 2.0 * s.longest_interval_s) / (1 - s.tolerance);
  s.holdoff = PickRc(holdoff_target, rseries, cseries, s.tolerance);

  // The checks, each at its worst corner.
  const Gated stopping = Gate(r, {s.timeout.max_s, s.holdoff.min_s});
  const Gated late = Gate(r, {s.timeout.min_s, s.holdoff.max_s});
  s.time_to_zero_s = std::isfinite(stopping.last_fall_before_restart) ? stopping.last_fall_before_restart - r.stop_at
                                                                      : std::numeric_limits<double>::infinity();
  s.reacquire_s = std::isfinite(late.first_rise_after_restart) ? late.first_rise_after_restart - r.restart_at
                                                               : std::numeric_limits<double>::infinity();
  s.peak_excess_m_s = std::max(stopping.peak_excess, late.peak_excess);
  s.present = s.timeout.r.value() > 0 && s.holdoff.r.value() > 0;
  if (!s.present) {
    s.message = fmt::format("no R_X·C_X in {:g} kOhm … {:g} MOhm × {:g} nF … {:g} uF reaches the timeout {:.3g} s or "
                            "the hold-off {:.3g} s",
                            kMinRx / 1e3, kMaxRx / 1e6, kMinCx * 1e9, kMaxCx * 1e6, s.timeout.target_s, holdoff_target);
    return s;
  }
  const bool zero_ok = s.time_to_zero_s <= s.time_to_zero_limit_s;
  const bool back_ok = s.reacquire_s <= kReacquireLimitS;
  const bool peak_ok = s.peak_excess_m_s <= kPeakExcessLimitMps;
  s.meets = zero_ok && back_ok && peak_ok;
  std::string failing;
  if (!zero_ok) {
    failing += fmt::format("; MOVING falls {:.3g} s after the wheel stops (limit {:.3g} s = 2/f_emin)",
                           s.time_to_zero_s, s.time_to_zero_limit_s);
  }
  if (!back_ok) failing += fmt::format("; it returns {:.3g} s after the restart (limit {:g} s)", s.reacquire_s, kReacquireLimitS);
  if (!peak_ok) {
    failing += fmt::format("; while up it passes a reading {:.3g} m/s above the true speed (limit {:g} m/s)",
                           s.peak_excess_m_s, kPeakExcessLimitMps);
  }
  const std::string when = s.time_to_zero_s < 0 ? fmt::format("{:.3g} s before the wheel stops", -s.time_to_zero_s)
                                                : fmt::format("{:.3g} s after the wheel stops", s.time_to_zero_s);
  s.message = s.meets ? fmt::format("MOVING falls {} (limit: {:.3g} s after) and returns {:.3g} s after the restart "
                                    "(limit {:g} s); while it is up no reading is more than {:.3g} m/s above the true "
                                    "speed (limit {:g} m/s; {:.3g} m/s without the hold-off, {:.3g} m/s with a bare edge "
                                    "timeout)",
                                    when, s.time_to_zero_limit_s, s.reacquire_s, kReacquireLimitS, s.peak_excess_m_s,
                                    kPeakExcessLimitMps, s.ungated_peak_excess_m_s, s.bare_peak_excess_m_s)
                      : "the standstill detector misses its limits" + failing;
  return s;
}

}  // namespace tachopll
