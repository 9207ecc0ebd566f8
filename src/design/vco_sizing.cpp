#include "design/vco_sizing.hpp"

#include <algorithm>
#include <cmath>

namespace tachopll {
namespace {

constexpr double kPreferredR1 = 330e3;  // ≥ 100 k for < 1 % VCO linearity (NX Fig. 14)

// LastTrue's bisection, one step at a time: pred true at lo, false at hi, 50 geometric halvings;
// the result is the final lo. The bracket only narrows (sqrt(lo·hi) rounds into [lo, hi]), so
// the result lies in [Low(), High()] at every step.
template <typename Pred>
class SteppedLastTrue {
 public:
  static constexpr int kSteps = 50;
  SteppedLastTrue(double lo, double hi, Pred pred) : lo_(lo), hi_(hi), pred_(pred) {
    if (!pred_(lo_)) {
      hi_ = lo_;  // the result is lo
      step_ = kSteps;
    } else if (pred_(hi_)) {
      lo_ = hi_;  // the result is hi
      step_ = kSteps;
    }
  }
  bool Done() const { return step_ >= kSteps; }
  void Step() {
    const double mid = std::sqrt(lo_ * hi_);
    (pred_(mid) ? lo_ : hi_) = mid;
    ++step_;
  }
  double Low() const { return lo_; }
  double High() const { return hi_; }
  double Result() const { return lo_; }

 private:
  double lo_, hi_;
  Pred pred_;
  int step_{0};
};

// The largest x in [lo, hi] (log scale) with pred(x) true, for a predicate true below a
// threshold; lo when pred(lo) is false.
template <typename Pred>
double LastTrue(double lo, double hi, Pred pred) {
  SteppedLastTrue<Pred> b(lo, hi, pred);
  while (!b.Done()) b.Step();
  return b.Result();
}

}  // namespace

VcoParts VcoFor(const ChipModel& chip, Volt vdd, double f_top) {
  const VcoCoefficients k = chip.vco.CoefficientsAt(vdd);
  const double drive = k.alpha_per_v * SoftKnee(vdd.value() - k.threshold.value(), k.softness.value());
  const double product = std::max(drive, 1e-9) / f_top;
  double r1 = kPreferredR1;
  double c1 = product / (r1 + k.ron1.value()) - k.cp1.value();
  const double c1_min = chip.C1Min(vdd).value();
  c1 = std::clamp(c1, c1_min, chip.c1.max);
  r1 = std::clamp(product / (c1 + k.cp1.value()) - k.ron1.value(), chip.r1.min, chip.r1.max);
  VcoParts p;
  p.r1 = Ohm(r1);
  p.c1 = Farad(c1);
  return p;
}

VcoParts VcoFor(const DesignContext& c, double f_top) { return VcoFor(c.chip, c.vdd, f_top); }

namespace {

// TopSpan's two conditions on f_top and its search range. A faster VCO (higher f_top) needs less
// VCO_IN: the top constraint holds above a threshold, the bottom one below another.
struct SpanConditions {
  const ChipModel& chip;
  const VcoConditions& cond;
  const FrequencyWindow& w;
  Volt vdd;
  double v_lo, v_hi, fmax, lo, hi;
  SpanConditions(const ChipModel& k, const VcoConditions& c, const FrequencyWindow& window, Volt supply)
      : chip(k), cond(c), w(window), vdd(supply) {
    const auto span = UsableSpan(chip, cond);
    v_lo = span.first;
    v_hi = span.second;
    fmax = w.f_emax.value();
    lo = fmax * 0.1;
    hi = fmax * 1000;
  }
  // min_hz is 1/LastTrue of this over 1/f_top in [1/hi, 1/lo].
  bool ReadsTop(double inv) const {
    const VcoOperatingRange r = OperatingRange(chip, cond, w, VcoFor(chip, vdd, 1.0 / inv));
    return r.v_max <= v_hi && r.top_slow_hz >= 1.05 * fmax;
  }
  // max_hz is LastTrue of this over f_top in [lo, hi].
  bool ReadsBottom(double top) const { return OperatingRange(chip, cond, w, VcoFor(chip, vdd, top)).v_min >= v_lo; }
};

}  // namespace

VcoTopSpan TopSpan(const ChipModel& chip, const VcoConditions& cond, const FrequencyWindow& w, Volt vdd) {
  const SpanConditions k(chip, cond, w, vdd);
  VcoTopSpan s;
  s.min_hz = 1.0 / LastTrue(1.0 / k.hi, 1.0 / k.lo, [&](double inv) { return k.ReadsTop(inv); });
  s.max_hz = LastTrue(k.lo, k.hi, [&](double top) { return k.ReadsBottom(top); });
  return s;
}

bool TopSpanFeasible(const ChipModel& chip, const VcoConditions& cond, const FrequencyWindow& w, Volt vdd) {
  const SpanConditions k(chip, cond, w, vdd);
  const auto reads_top = [&](double inv) { return k.ReadsTop(inv); };
  const auto reads_bottom = [&](double top) { return k.ReadsBottom(top); };
  SteppedLastTrue<decltype(reads_top)> top(1.0 / k.hi, 1.0 / k.lo, reads_top);
  SteppedLastTrue<decltype(reads_bottom)> bottom(k.lo, k.hi, reads_bottom);
  // Both bisections side by side. TopSpan's min_hz = 1/top.Result() lies in
  // [1/top.High(), 1/top.Low()] and its max_hz = bottom.Result() in [bottom.Low(), bottom.High()]
  // at every step (division rounds monotonically): once the two brackets are apart, the order of
  // TopSpan's results is known; a span so narrow that they never part is decided on the same
  // final values TopSpan compares. The feasibility maps ask this of every cell: on the Pioneer's
  // lowest speed from 0.02 to 1.2 m/s it takes 0.05 ms against TopSpan's 0.44 ms (8.8x fewer
  // OperatingRange calls than the full bisections' 2 × 52, a one-off timing).
  while (true) {
    if (1.0 / top.Low() <= bottom.Low()) return true;
    if (1.0 / top.High() > bottom.High()) return false;
    if (top.Done() && bottom.Done()) return 1.0 / top.Result() <= bottom.Result();
    if (!top.Done()) top.Step();
    if (!bottom.Done()) bottom.Step();
  }
}

RangeVerdict AssessRange(const Spec& spec, const ChipModel& chip, const FrequencyWindow& w) {
  RangeVerdict v;
  v.untrimmed = TopSpanFeasible(chip, ConditionsFor(spec, chip, false), w, spec.pll.supply);
  v.trimmed = v.untrimmed || TopSpanFeasible(chip, ConditionsFor(spec, chip, true), w, spec.pll.supply);
  return v;
}

bool UsesTrim(const Spec& spec, const RangeVerdict& verdict) {
  switch (spec.pll.trim) {
    case TrimChoice::kR1: return true;
    case TrimChoice::kNone: return false;
    case TrimChoice::kAuto: return !verdict.untrimmed && verdict.trimmed;
  }
  return false;
}

double AdcSpan(const DesignContext& c) { return std::min(c.spec.adc.vref, c.vdd).value(); }

Readout ChooseReadout(const DesignContext& c, const CircuitDesign& d) {
  if (c.chip.demodulator.kind == DemodulatorKind::kBuffer) return Readout::kPin10;
  // The fast corner needs the lowest VCO_IN for f_emin: the follower's worst offset must leave it
  // 0.2 V visible on pin 10.
  const double v = OperatingRange(c.chip, c.vco_conditions, c.w, d.vco).v_min;
  return v - c.chip.demodulator.offset_max.value() >= 0.2 ? Readout::kPin10 : Readout::kBufferedPin9;
}

}  // namespace tachopll
