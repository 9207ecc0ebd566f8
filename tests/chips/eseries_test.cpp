#include "chips/eseries.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <map>

namespace tachopll {
namespace {

// IEC 60063 defines E48…E192 as 10^(i/N) rounded to three significant digits, with one
// historical exception (E192: 9.20, where the formula gives 9.19). E6…E24 are 10^(i/N) rounded
// to two digits except the historical values below (the standard's Table 1 vs the formula).
double Formula(int i, int n) {
  const double digits = n <= 24 ? 10.0 : 100.0;
  return std::round(std::pow(10.0, static_cast<double>(i) / n) * digits) / digits;
}

const std::map<int, std::map<int, double>> kHistoricalExceptions{
    {6, {{3, 3.3}, {4, 4.7}}},
    {12, {{5, 2.7}, {6, 3.3}, {7, 3.9}, {8, 4.7}, {11, 8.2}}},
    {24, {{10, 2.7}, {11, 3.0}, {12, 3.3}, {13, 3.6}, {14, 3.9}, {15, 4.3}, {16, 4.7}, {22, 8.2}}},
    {48, {}},
    {96, {}},
    {192, {{185, 9.2}}}};

}  // namespace

TEST_CASE("Every E-series table equals IEC 60063: the formula plus its historical exceptions") {
  const std::vector<std::pair<ESeries, int>> all{{ESeries::kE6, 6},   {ESeries::kE12, 12},
                                                 {ESeries::kE24, 24}, {ESeries::kE48, 48},
                                                 {ESeries::kE96, 96}, {ESeries::kE192, 192}};
  for (const auto& [series, n] : all) {
    INFO(ToString(series));
    const std::vector<double>& t = DecadeValues(series);
    REQUIRE(t.size() == static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      const auto& ex = kHistoricalExceptions.at(n);
      const double expected = ex.count(i) ? ex.at(i) : Formula(i, n);
      INFO("index " << i);
      CHECK(t[static_cast<size_t>(i)] == Approx(expected).epsilon(1e-12));
    }
  }
}

TEST_CASE("Coarser series are subsets of finer ones") {
  auto subset = [](ESeries coarse, ESeries fine) {
    for (double v : DecadeValues(coarse)) {
      bool found = false;
      for (double w : DecadeValues(fine)) found |= std::abs(v - w) < 1e-9;
      if (!found) return false;
    }
    return true;
  };
  CHECK(subset(ESeries::kE6, ESeries::kE12));
  CHECK(subset(ESeries::kE12, ESeries::kE24));
  CHECK(subset(ESeries::kE48, ESeries::kE96));
  CHECK(subset(ESeries::kE96, ESeries::kE192));
}

TEST_CASE("Nearest value and neighbours, across decades") {
  CHECK(Nearest(4500, ESeries::kE12) == Approx(4700));
  CHECK(Nearest(4200, ESeries::kE12) == Approx(3900));  // log midpoint of 3.9k–4.7k is 4.28k
  CHECK(Nearest(9.6e3, ESeries::kE24) == Approx(10e3));
  CHECK(Nearest(795.8e-9, ESeries::kE12) == Approx(820e-9));
  CHECK(Nearest(2.2e-6, ESeries::kE6) == Approx(2.2e-6));
  const ESeriesNeighbours n = Neighbours(2.5e3, ESeries::kE24);
  CHECK(n.below == Approx(2.4e3));
  CHECK(n.above == Approx(2.7e3));
  const ESeriesNeighbours on = Neighbours(4.7e-9, ESeries::kE12);
  CHECK(on.below == Approx(4.7e-9));
  CHECK(on.above == Approx(4.7e-9));
  const ESeriesNeighbours wrap = Neighbours(9.5e3, ESeries::kE24);
  CHECK(wrap.below == Approx(9.1e3));
  CHECK(wrap.above == Approx(10e3));
}

TEST_CASE("Stepping through the series") {
  CHECK(Step(10e3, ESeries::kE24, 1) == Approx(11e3));
  CHECK(Step(10e3, ESeries::kE24, -1) == Approx(9.1e3));
  CHECK(Step(9.88e3, ESeries::kE192, 1) == Approx(10e3));
  CHECK(Step(1e-9, ESeries::kE6, -2) == Approx(470e-12));
  const std::vector<double> v = ValuesBetween(10e3, 100e3, ESeries::kE6);
  REQUIRE(v.size() == 7);
  CHECK(v.front() == Approx(10e3));
  CHECK(v.back() == Approx(100e3));
}

TEST_CASE("A tolerance covers a symmetric interval") {
  const ToleranceInterval i = Covered(220e3, 0.01);
  CHECK(i.low == Approx(217.8e3));
  CHECK(i.high == Approx(222.2e3));
}

TEST_CASE("Series names parse") {
  CHECK(ParseESeries("E96") == ESeries::kE96);
  CHECK_FALSE(ParseESeries("E25").has_value());
  CHECK(ToString(ESeries::kE192) == "E192");
}

}  // namespace tachopll
