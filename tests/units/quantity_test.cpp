#include "units/quantity.hpp"

#include <catch2/catch.hpp>
#include <type_traits>

namespace tachopll {

TEST_CASE("Ohm times Farad is a Second, and one over a Second is a Hertz") {
  const Ohm r(220e3);
  const Farad c(1e-6);
  const auto tau = r * c;
  STATIC_REQUIRE(std::is_same_v<decltype(tau), const Second>);
  CHECK(tau.value() == Approx(0.22));
  const Hertz f = 1.0 / (2.0 * kPi * tau);
  // 1/(2π·220 kΩ·1 µF) = 0.7234 Hz: the paper's 0.72 Hz filter (velocity.md §1.1).
  CHECK(f.value() == Approx(0.72343).epsilon(1e-4));
}

TEST_CASE("Quantities of one dimension add, compare and divide to a plain number") {
  const MetresPerSecond a(1.2), b(0.3);
  CHECK((a - b).value() == Approx(0.9));
  CHECK(a > b);
  const double ratio = a / b;
  CHECK(ratio == Approx(4.0));
  STATIC_REQUIRE(std::is_same_v<decltype(Metre(1.0) / Metre(2.0)), double>);
  STATIC_REQUIRE(std::is_same_v<decltype(Volt(1.0) / Ampere(1.0)), Ohm>);
  STATIC_REQUIRE(std::is_same_v<decltype(Hertz(1.0) / Volt(1.0)), HertzPerVolt>);
  STATIC_REQUIRE(std::is_same_v<decltype(MetresPerSecond(1.0) / Metre(1.0)), Hertz>);
}

TEST_CASE("Scaling keeps the dimension") {
  const Hertz f(6.54);
  CHECK((2.0 * f).value() == Approx(13.08));
  CHECK((f / 2.0).value() == Approx(3.27));
  CHECK(Abs(Volt(-1.5)).value() == Approx(1.5));
}

}  // namespace tachopll
