#pragma once

#include <algorithm>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sim/encoder.hpp"
#include "sim/metrics.hpp"
#include "sim/motor_response.hpp"
#include "sim/pll_simulator.hpp"
#include "sim/profile.hpp"
#include "sim/small_signal_pll_model.hpp"
#include "spec/spec.hpp"

namespace tachopll {

/// How long a run holds r(0) before t = 0: the circuit starts locked at r(0) and settles into its
/// periodic steady state. The experiment prepares its edges over `periods` input periods at
/// r(0), clamped to [min_s, max_s] (Seconds: it depends on the profile only, so that every
/// candidate circuit of a design sees the same edges). A run that starts locked begins at
/// −min(Seconds, CircuitSeconds) on those edges: a fast loop forgets its start in far less than
/// a second, and simulating the rest of the warm-up is most of a fast encoder's work.
struct WarmupPolicy {
  double periods{30.0};
  double min_s{1.0};
  double max_s{10.0};
  /// Slowest settling time constants a circuit's own warm-up spans (sim/loop_settling.hpp).
  /// Measured on the samples' designs (stop 25): starting 10 of them before t = 0 instead of 4 s
  /// gave every profile's RMSE to the last digit, 5 of them all but one (the two-channel kit's
  /// chirp, by 2e-5 relative).
  static constexpr double kTimeConstants = 8.0;
  /// The warm-up (s) the experiment prepares for a run whose encoder starts at
  /// `initial_frequency_hz`.
  double Seconds(double initial_frequency_hz) const;
  /// The warm-up (s) circuit `c` needs from its locked start at `initial_frequency_hz`:
  /// max(periods/f, kTimeConstants·SlowestSettlingTimeS(c, f)) (+∞ where that has no bound).
  double CircuitSeconds(const PllCircuit& c, double initial_frequency_hz) const;
};

/// phase-kick-min-speed's kick: at this fraction of the profile, by this many SIG cycles.
inline constexpr double kKickAtFraction = 0.25;
inline constexpr double kKickCycles = 0.25;

/// The stretch [from_s, until_s) in which a phase kick at kick_s of kick_cycles, at SIG frequency
/// f0_hz, is read densely (PreparedProfile::dense_until_s): from four input periods before it
/// (KickRinging's smoothing reaches one period back) to kKickReadLimits × KickSettleLimitS after
/// it, plus the kick's shift and two periods.
struct DenseSpan {
  double from_s{0.0}, until_s{0.0};
};
DenseSpan KickDenseSpan(double kick_s, double kick_cycles, double f0_hz, double max_lag_s);

/// The unlocked start's VCO_IN: C2 charged to VDD, as when PC2 drove it up at power-up (the
/// reading's, and the ADC's, worst case). Experiment::Prepare applies it for kUnlockedStart.
inline constexpr double kUnlockedAtVdd = 1e300;

/// One profile made ready for any circuit: the motion, the spec's encoder edges over the warm-up
/// and the profile, and the reference and true speed at the ADC instants t_k = k/f_s in
/// [0, duration].
struct PreparedProfile {
  Profile profile;
  double t_begin{0.0};  ///< start of the prepared warm-up (< 0); a run starts at RunStartS
  double t_end{0.0};    ///< the profile's duration
  double initial_frequency_hz{0.0};
  MotorTrajectory motion;
  std::vector<EncoderEdge> edges;
  std::vector<EncoderEdge> unkicked_edges;  ///< a phase-kick profile's edges without the kick
  std::vector<double> t, reference, truth;
  bool steady{false};  ///< constant true speed: lag and correlation mean nothing there
  /// phase-kick-min-speed: at kick_s the disc's edges jump ahead by kick_cycles (a bump, a slip):
  /// the loop's phase-step response.
  double kick_s{-1.0}, kick_cycles{0.0};
  /// The kick's time shift kick_cycles/f(0) (s); 0 without a kick. The motion and the edges run
  /// this much past t_end, so the shifted edges still reach t_end.
  /// A kick profile's runs are sampled at `dense` × the ADC's rate (≥ 8 samples per encoder
  /// period) from a few input periods before the kick on, so that its ringing is the loop's and
  /// not the ADC's alias of the comparator ripple, and at the ADC's instants before that
  /// (PllRunOptions::sparse_stride); its metrics are taken at the ADC's instants. 1 for every
  /// other profile.
  int dense{1};
  /// A kick's runs are read densely, and its ringing measured, until here (s; +∞ for every other
  /// profile): kKickReadLimits settle limits (KickSettleLimitS) after the kick, plus the kick's
  /// shift and two input periods of smoothing, or the profile's end. An excursion, a late peak or
  /// a swing back after it is not seen; a settling time past it counts as none (KickShortfall).
  double dense_until_s{std::numeric_limits<double>::infinity()};
  double dense_from_s{0.0};  ///< where a kick's dense stretch begins (s; KickDenseSpan)
  /// The ADC instants k/f_s in [dense_from_s, dense_until_s) up to t_end, as the runs' dense
  /// stretch counts them (DenseStretchOf; 0 without a kick).
  double dense_instants{0.0};
  double KickShiftS() const { return kick_s >= 0 ? kick_cycles / std::max(initial_frequency_hz, 1e-9) : 0.0; }
  /// unlocked-start: the run starts out of lock with VCO_IN (C2) at this voltage (NaN: locked).
  double unlocked_vco_in{std::numeric_limits<double>::quiet_NaN()};
  /// Metrics and slips count from here (after an unlocked start's acquisition).
  double score_from_s{0.0};
  /// SIG's frequency range over the warm-up and the profile (the true speed at the ADC instants
  /// and r(0), times SIG cycles per metre): where the averaged model holds (AveragedPllSimulator).
  double sig_min_hz{0.0}, sig_max_hz{0.0};
  /// The nominal disc's phase noise on SIG (from the warm-up's rising edges on, unkicked), which
  /// the small-signal model carries in place of the edges.
  DiscPhaseNoise disc_noise;
};

/// Which model runs a profile: the exact event-driven simulator, the averaged model wherever
/// it holds for the circuit (AveragedPllSimulator::Validity) and the exact one elsewhere, or the
/// small-signal model (SmallSignalPllModel) wherever it costs less than the exact run and the
/// exact one elsewhere (an unlocked start; a phase kick; a run of few edges).
enum class RunFidelity { kExact, kAveraged, kSmallSignal };

/// One profile scored for one circuit.
struct ProfileScore {
  std::string profile;
  ProfileId id{ProfileId::kSquare};
  Metrics metrics;
  bool locked{true};
  int cycle_slips{0};
  double min_phase_margin_rad{0.0};
  bool steady{false};
  double adc_in_max_v{0.0};  ///< the highest ADC input of the run
  double max_phase_error_cycles{0.0};  ///< how near the run came to a slip (1: slipped)
  double temperature_c{std::numeric_limits<double>::quiet_NaN()};  ///< a temperature corner's (NaN: calibration)
  Ringing ringing;           ///< phase-kick-min-speed only
  bool averaged{false};      ///< run on the averaged model (RunFidelity::kAveraged where it held)
  bool small_signal{false};  ///< run on the small-signal model (RunFidelity::kSmallSignal where it paid)
};

/// The one definition of a validation experiment: which profiles, their warm-up, the encoder
/// (seeded hole errors and jitter), the edges and the truth. The optimiser's evaluator, the
/// validation runs, `simulate`, the Monte Carlo, the report's plots and the netlist stimulus all
/// run circuits on an Experiment, so they score the same runs.
class Experiment {
 public:
  /// @throws RunTooLarge when a profile's run would exceed the bounds on work (sim/run_size.hpp).
  Experiment(const Spec& spec, const std::vector<Profile>& profiles, std::uint64_t seed,
             WarmupPolicy warmup = {});

  const Spec& spec() const { return spec_; }
  std::uint64_t seed() const { return seed_; }
  size_t size() const { return prepared_.size(); }
  const PreparedProfile& at(size_t i) const { return prepared_.at(i); }
  /// The index of the profile `id`, or nullopt when the experiment has none.
  std::optional<size_t> Find(ProfileId id) const;

  /// True when the encoder has hole-position error or edge jitter (a disc seed matters).
  bool ImperfectDisc() const;

  /// A run of profile i and its score.
  struct Run {
    PllRunResult pll;     ///< at the ADC's instants in [0, t_end]
    ProfileScore score;   ///< against the truth (see Score)
    /// A kick profile's runs, kicked and not, dense over [PllRunResult::dense_begin, dense_end)
    /// (PreparedProfile::dense, dense_until_s); empty otherwise.
    PllRunResult kicked_dense, plain_dense;
  };
  /// The PLL on profile i's edges from its locked start at RunStartS to t_end, scored; a run
  /// whose kick reference (the run without the kick) fails is scored out of lock. With
  /// `disc_seed` (≠ seed()): on another disc of the same design, the encoder's hole errors and
  /// jitter drawn with it over the same motion (a perfect disc: the stored edges). A phase-kick
  /// profile's ringing is measured against the same circuit on the same disc without the kick
  /// (the disc's own pattern is not the response), both sampled densely (PreparedProfile::dense).
  Run RunProfile(const PllCircuit& circuit, size_t i) const { return RunProfile(circuit, i, seed_); }
  /// Where circuit `circuit`'s run of profile i starts (s, ≤ 0): max(t_begin,
  /// −WarmupPolicy::CircuitSeconds) from a locked start, t_begin for an unlocked one.
  double RunStartS(const PllCircuit& circuit, size_t i) const;
  Run RunProfile(const PllCircuit& circuit, size_t i, std::uint64_t disc_seed) const;
  /// Profile i on the averaged model (AveragedPllSimulator, the nominal disc), scored as
  /// RunProfile scores (a kick's ringing against the averaged unkicked run); nullopt where the
  /// model does not hold for this circuit on this profile, or its run failed.
  std::optional<Run> RunProfileAveraged(const PllCircuit& circuit, size_t i) const;
  /// Whether the averaged model holds for this circuit on profile i and costs less than the exact
  /// run (its steps and samples against the profile's edges).
  bool AveragedPays(const PllCircuit& circuit, size_t i) const;
  /// Profile i on the small-signal model (SmallSignalPllModel; the nominal disc through its
  /// phase-noise spectrum, PreparedProfile::disc_noise), scored as RunProfile scores, its RMSE
  /// with the comparator ripple and the disc's noise the model leaves out of its samples added in
  /// quadrature; nullopt for an unlocked start or a failed run.
  std::optional<Run> RunProfileSmallSignal(const PllCircuit& circuit, size_t i) const;
  /// Whether the small-signal model costs less than the exact run of profile i (its samples and
  /// grid points against the edges from the run's start); never for a phase kick (its ringing is
  /// large-signal, experiment.cpp) or an unlocked start.
  bool SmallSignalPays(const PllCircuit& circuit, size_t i) const;
  /// Profile i at `fidelity`: averaged where it holds and pays, small-signal where it pays, else
  /// exact.
  ProfileScore RunAndScore(const PllCircuit& circuit, size_t i, RunFidelity fidelity) const;
  /// SIG's duty (the encoder's for 1×; the averaged model's PC1 uses it).
  double sig_duty() const { return sig_duty_; }
  /// RunProfile's score alone.
  ProfileScore RunAndScore(const PllCircuit& circuit, size_t i) const { return RunProfile(circuit, i).score; }
  ProfileScore RunAndScore(const PllCircuit& circuit, size_t i, std::uint64_t disc_seed) const {
    return RunProfile(circuit, i, disc_seed).score;
  }
  /// The score of an ADC-rate run of profile i (its readings against the truth; lock, slips and
  /// ADC maximum from the run). The ringing of a kick profile is RunProfile's, not this one's.
  ProfileScore Score(const PllRunResult& run, size_t i) const;
  /// A kick profile's response: its dense kicked run against the dense unkicked one.
  Ringing KickRinging(const PllRunResult& kicked, const PllRunResult& unkicked, size_t i) const;

 private:
  PllRunOptions RunOptions(const PllCircuit& circuit, size_t i) const;
  /// Profile i's edges on disc `disc_seed`: the prepared ones (no copy) for the experiment's own
  /// disc or a perfect one (every seed gives the same edges), else the disc's edges drawn into
  /// `drawn` (once: left as they are when not empty) and this run's written to `storage` (the
  /// returned reference points there).
  const std::vector<EncoderEdge>& EdgesOn(size_t i, std::uint64_t disc_seed, bool kicked,
                                          std::vector<EncoderEdge>& storage, std::vector<EncoderEdge>& drawn) const;

  Spec spec_;
  std::uint64_t seed_;
  WarmupPolicy warmup_;
  double sig_duty_{0.5};
  double sig_cycles_per_metre_{0.0};
  std::vector<PreparedProfile> prepared_;
};

/// A small-signal grid point's cost (its matrix exponentials and disc bands) in exact events, for
/// the choice of model (Experiment::SmallSignalPays) and the work budget. An estimate, not timed:
/// ~20 µs a grid point against ~0.1 µs an exact event. bench/fidelity_bench section 2 prints,
/// per run, whether the model paid and both times (on the Pioneer, where it is judged not to pay,
/// it runs at 0.2-0.8x the exact run's speed).
inline constexpr double kSmallSignalGridPointWork = 200.0;

/// What a run of profile `p` from `start_s` is expected to cost, to hand the largest out first
/// and to weigh one fidelity's work against another's: the encoder edges from `start_s` on plus
/// the ADC samples; a phase kick is two runs, sampled `dense` times as often over their dense
/// stretch (KickDenseSpan).
double ExpectedRunWork(const PreparedProfile& p, double start_s);

/// The readings of a run as speeds (m/s), one per ADC sample.
std::vector<double> Speeds(const PllRunResult& run);

}  // namespace tachopll
