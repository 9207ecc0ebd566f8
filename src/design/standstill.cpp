#include "design/standstill.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "chips/eseries.hpp"
#include "chips/ic_catalog.hpp"
#include "chips/passive_library.hpp"
#include "sim/experiment.hpp"

namespace tachopll {
namespace {

// How much longer than the shortest reachable pulse a pair may be and still be taken for a
// smaller C_X: 10 %, so that a C0G value (to 100 nF leaded, orderable by part number) is taken
// over a film one where R_X's 1 MΩ ceiling would otherwise push C_X up a step (the Pioneer's
// timeout: 68 nF C0G against 150 nF polypropylene).
constexpr double kPairWindow = 1.10;

// The E-series R_X·C_X pair whose shortest pulse (the chip's low ratio at that C_X, less
// `tolerance`) reaches `target_s`: among the pairs inside the ranges within kPairWindow of the
// smallest such shortest pulse, the one with the smallest C_X (a film or C0G part stays small and cheap);
// R_X and C_X from the spec's series, C_X where a timing dielectric is sold for the mounting.
MonostableParts PickRc(double target_s, ESeries rseries, ESeries cseries, double tolerance, bool smd, double vmax) {
  const PulseWidthLaw& law = MonostableLaw();
  MonostableParts m;
  m.target_s = target_s;
  std::vector<std::pair<double, double>> pairs;  // (R, C)
  const auto low = [&](double c) { return law.Ratio(c, false) * (1 - tolerance); };
  for (double c : ValuesBetween(kMinCx, kMaxCx, cseries)) {
    // Only values a timing dielectric (C0G, film) is sold at for this mounting.
    if (PassiveLibrary::Builtin().DielectricFor("timing", c, smd, vmax) == nullptr) continue;
    // Only stock values: a WIMA film capacitor at an E12 step is made to order.
    const ESeries stock = PassiveLibrary::Builtin().StockSeries("timing", c, smd, vmax, cseries);
    if (stock != cseries && !InSeries(c, stock)) continue;
    const double r_needed = std::max(target_s / (c * low(c)), kMinRx);
    if (r_needed > kMaxRx) continue;
    double r = Nearest(r_needed, rseries);
    if (r < r_needed * (1 - 1e-12)) r = Step(r, rseries, 1);
    if (r > kMaxRx * (1 + 1e-12)) continue;
    pairs.push_back({r, c});
  }
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [r, c] : pairs) best = std::min(best, r * c * low(c));
  for (const auto& [r, c] : pairs) {
    if (r * c * low(c) <= best * kPairWindow && (m.c.value() == 0.0 || c < m.c.value())) {
      m.r = Ohm(r);
      m.c = Farad(c);
    }
  }
  m.nominal_s = m.r.value() * m.c.value();
  if (m.c.value() > 0) {
    m.chip_min_ratio = law.Ratio(m.c.value(), false);
    m.chip_max_ratio = law.Ratio(m.c.value(), true);
  }
  m.min_s = m.nominal_s * m.chip_min_ratio * (1 - tolerance);
  m.max_s = m.nominal_s * m.chip_max_ratio * (1 + tolerance);
  return m;
}

// One run through standstill: its readings (magnitudes) against |u|, and each stop (the wheel at
// rest: |u| < 1 % of the lowest speed once the reference is 0) with the restart that ends it
// (the reference leaving 0).
struct StopRun {
  std::vector<double> t, truth, reading;
  const std::vector<EncoderEdge>* edges{nullptr};
  double t_begin{0.0};
  std::vector<std::pair<double, double>> stops;  // (stop_at, restart_at)
};

StopRun MakeRun(const PreparedProfile& q, const PllRunResult& run, double vmin) {
  StopRun r;
  r.t = q.t;
  r.truth = q.truth;
  for (double& u : r.truth) u = std::abs(u);
  r.reading = Speeds(run);
  r.edges = &q.edges;
  r.t_begin = q.t_begin;
  size_t k = 0;
  const size_t n = q.t.size();
  while (k < n) {
    while (k < n && q.reference[k] != 0.0) ++k;  // to the next zero plateau of the reference
    while (k < n && q.reference[k] == 0.0 && std::abs(q.truth[k]) >= 0.01 * vmin) ++k;
    if (k >= n || q.reference[k] != 0.0) continue;
    const double stop_at = q.t[k];
    while (k < n && q.reference[k] == 0.0) ++k;
    if (k >= n) break;
    r.stops.push_back({stop_at, q.t[k - 1]});
  }
  return r;
}

// MOVING over a run for one timing, and the worst figures over its stops.
struct Gated {
  double time_to_zero{-std::numeric_limits<double>::infinity()};
  double reacquire{0.0};
  double settle{0.0};       // rate check back → the last reading too high while MOVING
  double peak_excess{0.0};  // while MOVING, anywhere in the run
};

Gated Gate(const StopRun& run, const StandstillTiming& timing) {
  Gated g;
  const StandstillFlags flags = DetectStandstill(*run.edges, run.t_begin, run.t, timing);
  for (size_t i = 0; i < run.stops.size(); ++i) {
    const auto [stop_at, restart_at] = run.stops[i];
    const double next = i + 1 < run.stops.size() ? run.stops[i + 1].first : std::numeric_limits<double>::infinity();
    double last_fall = NAN, first_rise = NAN, last_excess = NAN;
    for (double f : flags.falls) {
      if (f < restart_at) last_fall = f;
    }
    for (double r : flags.rises) {
      if (r >= restart_at) {
        first_rise = r;
        break;
      }
    }
    for (size_t k = 0; k < run.t.size(); ++k) {
      if (flags.moving[k] && run.t[k] >= restart_at && run.t[k] < next &&
          run.reading[k] - run.truth[k] > kPeakExcessLimitMps) {
        last_excess = run.t[k];
      }
    }
    g.time_to_zero = std::max(g.time_to_zero, std::isfinite(last_fall) ? last_fall - stop_at
                                                                       : std::numeric_limits<double>::infinity());
    g.reacquire = std::max(g.reacquire, std::isfinite(first_rise) && first_rise < next
                                            ? first_rise - restart_at
                                            : std::numeric_limits<double>::infinity());
    if (std::isfinite(last_excess) && std::isfinite(first_rise)) g.settle = std::max(g.settle, last_excess - first_rise);
  }
  for (size_t k = 0; k < run.t.size(); ++k) {
    if (flags.moving[k]) g.peak_excess = std::max(g.peak_excess, run.reading[k] - run.truth[k]);
  }
  return g;
}

// The worst of each figure over the runs.
Gated Worst(const std::vector<StopRun>& runs, const StandstillTiming& timing) {
  Gated w;
  for (const StopRun& r : runs) {
    const Gated g = Gate(r, timing);
    w.time_to_zero = std::max(w.time_to_zero, g.time_to_zero);
    w.reacquire = std::max(w.reacquire, g.reacquire);
    w.settle = std::max(w.settle, g.settle);
    w.peak_excess = std::max(w.peak_excess, g.peak_excess);
  }
  return w;
}

}  // namespace

const PulseWidthLaw& MonostableLaw() {
  const IcPart* ic = IcCatalog::Builtin().Find(kMonostablePart);
  if (ic == nullptr || ic->pulse_width.points.empty()) {
    throw std::logic_error(std::string("datasheets/logic.json: ") + kMonostablePart + " has no pulse_width");
  }
  return ic->pulse_width;
}

StandstillDesign DesignStandstill(const Spec& spec, const CircuitDesign& design, const FrequencyWindow& w,
                                  std::uint64_t seed) {
  StandstillDesign s;
  // The encoder's own frequency at the lowest speed (the window's is SIG's, ×2 or ×4 behind a doubler).
  s.f_emin_hz = DiscFrequency(spec, spec.motion.min_speed).value();
  s.time_to_zero_limit_s = kTimeToZeroPeriods / s.f_emin_hz;
  const ESeries rseries = ParseESeries(spec.parts.resistor_series).value_or(ESeries::kE24);
  const ESeries cseries = ParseESeries(spec.parts.capacitor_series).value_or(ESeries::kE12);
  s.tolerance = spec.parts.resistor_tolerance + spec.parts.capacitor_tolerance + MonostableLaw().temperature_error;

  // The hold at the lowest speed sizes the timeout; the stop and the reverse run (two stops,
  // the second after a backward leg) size the hold-off and check both.
  // The hold spans at least 1.1 turns of the encoder, so that every hole's gap is in it (the design
  // experiment's hold can be shorter for a fast encoder, NamedProfile).
  const Profile named_hold = NamedProfile(ProfileId::kHoldMinSpeed, spec, w);
  const double turn = spec.encoder.holes * Multiplier(spec.pll.front_end) / w.f_emin.value();
  const double hold_s = std::max(named_hold.duration().value(), 1.1 * turn);
  const Profile hold_profile =
      hold_s > named_hold.duration().value()
          ? Profile::Table("hold-min-speed", {{0.0, spec.motion.min_speed.value()}, {hold_s, spec.motion.min_speed.value()}},
                           Second(hold_s), ProfileId::kHoldMinSpeed)
          : named_hold;
  const Experiment ex(spec, {hold_profile, NamedProfile(ProfileId::kStop, spec, w), NamedProfile(ProfileId::kReverse, spec, w)},
                      seed);
  const PllCircuit circuit = BuildCircuit(spec, design);
  // The timeout: above the longest interval at the lowest speed at its low corner, so that a
  // wheel at the lowest speed never reads as stopped.
  const PreparedProfile& hold = ex.at(0);
  s.longest_interval_s = LongestRiseInterval(hold.edges, 0.0, hold.t_end);
  s.timeout = PickRc(kTimeoutMargin * s.longest_interval_s, rseries, cseries, s.tolerance, spec.parts.smd,
                     spec.SupplyMaxV());

  const double vmin = spec.motion.min_speed.value();
  std::vector<PllRunResult> pll;
  std::vector<StopRun> runs;
  for (size_t i : {size_t{1}, size_t{2}}) pll.push_back(ex.RunProfile(circuit, i).pll);
  for (size_t i = 0; i < pll.size(); ++i) runs.push_back(MakeRun(ex.at(i + 1), pll[i], vmin));
  if (!runs[0].stops.empty()) {
    s.stop_at_s = runs[0].stops[0].first;
    s.restart_at_s = runs[0].stops[0].second;
  }

  // The hold-off: long enough to mask the reading's settling once the rate check passes again
  // (earliest corner: the longest timeout passes it first), never shorter than two intervals.
  const Gated ungated = Worst(runs, {s.timeout.max_s, 0.0});
  s.ungated_peak_excess_m_s = ungated.peak_excess;
  s.bare_peak_excess_m_s = Worst(runs, {s.timeout.max_s, 0.0, false}).peak_excess;
  s.settle_s = ungated.settle;
  const double holdoff_target = std::max(kHoldoffMargin * s.settle_s, 2.0 * s.longest_interval_s);
  s.holdoff = PickRc(holdoff_target, rseries, cseries, s.tolerance, spec.parts.smd, spec.SupplyMaxV());

  // The checks, each at its worst corner.
  const Gated stopping = Worst(runs, {s.timeout.max_s, s.holdoff.min_s});
  const Gated late = Worst(runs, {s.timeout.min_s, s.holdoff.max_s});
  s.time_to_zero_s = stopping.time_to_zero;
  s.reacquire_s = late.reacquire;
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
