#include "design/method_choice.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "design/board.hpp"
#include "design/designer.hpp"
#include "sim/encoder.hpp"

namespace tachopll {

namespace {

// The firmware methods need the board's input stage only: a Schmitt inverter squaring A (an
// open-collector or slot-sensor edge lasts milliseconds at low speed, and a capture input counts
// every bounce), its 100 nF and the pull-up.
constexpr int kCaptureParts = 3;

MethodRow& RowFor(std::vector<MethodRow>& rows, const MethodResult& m, bool pll, size_t profiles) {
  for (MethodRow& r : rows) {
    if (r.method == m.method && r.holes == m.holes && (!pll || r.front_end == m.front_end)) return r;
  }
  MethodRow r;
  r.method = m.method;
  r.front_end = pll ? m.front_end : "";
  r.holes = m.holes;
  r.chosen = pll && m.chosen;
  r.rel_error.assign(profiles, NAN);
  r.rmse_m_s.assign(profiles, NAN);
  rows.push_back(r);
  return rows.back();
}

bool IsCapture(const MethodRow& r) { return r.method == "T" || r.method == "T-last" || r.method == "MT"; }

}  // namespace

std::string MethodLabel(const MethodRow& row) {
  if (row.method == "PLL") return "PLL " + row.front_end;
  if (row.method == "T") return "T (full cycle)";
  if (row.method == "T-last") return "T (last interval)";
  if (row.method == "MT") return "M/T";
  if (row.method == "tracking-PLL") return "tracking PLL";
  return row.method;
}

MethodTable BuildMethodTable(const Spec& spec, const std::vector<ScenarioResult>& runs,
                             const std::map<std::string, int>& pll_parts,
                             const std::map<std::string, int>& pll_ics, double timer_clock_hz,
                             std::uint64_t seed) {
  MethodTable t;
  t.seed = seed;
  for (const ScenarioResult& run : runs) t.profiles.push_back(run.profile);
  const size_t n = runs.size();
  for (size_t i = 0; i < n; ++i) {
    const ScenarioResult& run = runs[i];
    std::vector<const MethodResult*> plls{&run.pll_method};
    for (const MethodResult& m : run.other_plls) plls.push_back(&m);
    for (const MethodResult* m : plls) {
      if (m->method.empty()) continue;
      MethodRow& r = RowFor(t.rows, *m, true, n);
      r.rel_error[i] = m->metrics.mean_relative_error;
      r.rmse_m_s[i] = m->metrics.rmse_m_s;
      r.locked = r.locked && m->locked;
    }
  }
  for (size_t i = 0; i < n; ++i) {
    for (const MethodResult& m : runs[i].baselines) {
      MethodRow& r = RowFor(t.rows, m, false, n);
      r.rel_error[i] = m.metrics.mean_relative_error;
      r.rmse_m_s[i] = m.metrics.rmse_m_s;
    }
  }
  // The robot's own disc and, for reference, the finest encoder that ran; the holes between
  // (compare runs 38 … 4096) are compare's per-profile tables.
  int finest = spec.encoder.holes;
  for (const MethodRow& r : t.rows) finest = std::max(finest, r.holes);
  std::erase_if(t.rows, [&](const MethodRow& r) { return r.holes != spec.encoder.holes && r.holes != finest; });
  const EncoderModel disc = EncoderModel::FromSpec(spec, 0);
  t.edge_rate_hz = 2.0 * disc.CyclesPerMetre() * spec.motion.max_speed.value();
  const bool fast_edges = t.edge_rate_hz > kCaptureInterruptLimitHz;
  for (MethodRow& r : t.rows) {
    r.same_disc = r.holes == spec.encoder.holes;
    double sum = 0;
    for (double e : r.rel_error) sum += e;
    r.score = r.rel_error.empty() ? NAN : sum / static_cast<double>(r.rel_error.size());
    if (r.method == "PLL") {
      const auto p = pll_parts.find(r.front_end);
      const auto c = pll_ics.find(r.front_end);
      r.parts = p == pll_parts.end() ? 0 : p->second;
      r.ics = c == pll_ics.end() ? 0 : c->second;
      r.cost_class = "analog board";
      // A two-channel encoder's board also makes DIR (design/direction.hpp): one more logic input.
      r.needs = spec.encoder.channels == 2
                    ? "an ADC channel, logic inputs for MOVING and DIR, an edge input below the lowest speed"
                    : "an ADC channel, a logic input for MOVING, an edge input below the lowest speed";
      continue;
    }
    r.parts = kCaptureParts;
    r.ics = 1;
    const double rate = t.edge_rate_hz * r.holes / spec.encoder.holes;
    if (IsCapture(r)) {
      r.cost_class = "firmware: capture timer";
      r.needs = fmt::format("a {:g} MHz capture input on both edges ({} edges/s at the top speed{})",
                            timer_clock_hz / 1e6, rate < 1e3 ? fmt::format("{:.0f}", rate) : fmt::format("{:.3g} k", rate / 1e3),
                            rate > kCaptureInterruptLimitHz ? ": DMA capture, not an interrupt per edge" : "");
    } else if (r.method == "M") {
      r.cost_class = "firmware: counter";
      r.needs = "a hardware counter input, read at the ADC rate";
    } else {
      r.cost_class = "firmware: counter + loop";
      r.needs = fmt::format("a counter on both edges and a loop at {:g} Hz", spec.adc.sample_rate.value());
    }
    if (!r.same_disc) {
      r.cost_class = fmt::format("a {}-line encoder", r.holes);
      r.needs = "the disc replaced; " + r.needs;
    }
  }
  // The built PLL first, then the other front ends, then the rest in the order they ran.
  std::stable_sort(t.rows.begin(), t.rows.end(), [](const MethodRow& a, const MethodRow& b) {
    auto rank = [](const MethodRow& r) { return r.method == "PLL" ? (r.chosen ? 0 : 1) : 2; };
    return rank(a) < rank(b);
  });

  // The choice, on the robot's own disc only (a finer encoder is another robot). The last-interval
  // T method is shown but never recommended: it reads the duty as ½, so its error grows by about
  // 1 % per 1 % of duty error, and a slot sensor's duty moves with the LED, the gap and the
  // temperature; it wins only on a disc whose stated duty is exact.
  // The PLL is the built front end (the one whose BOM and netlist the design writes, chosen on the
  // whole objective: holds, kicks and margins too); the other front ends are shown for reference
  // and stand in only when the built one did not run or lost lock.
  const MethodRow* pll = nullptr;
  const MethodRow* capture = nullptr;
  for (const MethodRow& r : t.rows) {
    if (!r.same_disc || std::isnan(r.score) || r.method == "T-last") continue;
    const bool better = pll == nullptr || (r.chosen && !pll->chosen) || (r.chosen == pll->chosen && r.score < pll->score);
    if (r.method == "PLL" && r.locked && better) pll = &r;
    if (r.method != "PLL" && (capture == nullptr || r.score < capture->score)) capture = &r;
  }
  if (pll == nullptr && capture == nullptr) {
    t.reason = "no method ran on the robot's own disc";
    return t;
  }
  const std::string profiles = fmt::format("{}", fmt::join(t.profiles, " / "));
  // What every recommendation must say: below the lowest speed, at a stop and for the distance
  // travelled the host reads the encoder's edges whichever method it builds.
  const std::string edges_anyway =
      " Either way the host counts the encoder's edges for odometry and below the lowest speed (MOVING "
      "low); a microcontroller method also gives zero speed and, with two channels, the direction from "
      "the same input.";
  const std::string kind = capture != nullptr && IsCapture(*capture) ? "capture" : "method";
  if (pll == nullptr || (capture != nullptr && capture->score <= (1.0 + kPllMustWinBy) * pll->score)) {
    t.recommended = MethodLabel(*capture);
    t.capture_wins = true;
    const double vs = pll == nullptr ? NAN : capture->score / pll->score - 1.0;
    t.reason = pll == nullptr
                   ? fmt::format("No PLL held lock on the {} profiles; the microcontroller method {} does.",
                                 profiles, t.recommended)
                   : fmt::format(
                         "Before building this board: a microcontroller {} wins for this spec. {} on the same "
                         "{}-hole disc reads the {} profiles with a mean relative error of {:.3f} % against "
                         "{:.3f} % for the {} ({}), with {} parts instead of {} and no ADC channel.",
                         kind, t.recommended, spec.encoder.holes, profiles, 100 * capture->score,
                         100 * pll->score, MethodLabel(*pll),
                         vs <= 0 ? fmt::format("{:.0f} % lower", -100 * vs)
                                 : fmt::format("{:.0f} % higher, inside the {:.0f} % the board must win by: a tie "
                                               "that the cheaper method takes",
                                               100 * vs, 100 * kPllMustWinBy),
                         capture->parts, pll->parts);
    if (IsCapture(*capture) && fast_edges) {
      t.reason += fmt::format(" At the top speed the disc gives {:.3g} k edges/s: use a DMA capture or a "
                              "hardware period counter, not an interrupt per edge.",
                              t.edge_rate_hz / 1e3);
    }
    t.reason += edges_anyway;
    return t;
  }
  t.recommended = MethodLabel(*pll);
  const double worse = capture == nullptr ? NAN : capture->score / pll->score - 1.0;
  t.reason = capture == nullptr
                 ? fmt::format("Build the {}: no microcontroller method ran on this disc.", t.recommended)
                 : fmt::format(
                       "Build the {}: on the same {}-hole disc it reads the {} profiles with a mean relative "
                       "error of {:.3f} %; the best microcontroller method, {}, is {:.0f} % higher ({:.3f} %), "
                       "more than the {:.0f} % the board must win by for its {} parts and an ADC channel.",
                       t.recommended, spec.encoder.holes, profiles, 100 * pll->score, MethodLabel(*capture),
                       100 * worse, 100 * capture->score, 100 * kPllMustWinBy, pll->parts);
  if (capture != nullptr && IsCapture(*capture) && fast_edges) {
    t.reason += fmt::format(" The capture would also take {:.3g} k edges/s at the top speed (a DMA capture).",
                            t.edge_rate_hz / 1e3);
  }
  // A front end shown beside it that reads these profiles as well or better: why it is not built.
  const MethodRow* rival = nullptr;
  for (const MethodRow& r : t.rows) {
    if (&r == pll || r.method != "PLL" || !r.same_disc || !r.locked || std::isnan(r.score)) continue;
    if (r.score <= pll->score && (rival == nullptr || r.score < rival->score)) rival = &r;
  }
  if (rival != nullptr && pll->chosen) {
    t.reason += fmt::format(
        " The {} reads these profiles at {:.3f} %, as well or a little better; the design builds the {} because it "
        "chose the front end on its whole objective (the holds, the low-speed step and kick, and the margins too: "
        "\"SIG front end\").",
        MethodLabel(*rival), 100 * rival->score, t.recommended);
  }
  t.reason += edges_anyway;
  return t;
}

void CountFrontEndBoards(const DesignResult& r, std::map<std::string, int>& parts,
                         std::map<std::string, int>& ics) {
  auto count = [&](const Board& b, const std::string& key) {
    parts[key] = static_cast<int>(b.parts.size());
    ics[key] = static_cast<int>(std::count_if(b.parts.begin(), b.parts.end(),
                                              [](const BoardPart& p) { return !p.ref.empty() && p.ref[0] == 'U'; }));
  };
  if (r.front_ends.empty()) {  // a committed design evaluated as it is (verify, compare)
    count(BuildBoard(r), ToString(r.check.spec.pll.front_end));
    return;
  }
  for (const FrontEndOption& o : r.front_ends) {
    if (!o.feasible) continue;
    // The same board around this front end's own parts: the detector, sensor interface and
    // connectors do not depend on it.
    DesignResult other = r;
    other.check.spec = o.spec;
    other.chosen.snapped = o.design;
    count(BuildBoard(other), ToString(o.front_end));
  }
}

MethodTable MethodTableFor(const DesignResult& r, std::uint64_t seed) {
  std::map<std::string, int> parts, ics;
  CountFrontEndBoards(r, parts, ics);
  std::vector<ScenarioResult> runs = r.validation.runs;
  for (ScenarioResult& run : runs) {
    run.other_plls.clear();
    for (const FrontEndOption& o : r.front_ends) {
      if (o.chosen || !o.feasible) continue;
      for (const ProfileScore& s : o.scores) {
        if (s.id != run.id) continue;
        MethodResult m;
        m.method = "PLL";
        m.holes = r.check.spec.encoder.holes;
        m.front_end = ToString(o.front_end);
        m.metrics = s.metrics;
        m.locked = s.locked;
        run.other_plls.push_back(m);
        break;
      }
    }
  }
  return BuildMethodTable(r.check.spec, runs, parts, ics, ScenarioOptions{}.timer_clock_hz, seed);
}

}  // namespace tachopll
