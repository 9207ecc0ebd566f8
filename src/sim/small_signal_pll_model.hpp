#pragma once

#include <vector>

#include "sim/encoder.hpp"
#include "sim/motor_response.hpp"
#include "sim/pll_circuit.hpp"
#include "sim/pll_simulator.hpp"

namespace tachopll {

/// The disc's phase noise as SIG's rising edges carry it: their phase less the ideal disc's
/// (hole-position errors, edge jitter, the front end's uneven pulses), as a spectrum per SIG
/// cycle. The model has no edges; it carries the disc through this spectrum (SmallSignalPllModel).
struct DiscPhaseNoise {
  /// Bands of the spectrum: ν (cycles of the pattern per SIG cycle, in (0, ½]) and the power of the
  /// deviation there (cycles²; Σ power = its variance).
  std::vector<double> nu, power;
  /// The largest |deviation| over its RMS (the peak a run meets, in units of the RMS).
  double peak_factor{0.0};
  /// |deviation| of the first rising edge at or after `t_reference` over the RMS: the exact
  /// simulator measures the phase error from that edge's phase (PllSimulator's slip count), so
  /// its offset joins every later edge's: the phase error's disc part is at most
  /// (peak_factor + reference_factor) × its RMS, and about that on a disc whose deviations reach
  /// both signs (the model takes the bound).
  double reference_factor{0.0};

  /// From up to 4096 consecutive rising edges of `edges` from the first at or after
  /// max(t_from, t_reference) on (t_reference: where the slip count starts, the reference edge):
  /// d_k = k − θ(t_k), θ = position·sig_cycles_per_metre, less its least-squares line in k; its
  /// periodogram summed into 32 log-spaced bands of ν. Empty (no noise) with fewer than 32 rising
  /// edges or a deviation below 1e-9 cycles RMS.
  static DiscPhaseNoise FromEdges(const std::vector<EncoderEdge>& edges, const MotorTrajectory& motion,
                                  double sig_cycles_per_metre, double t_from, double t_reference);
  bool empty() const { return nu.empty(); }
};

/// One run of the small-signal model: its samples (as PllSimulator's, at the same instants) and
/// the comparator ripple it leaves out of them.
struct SmallSignalRun {
  PllRunResult pll;
  /// The mean square (m²/s²) over the samples from `score_from` on of the comparator ripple the
  /// reading would carry, in speed (the reading's calibration slope times the ripple's RMS):
  /// the samples carry the mean alone, the score adds this in quadrature to its RMSE.
  double ripple_mean_square{0.0};
};

/// The 4046 loop linearised about the locked state at SIG's frequency and stepped exactly from
/// sample instant to sample instant: a model whose cost does not grow with the encoder's edge
/// rate (issue 12's search model for the global stage).
///
/// Model. AveragedPllSimulator's mean comparator (its comment), linearised about the locked
/// state at a SIG frequency f_g: states φ (cycles, SIG's phase less the VCO's), V_C2, w (the
/// comparator's sampling delay), and the post-filter sections p_1 … p_m:
///   the comparator reads φ_d = 2w − φ, dw/dt = (2/D)(φ − w), a first-order Padé of a delay
///     D = 1/(2f) (PC2 acts once per SIG cycle) or 1/(4f) (PC1's XOR at 2f): what makes a loop
///     near f_emin ring or fail, which a continuous model alone would miss;
///   PC2: i = g·φ_d + I_leak with g = √((VDD − V̄_g)·V̄_g)/R, the geometric mean of the up and
///     down pulses' slopes (VDD − V)/R and V/R (the mean slope of a lock that the disc's noise
///     dithers: the loop settles where the weaker side's pulses balance), R = R_drive + R3 + R4;
///   PC1: i = (D(φ_d)·VDD − V_C2)/R, D linearised at the locked lag φ* (XorMeanDrive's slope);
///   C2·dV_C2/dt = i,  V̄ = V_C2 + R4·i,  dφ/dt = f_in − f_g − K_g·(V̄ − V̄_g)
///     (K_g = df/dV at V̄_g = the VCO law's input for f_g, so the affine VCO is exact at f_g);
///   τ_k·dp_k/dt = a_k·p_{k−1} − p_k (p_0 = V̄, or V_C2 where the readout reads the C2 node).
/// The reading is the ADC's code of p_m − the demodulator's offset (clamped as
/// PllSimulator's), calibrated to speed. SIG's frequency f_in is linear between instants and
/// the system is stepped exactly over each (the matrix exponential of the system augmented by
/// the input's value and slope). The linearisation is scheduled: a grid of SIG frequencies 5 %
/// apart over the run's range, each sample step taken on the grid point nearest f_in there.
/// A phase kick adds its cycles to φ at the first instant at or after the kick.
///
/// Figures. Slips: |φ − φ(count_slips_from)| reaching 1 cycle counts one per cycle (the linear
/// model does not wrap); max_phase_error_cycles that deviation (≤ 1); PC1's phase margin
/// 2π·min(φ, ½ − φ) and its limit when φ leaves (0, ½). The comparator ripple is the
/// quasi-static one of ComparatorRippleRms at the grid point: PC1's at the locked lag; PC2's
/// scales with the pulse, |φ|·(its RMS per cycle of pulse).
///
/// What it leaves out: edge-to-edge dynamics (the Padé delay stands for them), the PFD's
/// asymmetric pulses in a large transient, and the lock and acquisition of a run that starts
/// unlocked (Run refuses one). Its cost: a few matrix exponentials per grid point plus a
/// matrix-vector product per sample.
class SmallSignalPllModel {
 public:
  /// Grid points per factor e of SIG frequency (5 % apart).
  static constexpr double kGridPerE = 20.0;

  /// @param sig_duty SIG's high fraction (PC1's mean drive and ripple).
  SmallSignalPllModel(const PllCircuit& circuit, double sig_duty);

  /// The run over the sample instants k/f_s in [0, t_end] (f_s the circuit's ADC rate; before
  /// options.dense_from_s and from options.dense_until_s on only every sparse_stride-th, as
  /// PllSimulator samples), from the locked
  /// state at options.initial_frequency_hz at t = 0 (the warm-up holds that frequency). SIG's
  /// frequency at t is motion.Speed(t)·sig_cycles_per_metre. A kick of `kick_cycles` at `kick_s`
  /// (< 0: none). The ripple's mean square counts the instants from score_from_s on that are
  /// multiples of sparse_stride (the ADC's). Fails (status kFailed) for an unlocked start, no
  /// instant, or more than 5 post-filter sections. With `disc`, the disc's phase noise reaches
  /// the reading through the loop at each grid point, jω·H(jω) at ω = 2πν·f_g per band (its
  /// variance joins the ripple's), and the comparator's phase, whose peak (peak_factor × its
  /// RMS at the grid point) adds to the phase error the run counts.
  SmallSignalRun Run(const MotorTrajectory& motion, double sig_cycles_per_metre, const PllRunOptions& options,
                     double kick_s, double kick_cycles, double score_from_s,
                     const DiscPhaseNoise* disc = nullptr) const;

 private:
  PllCircuit c_;
  double duty_;
};

}  // namespace tachopll
