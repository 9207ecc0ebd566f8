// The work estimate every command checks before it starts (issue 15: no accepted input runs much
// longer than a minute on 2 cores), with known answers and the refusals of the hang cases.
#include "design/work_budget.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "sim/encoder.hpp"
#include "sim/experiment.hpp"
#include "sim/profile.hpp"
#include "spec/input_error.hpp"
#include "test_support.hpp"
#include "window/frequency_window.hpp"

namespace tachopll {

TEST_CASE("Work estimate of a constant-speed run, by hand") {
  // Hobby kit: 20 holes, Ø 65 mm: 97.9 Hz per m/s. A 10 s hold at 0.3 m/s (29.4 Hz) with the
  // warm-up clamp(30/29.4, 1, 10) = 1.02 s: 4 edges per cycle (encoder and VCO, both edges)
  // over 11.02 s, and 50 ADC samples per second over 10 s.
  const Spec s = LoadSpecFile(test::SourcePath("designs/hobby-2wd-20slot.json"));
  const double f = 0.3 * EncoderModel::FromSpec(s, 1).CyclesPerMetre();
  CHECK(f == Approx(0.3 * 20 / (3.14159265358979 * 0.065)));
  const Profile hold = Profile::Table("hold", {{0.0, 0.3}, {10.0, 0.3}}, Second(10.0));
  const WorkEstimate w = EstimateRuns(s, {hold});
  CHECK(w.runs == 1.0);
  CHECK(w.edges == Approx(4 * f * (10.0 + 30.0 / f)).epsilon(1e-9));
  CHECK(w.samples == Approx(50.0 * 10.0));
  CHECK(w.Seconds(1) == Approx(kSecondsPerRun + (w.edges + kSampleEvents * w.samples) / kEventsPerSecond));
}

TEST_CASE("Work estimate of a fast encoder's run counts the loop's own warm-up, by hand") {
  // Fast AMR (1×): 500 holes on the motor, 7957.7 Hz per m/s; f_vmax = 8.08 Hz (its motor). A
  // 1 s hold at 2 m/s (15915 Hz): the experiment prepares clamp(30/f, 1, 10) = 1 s of warm-up,
  // but a run starts where its loop has settled, taken as 8 time constants of 1/(2π·f_vmax):
  // 8/(2π·8.0804) = 0.15757 s (> 30/f = 1.9 ms). 4 edges per cycle over 1.15757 s.
  const Spec s = LoadSpecFile(test::SourcePath("designs/fast-amr-500line.json"));
  const double per_m = EncoderModel::FromSpec(s, 1).SigCyclesPerMetre();
  const double f_vmax = ComputeFrequencyWindow(s).f_vmax.value();
  CHECK(f_vmax == Approx(8.0804).epsilon(1e-4));
  const Profile hold = Profile::Table("hold", {{0.0, 2.0}, {1.0, 2.0}}, Second(1.0));
  const WorkEstimate w = EstimateRuns(s, {hold});
  CHECK(w.edges == Approx(4 * 2.0 * per_m * (1.0 + 8.0 / (2 * 3.14159265358979 * f_vmax))).epsilon(1e-9));
}

TEST_CASE("Work estimate of the phase kick counts its two runs and its dense reading, by hand") {
  // Geared motor (1x): 12 ppr × 30 turns per wheel turn on Ø 90 mm, 1273.2 Hz per m/s; the kick
  // holds the lowest speed, 0.16 m/s (203.7 Hz), read at 200 Hz. Its runs, kicked and not, are
  // sampled ceil(8·203.7/200) = 9 times as often around the kick (Experiment's dense): 2 runs of
  // the plain hold's edges, and 2 × (its samples + 8 more per ADC instant of the dense stretch).
  // The stretch (KickDenseSpan): from 4 periods before the kick at a quarter of the run to
  // 2 × max(10 periods, 2 × max_lag_s) + a quarter period + 2 periods after it.
  const Spec s = LoadSpecFile(test::SourcePath("designs/geared-motor-12ppr.json"));
  const FrequencyWindow w = ComputeFrequencyWindow(s);
  const Profile kick = NamedProfile(ProfileId::kPhaseKickMinSpeed, s, w);
  const Profile hold = Profile::Table("hold", {{0.0, kick.Speed(Second(0.0)).value()},
                                               {kick.duration().value(), kick.Speed(Second(0.0)).value()}},
                                      kick.duration());
  const double f0 = kick.Speed(Second(0.0)).value() * EncoderModel::FromSpec(s, 1).SigCyclesPerMetre();
  const double fs = s.adc.sample_rate.value();
  const double dense = std::ceil(8 * f0 / fs);
  CHECK(f0 == Approx(0.16 * 12 * 30 / (3.14159265358979 * 0.09)));
  CHECK(dense == 9.0);
  CHECK(Experiment(s, {kick}, 1).at(0).dense == 9);  // as the experiment prepares it
  const WorkEstimate k = EstimateRuns(s, {kick}), h = EstimateRuns(s, {hold});
  CHECK(k.runs == 2.0);
  CHECK(k.edges == Approx(2.0 * h.edges).epsilon(1e-9));
  const double kick_s = kick.duration().value() / 4, period = 1.0 / f0;
  const double limit = std::max(10 * period, 2 * s.requirements.max_lag.value());
  const double until = std::min(kick_s + 2 * limit + 2.25 * period, kick.duration().value());
  const double stretch = (until - (kick_s - 4 * period)) * fs;
  CHECK(stretch < h.samples);  // the stretch ends before the run does
  CHECK(k.samples == Approx(2.0 * (h.samples + (dense - 1) * stretch)).epsilon(1e-9));
  // As the experiment prepares it: the stretch's ADC instants, to one at either end.
  CHECK(Experiment(s, {kick}, 1).at(0).dense_instants == Approx(stretch).margin(2.0));
}

TEST_CASE("The design estimate counts the global stage on the small-signal model where it pays") {
  // The fast AMR (15.9 kHz): its paper profiles cost the model samples and grid points, not
  // edges, so the default search is estimated below the exact one's; the Pioneer (105 Hz), where
  // the model pays on its top-speed hold alone, within 10 %.
  const Spec amr = LoadSpecFile(test::SourcePath("designs/fast-amr-500line.json"));
  const Spec pioneer = LoadSpecFile(test::SourcePath("designs/pioneer-2dx.json"));
  DesignOptions small, exact;
  exact.search_fidelity = RunFidelity::kExact;
  CHECK(EstimateDesignWork(amr, small).Events() < 0.8 * EstimateDesignWork(amr, exact).Events());
  CHECK(EstimateDesignWork(pioneer, small).Events() > 0.9 * EstimateDesignWork(pioneer, exact).Events());
  // The Pioneer with 1772 holes (4.9 kHz, bench/design_bench's sweep) designs within the budget;
  // with 21067 holes (58 kHz) it is refused on its edges.
  Spec mid = pioneer, fast = pioneer;
  mid.encoder.holes = 1772;
  fast.encoder.holes = 21067;
  CHECK_NOTHROW(CheckWorkBudget(mid, EstimateDesignWork(mid, small), 2, "mid.json", "design"));
  CHECK_THROWS_WITH(CheckWorkBudget(fast, EstimateDesignWork(fast, small), 2, "fast.json", "design"),
                    Catch::Contains("encoder.holes"));
}

TEST_CASE("The hang cases are refused before they start, naming what to change") {
  Spec s = LoadSpecFile(test::SourcePath("designs/hobby-2wd-20slot.json"));
  // Every sample designs within the budget.
  CHECK_NOTHROW(CheckWorkBudget(s, EstimateDesignWork(s, DesignOptions{}), 2, "hobby.json", "design"));
  // 1e4 ADC samples per second with a 1000 s lag allowance: the samples (the lag search is linear).
  Spec fast = s;
  fast.adc.sample_rate = Hertz(1e4);
  fast.requirements.max_lag = Second(1000);
  CHECK_THROWS_WITH(CheckWorkBudget(fast, EstimateDesignWork(fast, DesignOptions{}), 2, "f.json", "design"),
                    Catch::Contains("adc.sample_rate_hz"));
  // A 10 h profile: the encoder's edges.
  Spec long_run = s;
  long_run.profiles.square = SquareProfileSpec{MetresPerSecond(0.2), MetresPerSecond(0.4), Second(100), Second(36000)};
  CHECK_THROWS_WITH(CheckWorkBudget(long_run, EstimateDesignWork(long_run, DesignOptions{}), 2, "l.json", "design"),
                    Catch::Contains("encoder.holes") && Catch::Contains("shorter profiles"));
  // simulate of a 1e7/s ADC for 1.9 s: 19 M samples, accepted (about 1.3 s of work).
  Spec adc = s;
  adc.adc.sample_rate = Hertz(1e7);
  const Profile p = Profile::Table("step", {{0.0, 0.2}, {1.9, 0.4}}, Second(1.9));
  CHECK(EstimateRuns(adc, {p}).Seconds(1) < kWorkBudgetS);
}

}  // namespace tachopll
