#include "design/eseries_snap.hpp"

#include <algorithm>

#include "chips/passive_library.hpp"
#include "design/calibration.hpp"
#include "design/complete_design.hpp"
#include "design/vco_sizing.hpp"

namespace tachopll {

double SnapToSeries(double x, ESeries s, double lo, double hi, bool up) {
  const ESeriesNeighbours n = Neighbours(x, s);
  double v = up ? n.above : n.below;
  if (v < lo) v = Neighbours(lo, s).above;
  if (v > hi) v = Neighbours(hi, s).below;
  return v;
}

namespace {

// A capacitor of `role` snapped to the series its dielectric is stocked in (PassiveLibrary).
double SnapC(const DesignContext& c, const char* role, double x, double lo, double hi, bool up) {
  return PassiveLibrary::Builtin().SnapCapacitor(role, x, up, lo, hi, c.spec.parts.smd, c.spec.SupplyMaxV(),
                                                 c.cseries);
}

std::vector<VcoParts> VcoSets(const DesignContext& c, const CircuitDesign& ideal) {
  const VcoCoefficients k = c.chip.vco.CoefficientsAt(c.vdd);
  const double product = (ideal.vco.r1 + k.ron1).value() * (ideal.vco.c1 + k.cp1).value();
  const double c1lo = c.chip.C1Min(c.vdd).value();
  std::vector<VcoParts> vcos;
  for (bool cu : {false, true}) {
    const double c1 = SnapC(c, "timing", ideal.vco.c1.value(), c1lo, c.chip.c1.max, cu);
    if (c.trimmed) {
      // A trimmed R1 is set on the bench: only C1 is a series value; R1's fixed part and the
      // trimmer are chosen around the exact R1 (CompleteDesign).
      VcoParts p;
      p.c1 = Farad(c1);
      p.r1 = Ohm(product / (c1 + k.cp1.value()) - k.ron1.value());
      vcos.push_back(p);
      continue;
    }
    for (bool ru : {false, true}) {
      VcoParts p;
      p.c1 = Farad(c1);
      p.r1 = Ohm(SnapToSeries(product / (c1 + k.cp1.value()) - k.ron1.value(), c.rseries,
                              c.chip.r1.min, c.chip.r1.max, ru));
      vcos.push_back(p);
    }
  }
  return vcos;
}

std::vector<LoopFilterParts> LoopSets(const DesignContext& c, const CircuitDesign& ideal) {
  std::vector<LoopFilterParts> loops;
  const bool lag_lead = ideal.filter.kind == LoopFilterKind::kLagLead;
  const double r4 = lag_lead ? ideal.filter.r4.value() : 0.0;
  const double tau_sum = (ideal.filter.r3.value() + r4) * ideal.filter.c2.value();
  const double tau2 = r4 * ideal.filter.c2.value();
  for (bool cu : {false, true}) {
    const double c2 = SnapC(c, "loop", ideal.filter.c2.value(), 1e-10, 1e-3, cu);
    for (bool ru : {false, true}) {
      LoopFilterParts f = ideal.filter;
      f.c2 = Farad(c2);
      if (!lag_lead) {
        f.r3 = Ohm(SnapToSeries(tau_sum / c2, c.rseries, 100.0, 10e6, ru));
        loops.push_back(f);
        continue;
      }
      for (bool r4u : {false, true}) {
        f.r4 = Ohm(SnapToSeries(tau2 / c2, c.rseries, 10.0, 10e6, r4u));
        // R3 + R4 ≥ 10 kΩ holds after rounding too (the comparator's output current).
        const double r3_min = std::max(10e3 - f.r4.value(), 100.0);
        f.r3 = Ohm(SnapToSeries(std::max(tau_sum / c2 - f.r4.value(), r3_min), c.rseries, r3_min, 10e6, ru));
        loops.push_back(f);
      }
    }
  }
  return loops;
}

std::vector<std::vector<PostFilterStage>> PostSets(const DesignContext& c, const CircuitDesign& ideal) {
  if (ideal.filter.post.empty()) return {{}};
  std::vector<std::vector<PostFilterStage>> posts;
  const PostFilterStage& p = ideal.filter.post.front();
  const double tau = p.TimeConstant(), k = p.Gain();
  for (bool cu : {false, true}) {
    const double c3 = SnapC(c, "post", p.c.value(), 1e-10, 1e-3, cu);
    for (bool ru : {false, true}) {
      PostFilterStage s;
      s.c = Farad(c3);
      // Divider: R5 from the Thevenin resistance, R6 rounded down so that the gain never rises
      // above its target (the ADC's span).
      s.r = Ohm(SnapToSeries(tau / c3 / k, c.rseries, 100.0, 10e6, ru));
      if (k < 1.0) s.shunt = Ohm(SnapToSeries(s.r.value() * k / (1.0 - k), c.rseries, 100.0, 10e6, false));
      posts.push_back({s});
    }
  }
  return posts;
}

}  // namespace

std::vector<CircuitDesign> SnappedNeighbourhood(const DesignContext& c, const CircuitDesign& ideal) {
  std::vector<CircuitDesign> out;
  const std::vector<LoopFilterParts> loops = LoopSets(c, ideal);
  const std::vector<std::vector<PostFilterStage>> posts = PostSets(c, ideal);
  for (const VcoParts& v : VcoSets(c, ideal)) {
    for (const LoopFilterParts& l : loops) {
      for (const auto& post : posts) {
        CircuitDesign d = ideal;
        d.vco = v;
        d.filter = l;
        d.filter.post = post;
        CompleteDesign(c, d);
        out.push_back(d);
      }
    }
  }
  return out;
}

}  // namespace tachopll
