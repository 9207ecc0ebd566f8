// Fits the VCO law of a chip (src/chips/vco_law.hpp) to the digitised datasheet curves of its
// datasheets/*.json and prints the "fit" block to paste into that file. Run by scripts/fit-vco.
//
// Objective: Σ ln(f_law/f_digitised)² over the points in the fit domain. The 4000B law is fitted
// per supply (its gain depends on VDD). The 74HC law shares the R1-term coefficients across
// supplies where the figures allow it (on-resistance, parasitic capacitance, delay); its slope and
// zero (a, v0) and the offset (R2) term are fitted per supply, because Figs 11–13 show f0·R1·C1
// rising with VCC beyond what VCO_IN = VCC/2 alone explains.
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "chips/chip_library.hpp"
#include "design/nlopt_minimizer.hpp"

using namespace tachopll;

namespace {

struct Param {
  const char* name;
  double lo, hi;
  bool log_scale;
  bool shared_for_hc;
};

// Order: k1 (or a), v0, ron1, cp1, k2, ron2, cp2, td.
const Param kParams[] = {
    {"k1", 0.05, 20.0, true, false},      {"v0", -1.0, 1.0, false, true},
    {"ron1_ohm", 0.0, 20e3, false, true}, {"cp1_f", 0.0, 60e-12, false, true},
    {"k2", 0.05, 20.0, true, false},      {"ron2_ohm", 0.0, 20e3, false, false},
    {"cp2_f", 0.0, 60e-12, false, false}, {"td_s", 0.0, 300e-9, false, true}};
constexpr int kCount = 8;

double Decode(const Param& p, double x) {
  return p.log_scale ? std::exp(std::log(p.lo) + x * (std::log(p.hi) - std::log(p.lo)))
                     : p.lo + x * (p.hi - p.lo);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fit_vco_law datasheets/<chip>.json\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  std::stringstream text;
  text << in.rdbuf();
  const ChipModel chip = ParseChipModel(argv[1], text.str());
  const bool hc = chip.vco.kind() == VcoLawKind::k74HC;

  std::vector<double> supplies;
  for (const DigitisedCurve& c : chip.digitised) {
    if (std::find(supplies.begin(), supplies.end(), c.supply.value()) == supplies.end()) {
      supplies.push_back(c.supply.value());
    }
  }
  std::sort(supplies.begin(), supplies.end());
  const size_t ns = supplies.size();

  // Slot of parameter p at supply s in the optimisation vector.
  std::vector<std::vector<int>> slot(kCount, std::vector<int>(ns));
  int n = 0;
  for (int p = 0; p < kCount; ++p) {
    const bool shared = hc ? kParams[p].shared_for_hc : false;
    const bool unused = !hc && p == 1;  // the 4000B law has no v0
    for (size_t s = 0; s < ns; ++s) {
      slot[p][s] = unused ? -1 : (shared && s > 0 ? slot[p][0] : n++);
    }
  }

  auto law_of = [&](const std::vector<double>& x) {
    std::vector<Table1D> t(kCount, Table1D{supplies, std::vector<double>(ns, 0.0)});
    for (int p = 0; p < kCount; ++p) {
      for (size_t s = 0; s < ns; ++s) {
        t[p].y[s] = slot[p][s] < 0 ? 0.0 : Decode(kParams[p], x[slot[p][s]]);
      }
    }
    return VcoLaw(chip.vco.kind(), t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7]);
  };
  auto for_each_point = [&](auto&& fn) {
    for (const DigitisedCurve& c : chip.digitised) {
      for (const auto& [x, f] : c.points) {
        if (!chip.InFitDomain(c, x)) continue;
        const auto [parts, vin] = chip.PointConditions(c, x);
        fn(c, parts, vin, f);
      }
    }
  };
  const Objective cost = [&](const std::vector<double>& x) {
    const VcoLaw law = law_of(x);
    double sum = 0.0;
    for_each_point([&](const DigitisedCurve& c, const VcoParts& parts, Volt vin, double f) {
      const double r = std::log(law.Frequency(vin, parts, c.supply).value() / f);
      sum += r * r;
    });
    return sum;
  };

  MinimizerOptions options;
  options.global_max_evaluations = 40000;
  options.local_max_evaluations = 20000;
  options.relative_tolerance = 1e-10;
  const std::vector<double> x0(static_cast<size_t>(n), 0.5);
  const MinimizationSummary summary = Minimize(cost, x0, std::vector<double>(x0.size(), 0.0),
                                               std::vector<double>(x0.size(), 1.0), options);
  const VcoLaw law = law_of(summary.x);
  // Errors are stated separately for the R1 (gain) curves and the R2 (offset) curves: the design
  // leans on the gain, and the offset figures of some datasheets disagree among themselves.
  double worst[2] = {0.0, 0.0}, sum2[2] = {0.0, 0.0};
  int count[2] = {0, 0};
  for_each_point([&](const DigitisedCurve& c, const VcoParts& parts, Volt vin, double f) {
    const double e = law.Frequency(vin, parts, c.supply).value() / f - 1.0;
    const int g = std::isfinite(parts.r1.value()) ? 0 : 1;
    worst[g] = std::max(worst[g], std::abs(e));
    sum2[g] += e * e;
    ++count[g];
    if (std::getenv("FIT_VERBOSE") != nullptr) {
      std::cerr << fmt::format("  {:<14} VDD {:>4} R1 {:>8.3g} R2 {:>8.3g} C1 {:>8.3g} V {:>5.2f}: "
                               "{:>10.4g} Hz vs {:>10.4g} ({:+.1f} %)\n",
                               c.figure, c.supply.value(), parts.r1.value(), parts.r2.value(),
                               parts.c1.value(), vin.value(), f * (1 + e), f, 100 * e);
    }
  });
  std::cerr << summary.BriefReport() << "\n";
  for (int g = 0; g < 2; ++g) {
    std::cerr << fmt::format("{} {} points: max |error| {:.2f} %, RMS {:.2f} %\n", count[g],
                             g == 0 ? "gain (R1)" : "offset (R2)", 100 * worst[g],
                             100 * std::sqrt(sum2[g] / std::max(count[g], 1)));
  }

  std::string block = "\"fit\": {\"supply_v\": [";
  for (size_t s = 0; s < ns; ++s) block += fmt::format("{}{}", s ? ", " : "", supplies[s]);
  block += "]";
  for (int p = 0; p < kCount; ++p) {
    if (!hc && p == 1) continue;
    const char* name = (hc && p == 0) ? "a" : kParams[p].name;
    block += fmt::format(", \"{}\": [", name);
    for (size_t s = 0; s < ns; ++s) {
      block += fmt::format("{}{:.5g}", s ? ", " : "", Decode(kParams[p], summary.x[slot[p][s]]));
    }
    block += "]";
  }
  // The stated bounds: the measured worst errors rounded up to the next whole percent.
  block += fmt::format(
      ", \"max_rel_error\": {:.4f}, \"stated_bound\": {:.2f}, \"offset_max_rel_error\": {:.4f}, "
      "\"offset_stated_bound\": {:.2f}}}",
      worst[0], std::ceil(100 * worst[0] + 1e-9) / 100, worst[1],
      std::ceil(100 * worst[1] + 1e-9) / 100);
  std::cout << block << "\n";
  return 0;
}
