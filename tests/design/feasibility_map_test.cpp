// The feasibility maps against the bounds they draw: the window's (the holes that put f_emin above
// f_vmax, HolesForWindowRatio) and the VCO's usable input range (the lowest speed `check` finds).
#include <catch2/catch.hpp>
#include <cmath>

#include "design/feasibility_map.hpp"
#include "design/spec_check.hpp"
#include "design/vco_range.hpp"
#include "design/vco_sizing.hpp"
#include "test_support.hpp"
#include "window/feasibility.hpp"
#include "window/frequency_window.hpp"

using namespace tachopll;

TEST_CASE("every cell of the holes map left of the window's bound is infeasible, the spec's own cell as check says") {
  const Spec spec = test::PioneerSpec();
  const FeasibilityMap m = MapHolesBySpeed(spec, ChipLibrary::Builtin());
  REQUIRE(m.cell.size() == m.ys.size());
  int window_cells = 0, feasible = 0;
  for (size_t iy = 0; iy < m.ys.size(); ++iy) {
    Spec s = spec;
    s.motion.min_speed = MetresPerSecond(m.ys[iy]);
    const int bound = HolesForWindowRatio(s, ComputeFrequencyWindow(s), 1.0);
    for (size_t ix = 0; ix < m.xs.size(); ++ix) {
      INFO(m.xs[ix] << " holes at " << m.ys[iy] << " m/s (window needs " << bound << "): " << m.cell[iy][ix]);
      if (m.xs[ix] < bound) CHECK_FALSE(m.cell[iy][ix].empty());
      if (m.cell[iy][ix] == "f_vmax >= f_emin") {
        ++window_cells;
        CHECK(m.xs[ix] < bound + 1);
      }
      feasible += m.cell[iy][ix].empty() ? 1 : 0;
    }
  }
  CHECK(window_cells > 0);  // the map reaches the window's bound (lower left)
  CHECK(feasible > 0);
  // A cell's verdict is check's: the spec moved to a cell's values.
  for (size_t iy : {size_t{0}, m.ys.size() / 2, m.ys.size() - 1}) {
    for (size_t ix : {size_t{0}, m.xs.size() / 2, m.xs.size() - 1}) {
      Spec s = spec;
      s.motion.min_speed = MetresPerSecond(m.ys[iy]);
      s.encoder.holes = static_cast<int>(m.xs[ix]);
      INFO(s.encoder.holes << " holes at " << m.ys[iy] << " m/s");
      CHECK(CheckSpec(s, "cell", ChipLibrary::Builtin()).verdict.feasible == m.cell[iy][ix].empty());
    }
  }
}

TEST_CASE("the bandwidth map is infeasible where f_vmax reaches f_emin and feasible where check says so") {
  const Spec spec = test::PioneerSpec();
  const FeasibilityMap m = MapBandwidthBySpeed(spec, ChipLibrary::Builtin());
  for (size_t iy = 0; iy < m.ys.size(); ++iy) {
    Spec s = spec;
    s.motion.min_speed = MetresPerSecond(m.ys[iy]);
    const double f_emin = ComputeFrequencyWindow(s).f_emin.value();
    for (size_t ix = 0; ix < m.xs.size(); ++ix) {
      INFO(m.xs[ix] << " Hz at " << m.ys[iy] << " m/s, f_emin " << f_emin);
      if (m.xs[ix] >= f_emin) CHECK_FALSE(m.cell[iy][ix].empty());
    }
  }
  Spec s = spec;
  s.motion.bandwidth = Hertz(m.xs.back());
  s.motion.min_speed = MetresPerSecond(m.ys.back());
  CHECK(CheckSpec(s, "corner", ChipLibrary::Builtin()).verdict.feasible == m.cell.back().back().empty());
}

TEST_CASE("TopSpanFeasible answers as TopSpan does, across the range's bound and on it") {
  // AssessRange (every map cell, and check) stops the two bisections of TopSpan as soon as their
  // brackets tell the order of the results; it must answer as the full bisections would, also on
  // the bound itself, where the brackets never part. The Pioneer's lowest speed from 0.02 to
  // 1.2 m/s at 5, 12 and 15 V, with and without the trimmer, crosses the bound each way.
  const Spec spec = test::PioneerSpec();
  const ChipModel& chip = *CheckSpec(spec, "test", ChipLibrary::Builtin()).chip;
  int feasible = 0, infeasible = 0;
  for (double vdd : {5.0, 12.0, 15.0}) {
    for (bool trimmed : {false, true}) {
      Spec s = spec;
      s.pll.supply = Volt(vdd);
      const VcoConditions cond = ConditionsFor(s, chip, trimmed);
      const auto both = [&](double v_min) {
        s.motion.min_speed = MetresPerSecond(v_min);
        const FrequencyWindow w = ComputeFrequencyWindow(s);
        const bool full = TopSpan(chip, cond, w, s.pll.supply).feasible();
        INFO(vdd << " V, trimmed " << trimmed << ", v_min " << v_min);
        CHECK(TopSpanFeasible(chip, cond, w, s.pll.supply) == full);
        return full;
      };
      for (int k = 0; k <= 40; ++k) (both(0.02 * std::pow(60.0, k / 40.0)) ? feasible : infeasible) += 1;
      // The bound on v_min (feasible above it), by bisection, and the points next to it.
      double lo = 0.02, hi = 1.2;
      if (both(lo) || !both(hi)) continue;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (both(mid) ? hi : lo) = mid;
      }
      for (double v : {lo, hi, std::nextafter(lo, 0.0), std::nextafter(hi, 2.0)}) both(v);
    }
  }
  CHECK(feasible > 20);
  CHECK(infeasible > 20);
}
