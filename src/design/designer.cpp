#include "design/designer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "chips/eseries.hpp"
#include "design/hand_design.hpp"
#include "design/parallel_for.hpp"
#include "sim/profile.hpp"
#include "units/engineering_notation.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {

std::string TopologyName(Topology t) {
  switch (t) {
    case Topology::kPc1Rc: return "PC1 + RC (the paper's)";
    case Topology::kPc1RcPost: return "PC1 + RC + RC post-filter";
    case Topology::kPc2LagLeadPost: return "PC2 + lag-lead + RC post-filter";
  }
  return "?";
}

namespace {

// Impedance levels. PC2 floats between edges, so its 3-state leakage droops C2: the loop runs at
// the lowest impedance the parts allow, R3 + R4 ≥ 10 kΩ (the 4046 output drives ~1 mA) with
// C2 ≤ 10 µF (film or C0G/X7R, non-polarised). R3 for PC1 and the post-filter R are 100 kΩ (the
// ON examples' level). All are snapped afterwards.
constexpr double kLoopOhmsMin = 10e3;
constexpr double kLoopC2Max = 10e-6;
constexpr double kLoopOhms = 100e3;
constexpr double kPostOhms = 100e3;
constexpr double kPreferredR1 = 330e3;  // ≥ 100 k for < 1 % VCO linearity (NX Fig. 14)

struct Context {
  const Spec& spec;
  const ChipModel& chip;
  FrequencyWindow w;
  const Evaluator& evaluator;
  Volt vdd;
  ESeries rseries, cseries;
};

bool HasPost(Topology t) { return t != Topology::kPc1Rc; }
bool IsPc2(Topology t) { return t == Topology::kPc2LagLeadPost; }

// R1 and C1 for a VCO whose nominal f(VDD) is f_top (R2 open): (R1 + Ron)(C1 + Cp) = g(VDD)/f_top.
VcoParts VcoFor(const Context& c, double f_top) {
  const VcoCoefficients k = c.chip.vco.CoefficientsAt(c.vdd);
  const double product = std::max(k.alpha_per_v * c.vdd.value() - k.beta, 1e-9) / f_top;
  double r1 = kPreferredR1;
  double c1 = product / (r1 + k.ron1.value()) - k.cp1.value();
  const double c1_min = c.chip.C1Min(c.vdd).value();
  c1 = std::clamp(c1, c1_min, c.chip.c1.max);
  r1 = std::clamp(product / (c1 + k.cp1.value()) - k.ron1.value(), c.chip.r1.min, c.chip.r1.max);
  VcoParts p;
  p.r1 = Ohm(r1);
  p.c1 = Farad(c1);
  return p;
}

// The VCO at the slow corner: parts at +tolerance, the chip's spread against it, low supply.
double SlowCornerTop(const Context& c, const VcoParts& p) {
  VcoParts slow = p;
  slow.r1 = p.r1 * (1.0 + c.spec.parts.resistor_tolerance);
  slow.c1 = p.c1 * (1.0 + c.spec.parts.capacitor_tolerance);
  const Volt low = c.vdd * (1.0 - c.spec.pll.supply_tolerance);
  return c.chip.vco.Frequency(low, slow, low).value() * (1.0 - c.chip.part_to_part_spread);
}

// The highest readout voltage the ADC may see, and the smallest f(VDD) that keeps f_emax 5 %
// inside the VCO range and the readout under 97 % of the ADC's span at the slow corner.
double AdcSpan(const Context& c) { return std::min(c.spec.adc.vref, c.vdd).value(); }

double MinimumTop(const Context& c) {
  const double fmax = c.w.f_emax.value();
  auto ok = [&](double top) {
    const VcoParts p = VcoFor(c, top);
    if (SlowCornerTop(c, p) < 1.05 * fmax) return false;
    // The slow corner needs the highest VCO_IN for f_emax; scale its f(V) to the corner.
    VcoParts slow = p;
    slow.r1 = p.r1 * (1.0 + c.spec.parts.resistor_tolerance);
    slow.c1 = p.c1 * (1.0 + c.spec.parts.capacitor_tolerance) / (1.0 - c.chip.part_to_part_spread);
    const Volt low = c.vdd * (1.0 - c.spec.pll.supply_tolerance);
    const auto v = c.chip.vco.InputFor(Hertz(fmax), slow, low);
    return v.has_value() && v->value() <= 0.97 * AdcSpan(c);
  };
  double lo = fmax, hi = 20 * fmax;
  if (!ok(hi)) return hi;
  for (int i = 0; i < 50; ++i) {
    const double mid = std::sqrt(lo * hi);
    (ok(mid) ? hi : lo) = mid;
  }
  return hi;
}

// The readout: pin 10 when the 4000B follower's worst offset leaves the slowest speed visible;
// the 74HC buffer always; else VCO_IN through an op-amp buffer.
Readout ChooseReadout(const Context& c, const CircuitDesign& d) {
  if (c.chip.demodulator.kind == "buffer") return Readout::kPin10;
  VcoParts fast = d.vco;
  fast.r1 = d.vco.r1 * (1.0 - c.spec.parts.resistor_tolerance);
  fast.c1 = d.vco.c1 * (1.0 - c.spec.parts.capacitor_tolerance) / (1.0 + c.chip.part_to_part_spread);
  const Volt high = c.vdd * (1.0 + c.spec.pll.supply_tolerance);
  const double v = c.chip.vco.InputFor(c.w.f_emin, fast, high).value_or(Volt(0.0)).value();
  return v - c.chip.demodulator.offset_max.value() >= 0.2 ? Readout::kPin10 : Readout::kBufferedPin9;
}

// x = [ln(f_top/f_emax), PC1: ln f_c | PC2: ln ω_n, ln ζ, (post) ln f_post].
CircuitDesign FromParameters(const Context& c, Topology t, const std::vector<double>& x) {
  CircuitDesign d;
  d.chip = &c.chip;
  d.vdd = c.vdd;
  d.method = "optimised";
  const double f_top = c.w.f_emax.value() * std::exp(x[0]);
  d.vco = VcoFor(c, f_top);
  size_t next = 1;
  if (IsPc2(t)) {
    d.comparator = "PC2";
    d.filter.kind = LoopFilterKind::kLagLead;
    const double wn = std::exp(x[next++]);
    const double zeta = std::exp(x[next++]);
    const double kd = c.chip.phase_comparators.at("PC2").GainVoltsPerRad(c.vdd);
    const double kv = 2 * kPi * c.chip.vco.Gain(c.vdd / 2.0, d.vco, c.vdd).value();
    const double sum = kd * kv / (wn * wn);
    const double tau2 = std::clamp((2 * zeta * wn * sum - 1.0) / (kd * kv), 0.001 * sum, 0.999 * sum);
    const double ohms = std::max(kLoopOhmsMin, sum / kLoopC2Max);
    d.filter.c2 = Farad(sum / ohms);
    d.filter.r4 = Ohm(tau2 / d.filter.c2.value());
    d.filter.r3 = Ohm(ohms - d.filter.r4.value());
  } else {
    d.comparator = "PC1";
    d.filter.kind = LoopFilterKind::kRc;
    const double fc = std::exp(x[next++]);
    d.filter.r3 = Ohm(kLoopOhms);
    d.filter.c2 = Farad(1.0 / (2 * kPi * fc * kLoopOhms));
  }
  if (HasPost(t)) {
    const double fp = std::exp(x[next++]);
    d.filter.post.push_back({Ohm(kPostOhms), Farad(1.0 / (2 * kPi * fp * kPostOhms))});
  }
  d.readout = ChooseReadout(c, d);
  d.calibration = TwoPointCalibration(c.spec, d);
  return d;
}

// The constraints besides the part ranges, each as a relative excess (0 when met).
struct Excess {
  std::string text;
  double amount;
};

std::vector<Excess> Violations(const Context& c, const CircuitDesign& d) {
  std::vector<Excess> v;
  const LoopFigures loop = AnalyseLoop(c.spec, d);
  const double fvmax = c.w.f_vmax.value(), femin = c.w.f_emin.value();
  if (loop.f_c_hz < fvmax) {
    v.push_back({fmt::format("the reading's bandwidth f_c {} is below f_vmax {}",
                             FormatSi(loop.f_c_hz, "Hz"), FormatSi(fvmax, "Hz")),
                 fvmax / std::max(loop.f_c_hz, 1e-9) - 1.0});
  }
  if (loop.ripple_attenuation_db < 3.0) {
    v.push_back({fmt::format("the ripple at the lowest speed ({}) is attenuated only {:.1f} dB "
                             "(f_c must stay below f_emin: at least 3 dB)",
                             FormatSi(loop.ripple_frequency_hz, "Hz"), loop.ripple_attenuation_db),
                 (3.0 - loop.ripple_attenuation_db) / 20.0});
  }
  if (d.comparator == "PC2") {
    // PC2 acts only at encoder edges: a loop faster than ω_in/π at the lowest speed is a sampled
    // loop near its stability limit (Gardner's charge-pump bound, order of magnitude).
    const double limit = kPi * femin;
    if (2 * kPi * loop.natural_frequency_hz > limit) {
      v.push_back({fmt::format("PC2 samples at the encoder edges: ω_n {:.3g} rad/s is above "
                               "π·f_emin = {:.3g} rad/s",
                               2 * kPi * loop.natural_frequency_hz, limit),
                   2 * kPi * loop.natural_frequency_hz / limit - 1.0});
    }
    if (loop.damping_ratio < 0.3 || loop.damping_ratio > 3.0) {
      v.push_back({fmt::format("damping ratio {:.2f} outside 0.3 ... 3", loop.damping_ratio),
                   std::abs(std::log(loop.damping_ratio / std::clamp(loop.damping_ratio, 0.3, 3.0)))});
    }
  }
  if (SlowCornerTop(c, d.vco) < 1.05 * c.w.f_emax.value()) {
    v.push_back({fmt::format("at the slow tolerance corner the VCO tops out at {}, under f_emax "
                             "{} + 5 %",
                             FormatSi(SlowCornerTop(c, d.vco), "Hz"),
                             FormatSi(c.w.f_emax.value(), "Hz")),
                 1.05 * c.w.f_emax.value() / SlowCornerTop(c, d.vco) - 1.0});
  }
  return v;
}

double CostOf(const Context& c, const CircuitDesign& d, std::vector<ProfileScore>* scores_out) {
  const PllCircuit circuit = BuildCircuit(c.spec, d);
  const std::vector<ProfileScore> scores = c.evaluator.Score(circuit);
  std::vector<ProfileScore> scored = scores;
  if (d.comparator == "PC2") {
    // Robustness to the 3-state leakage (the datasheet maximum, either sign), where it hurts
    // most: the hold at the lowest speed, whose edges are furthest apart (the last profile but one).
    const double leak = c.chip.phase_comparators.at("PC2").tristate_leakage.value();
    for (double sign : {-1.0, 1.0}) {
      PllCircuit corner = circuit;
      corner.pc2_leakage = Ampere(sign * leak);
      scored.push_back(c.evaluator.ScoreProfile(corner, c.evaluator.profiles().size() - 2));
    }
  }
  double cost = c.evaluator.Cost(scored);
  for (const Excess& e : Violations(c, d)) cost += c.spec.motion.max_speed.value() * e.amount;
  if (scores_out) *scores_out = scores;
  return cost;
}

double Snap(double x, ESeries s, double lo, double hi, bool up) {
  const ESeriesNeighbours n = Neighbours(x, s);
  double v = up ? n.above : n.below;
  if (v < lo) v = Neighbours(lo, s).above;
  if (v > hi) v = Neighbours(hi, s).below;
  return v;
}

// The joint E-series neighbourhood: each capacitor rounded down and up, and for each, the
// resistor that restores its time constant (or VCO product) rounded down and up.
std::vector<CircuitDesign> Neighbourhood(const Context& c, const CircuitDesign& ideal) {
  const VcoCoefficients k = c.chip.vco.CoefficientsAt(c.vdd);
  const double product = (ideal.vco.r1 + k.ron1).value() * (ideal.vco.c1 + k.cp1).value();
  const double c1lo = c.chip.C1Min(c.vdd).value();
  std::vector<VcoParts> vcos;
  for (bool cu : {false, true}) {
    const double c1 = Snap(ideal.vco.c1.value(), c.cseries, c1lo, c.chip.c1.max, cu);
    for (bool ru : {false, true}) {
      VcoParts p;
      p.c1 = Farad(c1);
      p.r1 = Ohm(Snap(product / (c1 + k.cp1.value()) - k.ron1.value(), c.rseries, c.chip.r1.min,
                      c.chip.r1.max, ru));
      vcos.push_back(p);
    }
  }
  std::vector<LoopFilterParts> loops;
  const double r4 = ideal.filter.kind == LoopFilterKind::kLagLead ? ideal.filter.r4.value() : 0.0;
  const double tau_sum = (ideal.filter.r3.value() + r4) * ideal.filter.c2.value();
  const double tau2 = r4 * ideal.filter.c2.value();
  for (bool cu : {false, true}) {
    const double c2 = Snap(ideal.filter.c2.value(), c.cseries, 1e-10, 1e-3, cu);
    for (bool ru : {false, true}) {
      LoopFilterParts f = ideal.filter;
      f.c2 = Farad(c2);
      if (f.kind == LoopFilterKind::kLagLead) {
        for (bool r4u : {false, true}) {
          f.r4 = Ohm(Snap(tau2 / c2, c.rseries, 10.0, 10e6, r4u));
          f.r3 = Ohm(Snap(std::max(tau_sum / c2 - f.r4.value(), 100.0), c.rseries, 100.0, 10e6, ru));
          loops.push_back(f);
        }
      } else {
        f.r3 = Ohm(Snap(tau_sum / c2, c.rseries, 100.0, 10e6, ru));
        loops.push_back(f);
      }
    }
  }
  std::vector<std::vector<PostFilterStage>> posts{{}};
  if (!ideal.filter.post.empty()) {
    posts.clear();
    const PostFilterStage& p = ideal.filter.post.front();
    const double tau = (p.r * p.c).value();
    for (bool cu : {false, true}) {
      const double c3 = Snap(p.c.value(), c.cseries, 1e-10, 1e-3, cu);
      for (bool ru : {false, true}) {
        posts.push_back({{Ohm(Snap(tau / c3, c.rseries, 100.0, 10e6, ru)), Farad(c3)}});
      }
    }
  }
  std::vector<CircuitDesign> out;
  for (const VcoParts& v : vcos) {
    for (const LoopFilterParts& l : loops) {
      for (const auto& post : posts) {
        CircuitDesign d = ideal;
        d.vco = v;
        d.filter = l;
        d.filter.post = post;
        d.readout = ChooseReadout(c, d);
        d.calibration = TwoPointCalibration(c.spec, d);
        out.push_back(d);
      }
    }
  }
  return out;
}

Candidate Optimise(const Context& c, Topology t, const DesignOptions& options,
                   std::vector<std::pair<CircuitDesign, double>>& pool, int threads) {
  const double top_min = MinimumTop(c) / c.w.f_emax.value();
  std::vector<double> x0{std::log(top_min * 1.1)}, lo{std::log(top_min)},
      hi{std::log(std::max(4.0, top_min * 1.5))};
  const double fvmax = c.w.f_vmax.value(), femin = c.w.f_emin.value();
  if (IsPc2(t)) {
    const double wn_hi = kPi * femin * 1.5;
    x0.insert(x0.end(), {std::log(std::sqrt(2 * kPi * fvmax * wn_hi)), std::log(0.8)});
    lo.insert(lo.end(), {std::log(2 * kPi * fvmax * 0.5), std::log(0.25)});
    hi.insert(hi.end(), {std::log(wn_hi), std::log(3.5)});
  } else {
    x0.push_back(std::log(std::sqrt(fvmax * femin)));
    lo.push_back(std::log(0.1 * fvmax));
    hi.push_back(std::log(2 * femin));
  }
  if (HasPost(t)) {
    x0.push_back(std::log(4 * femin));
    lo.push_back(std::log(fvmax));
    hi.push_back(std::log(100 * femin));
  }
  for (size_t i = 0; i < x0.size(); ++i) x0[i] = std::clamp(x0[i], lo[i], hi[i]);
  const Objective objective = [&](const std::vector<double>& x) {
    return CostOf(c, FromParameters(c, t, x), nullptr);
  };
  // DIRECT-L (global) and BOBYQA (local) draw no random numbers, so topologies can be optimised
  // in parallel and the answer stays the same for the same spec.
  MinimizerOptions mo;
  mo.global_algorithm = "GN_DIRECT_L";
  mo.seed_each_stage = false;
  mo.seed = static_cast<unsigned>(options.seed);
  mo.global_max_evaluations = options.global_evaluations;
  mo.local_max_evaluations = options.local_evaluations;
  mo.relative_tolerance = 1e-4;
  Candidate cand;
  cand.topology = t;
  cand.summary = Minimize(objective, x0, lo, hi, mo);
  cand.ideal = FromParameters(c, t, cand.summary.x);
  cand.ideal_cost = cand.summary.final_cost;
  double best = std::numeric_limits<double>::infinity();
  const std::vector<CircuitDesign> sets = Neighbourhood(c, cand.ideal);
  std::vector<double> costs(sets.size());
  std::vector<std::vector<ProfileScore>> scores(sets.size());
  ParallelFor(static_cast<int>(sets.size()), threads,
              [&](int i) { costs[static_cast<size_t>(i)] = CostOf(c, sets[static_cast<size_t>(i)], &scores[static_cast<size_t>(i)]); });
  for (size_t i = 0; i < sets.size(); ++i) {
    pool.emplace_back(sets[i], costs[i]);
    if (costs[i] < best) {
      best = costs[i];
      cand.snapped = sets[i];
      cand.scores = scores[i];
    }
  }
  cand.cost = best;
  cand.loop = AnalyseLoop(c.spec, cand.snapped);
  for (const Excess& e : Violations(c, cand.snapped)) cand.violations.push_back(e.text);
  return cand;
}

Candidate Score(const Context& c, const CircuitDesign& d, Topology t) {
  Candidate cand;
  cand.topology = t;
  cand.ideal = d;
  cand.snapped = d;
  cand.cost = CostOf(c, d, &cand.scores);
  cand.ideal_cost = cand.cost;
  cand.loop = AnalyseLoop(c.spec, d);
  for (const Excess& e : Violations(c, d)) cand.violations.push_back(e.text);
  return cand;
}

}  // namespace

std::vector<Profile> DesignProfiles(const Spec& spec, const FrequencyWindow& w) {
  std::vector<Profile> p = StandardProfiles(spec, w);
  const double vmin = spec.motion.min_speed.value(), vmax = spec.motion.max_speed.value();
  p.push_back(Profile::Table("hold-min-speed", {{0.0, vmin}, {2.0, vmin}}, Second(2.0)));
  p.push_back(Profile::Table("hold-max-speed", {{0.0, vmax}, {1.0, vmax}}, Second(1.0)));
  return p;
}

double CalibrationResidual(const Spec& spec, const CircuitDesign& d) {
  double worst = 0.0;
  const double vmin = spec.motion.min_speed.value(), vmax = spec.motion.max_speed.value();
  for (int i = 0; i <= 100; ++i) {
    const double u = vmin + (vmax - vmin) * i / 100.0;
    const double v = LockedReadoutVoltage(spec, d, MetresPerSecond(u));
    const double read = (v - d.calibration.offset_v) * d.calibration.speed_m_s_per_v;
    worst = std::max(worst, std::abs(read - u));
  }
  return worst;
}

DesignResult RunDesign(const Spec& spec, const std::string& source, const ChipLibrary& chips,
                       const DesignOptions& options) {
  DesignResult r;
  r.check = CheckSpec(spec, source, chips);
  r.feasible = r.check.verdict.feasible;
  for (const Finding& f : r.check.verdict.findings) {
    r.reasons.push_back((f.severity == Severity::kInfeasible ? "infeasible: " : "warning: ") + f.text);
  }
  if (!r.feasible) return r;

  const FrequencyWindow& w = r.check.window;
  const std::vector<Profile> profiles = DesignProfiles(spec, w);
  const Evaluator evaluator(spec, profiles, options.seed);
  Context c{spec, *r.check.chip, w, evaluator, spec.pll.supply,
            ParseESeries(spec.parts.resistor_series).value_or(ESeries::kE24),
            ParseESeries(spec.parts.capacitor_series).value_or(ESeries::kE12)};

  std::vector<Topology> topologies;
  const PhaseComparatorChoice pc = spec.pll.phase_comparator;
  const LoopFilterChoice lf = spec.pll.loop_filter;
  if (pc != PhaseComparatorChoice::kPc2 && lf != LoopFilterChoice::kLagLead) {
    topologies.push_back(Topology::kPc1Rc);
    topologies.push_back(Topology::kPc1RcPost);
  }
  if (pc != PhaseComparatorChoice::kPc1 && lf != LoopFilterChoice::kRc) {
    topologies.push_back(Topology::kPc2LagLeadPost);
  }
  if (topologies.empty()) {
    r.reasons.push_back(
        "infeasible: pll.phase_comparator and pll.loop_filter name no topology tachopll designs "
        "(PC1 with rc, PC2 with lag-lead)");
    r.feasible = false;
    return r;
  }
  // One thread per topology while there are enough; the snapping inside uses what is left.
  std::vector<Candidate> found(topologies.size());
  std::vector<std::vector<std::pair<CircuitDesign, double>>> pools(topologies.size());
  const int outer = std::min<int>(options.threads, static_cast<int>(topologies.size()));
  ParallelFor(static_cast<int>(topologies.size()), outer, [&](int i) {
    found[static_cast<size_t>(i)] = Optimise(c, topologies[static_cast<size_t>(i)], options,
                                             pools[static_cast<size_t>(i)],
                                             std::max(1, options.threads / outer));
  });
  std::vector<std::pair<CircuitDesign, double>> pool;
  for (size_t i = 0; i < topologies.size(); ++i) {
    r.candidates.push_back(found[i]);
    pool.insert(pool.end(), pools[i].begin(), pools[i].end());
  }

  // The datasheet procedure, scored the same way: the optimiser must never be worse than it.
  bool first_hand = true;
  for (Topology t : topologies) {
    if (t == Topology::kPc1RcPost) continue;
    const bool pc2 = IsPc2(t);
    const Candidate hand =
        Score(c, HandDesign(spec, c.chip, pc2 ? "PC2" : "PC1", pc2 ? LoopFilterKind::kLagLead : LoopFilterKind::kRc), t);
    if (first_hand || hand.cost < r.hand.cost) r.hand = hand;
    first_hand = false;
  }

  std::sort(r.candidates.begin(), r.candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  r.chosen = r.candidates.front();
  if (r.hand.cost < r.chosen.cost) {
    r.chosen = r.hand;
    r.reasons.push_back("note: the datasheet-procedure design scored better than the optimiser's; it is kept");
  }
  std::sort(pool.begin(), pool.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  // The runner-up sets, each once (rounding an exact series value down and up gives it twice).
  auto same_parts = [&](const CircuitDesign& a, const CircuitDesign& b) {
    const std::vector<Component> ca = a.Components(spec), cb = b.Components(spec);
    if (ca.size() != cb.size() || a.comparator != b.comparator) return false;
    for (size_t i = 0; i < ca.size(); ++i) {
      if (ca[i].ref != cb[i].ref || ca[i].value != cb[i].value) return false;
    }
    return true;
  };
  for (const auto& [d, cost] : pool) {
    if (r.alternatives.size() >= 3) break;
    if (same_parts(d, r.chosen.snapped)) continue;
    bool seen = false;
    for (const auto& [other, other_cost] : r.alternatives) seen = seen || same_parts(d, other);
    if (!seen) r.alternatives.emplace_back(d, cost);
  }

  // The extra check outside the optimisation: lock at the spec's acceleration limits.
  const std::vector<Profile> extra{NamedProfile("ramp", spec, w)};
  const Evaluator extra_evaluator(spec, extra, options.seed);
  r.extra_scores = extra_evaluator.Score(BuildCircuit(spec, r.chosen.snapped));
  std::vector<ProfileScore> all = r.chosen.scores;
  all.insert(all.end(), r.extra_scores.begin(), r.extra_scores.end());
  r.nominal_pass = MeetsRequirements(spec, all);
  for (const std::string& v : r.chosen.violations) r.reasons.push_back("warning: " + v);
  for (const ProfileScore& s : all) {
    if (!s.locked) r.reasons.push_back(fmt::format("fails: loses lock on the {} profile ({} cycle slips)", s.profile, s.cycle_slips));
    if (s.metrics.rmse_m_s > spec.requirements.max_error.value()) {
      r.reasons.push_back(fmt::format("fails: RMSE {:.4g} m/s on the {} profile exceeds requirements.max_error_m_s {} m/s",
                                      s.metrics.rmse_m_s, s.profile, spec.requirements.max_error.value()));
    }
    if (!s.steady && s.metrics.lag_s > spec.requirements.max_lag.value()) {
      r.reasons.push_back(fmt::format("fails: lag {:.3g} s on the {} profile exceeds requirements.max_lag_s {} s",
                                      s.metrics.lag_s, s.profile, spec.requirements.max_lag.value()));
    }
  }
  r.tolerance = RunMonteCarlo(spec, r.chosen.snapped, evaluator, options.monte_carlo_builds,
                              options.seed, options.threads);
  if (r.tolerance.yield < options.min_yield) {
    r.reasons.push_back(fmt::format("fails: tolerance yield {:.1f} % is below {:.0f} % ({} of {} builds meet the spec; worst RMSE {:.4g} m/s)",
                                    100 * r.tolerance.yield, 100 * options.min_yield, r.tolerance.passed,
                                    r.tolerance.builds, r.tolerance.worst_rmse_m_s));
  }
  r.meets_spec = r.nominal_pass && r.tolerance.yield >= options.min_yield;
  r.calibration_residual_m_s = CalibrationResidual(spec, r.chosen.snapped);
  r.components = r.chosen.snapped.Components(spec);
  for (Component& comp : r.components) {
    for (const Component& id : r.chosen.ideal.Components(spec)) {
      if (id.ref == comp.ref) comp.ideal = id.value;
    }
  }
  const LoopFigures& lf_fig = r.chosen.loop;
  r.tradeoff = fmt::format(
      "The objective is the mean RMSE of the reading over the validation profiles (ADC "
      "quantisation, comparator ripple, tracking error and lag together). A narrower loop would "
      "cut the ripple (now attenuated {:.1f} dB at the lowest speed) but lag the speed steps more; "
      "a wider one tracks faster and lets more ripple through. The chosen loop: f_n {}, zeta "
      "{:.2f}, reading bandwidth f_c {}.",
      lf_fig.ripple_attenuation_db, FormatSi(lf_fig.natural_frequency_hz, "Hz"),
      lf_fig.damping_ratio, FormatSi(lf_fig.f_c_hz, "Hz"));
  if (r.chosen.topology == Topology::kPc1Rc || r.chosen.topology == Topology::kPc1RcPost) {
    if (lf_fig.damping_ratio < 0.3) {
      r.reasons.push_back(fmt::format(
          "warning: PC1 with a first-order RC cannot reach the datasheet's zeta 0.7 inside the "
          "window: zeta = 1/(2 sqrt(K_d K_v tau)) = {:.2f}; the loop rings at about {} after "
          "speed steps (the simulation includes it)",
          lf_fig.damping_ratio, FormatSi(lf_fig.natural_frequency_hz, "Hz")));
    }
  }
  return r;
}

}  // namespace tachopll
