#include "sim/profile.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "spec/input_error.hpp"
#include "test_support.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {

TEST_CASE("Square: low for the first half period, high for the second, r(0) before 0 (PRODUCT.md)") {
  const Profile p = Profile::Square(MetresPerSecond(0.3), MetresPerSecond(1.2), Second(8), Second(20));
  CHECK(p.Speed(Second(-5)).value() == 0.3);
  CHECK(p.Speed(Second(0)).value() == 0.3);
  CHECK(p.Speed(Second(3.999)).value() == 0.3);
  CHECK(p.Speed(Second(4.0)).value() == 1.2);  // half-open: the switch instant is high
  CHECK(p.SpeedBefore(Second(4.0)).value() == 0.3);
  CHECK(p.Speed(Second(8.0)).value() == 0.3);
  CHECK(p.SpeedBefore(Second(8.0)).value() == 1.2);
  CHECK(p.breakpoints() == std::vector<double>{4, 8, 12, 16});
}

TEST_CASE("Triangle: low at 0, high at P/2, low at P") {
  const Profile p = Profile::Triangle(MetresPerSecond(0.2), MetresPerSecond(1.4), Second(8), Second(20));
  CHECK(p.Speed(Second(0)).value() == Approx(0.2));
  CHECK(p.Speed(Second(2)).value() == Approx(0.8));
  CHECK(p.Speed(Second(4)).value() == Approx(1.4));
  CHECK(p.Speed(Second(6)).value() == Approx(0.8));
  CHECK(p.Speed(Second(8)).value() == Approx(0.2));
}

TEST_CASE("Chirp: mean + amplitude·sin(2π(f0·t + (f1 − f0)·t²/(2·T)))") {
  const Profile p = Profile::Chirp(MetresPerSecond(0.8), MetresPerSecond(0.5), Hertz(0.05),
                                   Hertz(1.0), Second(20));
  // t = 10: phase = 2π(0.5 + 0.95·100/40) = 2π·2.875 → sin = sin(2π·0.875) = −0.70711.
  CHECK(p.Speed(Second(10)).value() == Approx(0.8 - 0.5 * 0.707107).epsilon(1e-6));
  CHECK(p.Speed(Second(0)).value() == Approx(0.8));
}

TEST_CASE("Default profiles come from the speed range and f_vmax, named ones exist") {
  Spec s = test::PioneerSpec();
  s.profiles = {};
  const FrequencyWindow w = ComputeFrequencyWindow(s);
  const std::vector<Profile> std_profiles = StandardProfiles(s, w);
  REQUIRE(std_profiles.size() == 3);
  // Period 8/f_vmax = 7.92 s; square 0.2 + 0.15·1.4 = 0.41 m/s to 0.2 + 0.75·1.4 = 1.25 m/s.
  CHECK(std_profiles[0].Speed(Second(0)).value() == Approx(0.41));
  CHECK(std_profiles[0].duration().value() == Approx(2.5 * 8 / 1.01005).epsilon(1e-4));
  for (const char* name : {"step", "ramp", "stop", "hold-min-speed", "hold-max-speed"}) {
    INFO(name);
    const auto id = ProfileIdFromString(name);
    REQUIRE(id.has_value());
    const Profile p = NamedProfile(*id, s, w);
    CHECK(p.duration().value() > 0);
    CHECK(p.id() == *id);
    CHECK(ToString(p.id()) == name);
  }
  const Profile stop = NamedProfile(ProfileId::kStop, s, w);
  bool reaches_zero = false;
  for (double t = 0; t < stop.duration().value(); t += 0.01) {
    reaches_zero |= stop.Speed(Second(t)).value() == 0.0;
  }
  CHECK(reaches_zero);
  CHECK_FALSE(ProfileIdFromString("sawtooth").has_value());
  CHECK_FALSE(ProfileIdFromString("csv").has_value());  // a CSV is named by its file
  CHECK(NamedProfile(ProfileId::kHoldMinSpeed, s, w).Speed(Second(1.0)).value() == 0.2);
}

TEST_CASE("CSV profiles: rows, header, errors with line numbers") {
  const Profile p = ParseProfileCsv("t_s,speed_m_s\n0,0.5\n1,1.0\n2,1.0\n", "p.csv");
  CHECK(p.duration().value() == 2.0);
  CHECK(p.Speed(Second(0.5)).value() == Approx(0.75));
  CHECK(p.Speed(Second(5)).value() == Approx(1.0));
  auto problem = [](const std::string& text) {
    try {
      ParseProfileCsv(text, "p.csv");
    } catch (const InputError& e) {
      return e.problems().front().path + ": " + e.problems().front().message;
    }
    return std::string("no error");
  };
  CHECK(problem("0,0.5\n1,x\n") == "line 2: not a 't_s,speed_m_s' row");
  CHECK(problem("0,0.5\n1,-1\n") == "line 2: speed out of range (the PLL cannot measure reversal)");
  CHECK(problem("0,0.5\n2,1\n1,1\n") == "line 3: time goes backwards");
  CHECK(problem("0,0.5\n") == ": needs at least two rows");
  CHECK(problem("") == ": needs at least two rows");
}

TEST_CASE("The holds last 2 s and 1 s, or 500 ADC samples and 60 SIG periods where that is shorter") {
  // Pioneer: 100 samples/s, so 500 samples take 5 s: the holds keep 2 s and 1 s.
  const Spec p = test::PioneerSpec();
  const FrequencyWindow wp = ComputeFrequencyWindow(p);
  CHECK(NamedProfile(ProfileId::kHoldMinSpeed, p, wp).duration().value() == 2.0);
  CHECK(NamedProfile(ProfileId::kHoldMaxSpeed, p, wp).duration().value() == 1.0);
  // Fast AMR: 1000 samples/s; 60 periods of f_emin = 1591.5 Hz are 37.7 ms, of f_emax 3.8 ms:
  // both holds last the 500 samples, 0.5 s.
  const Spec f = LoadSpecFile(test::SourcePath("designs/fast-amr-500line.json"));
  const FrequencyWindow wf = ComputeFrequencyWindow(f);
  CHECK(wf.f_emin.value() == Approx(1591.55).epsilon(1e-4));
  CHECK(NamedProfile(ProfileId::kHoldMinSpeed, f, wf).duration().value() == Approx(0.5));
  CHECK(NamedProfile(ProfileId::kHoldMaxSpeed, f, wf).duration().value() == Approx(0.5));
  // At 50 samples/s the lowest-speed hold's 500 samples would take 10 s: it keeps 2 s.
  Spec slow = f;
  slow.adc.sample_rate = Hertz(50.0);
  CHECK(NamedProfile(ProfileId::kHoldMinSpeed, slow, wf).duration().value() == 2.0);
}

}  // namespace tachopll
