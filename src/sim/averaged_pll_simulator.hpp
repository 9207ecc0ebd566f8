#pragma once

#include <vector>

#include "sim/encoder.hpp"
#include "sim/pll_circuit.hpp"
#include "sim/pll_simulator.hpp"

namespace tachopll {

/// PC1's mean output as a fraction of VDD at lag ℓ ∈ [0, 1) (cycles the VCO's rising edge
/// follows SIG's), with SIG high on [0, d) of its cycle and the VCO on [ℓ, ℓ + ½):
/// D = d + ½ − 2·|S ∩ V| (d = ½: D = 2ℓ on [0, ½], 2 − 2ℓ on [½, 1)).
double XorMeanDrive(double lag, double duty);

/// The RMS (V) at the reading of the comparator ripple AveragedPllSimulator adds back at a
/// sample: the quasi-static periodic steady state at SIG frequency `f_hz`, C2 at `vc`, mean
/// VCO_IN `vin` and comparator phase `phi` (PC1: the lag in cycles; PC2: the pulse width in
/// cycles), RMS² = Σ_k 2·|c_k·H_k|² over the same harmonics.
double ComparatorRippleRms(const PllCircuit& c, double sig_duty, double vc, double vin, double phi, double f_hz);

/// Where the averaged model may stand in for the event-driven one on a run, and its step.
struct AveragedValidity {
  bool valid{false};
  double loop_rate_hz{0.0};  ///< f_u, the loop's unity-gain rate estimate (LoopRateHz)
  double step_s{0.0};        ///< the integration step, 1/(kStepsPerLoopPeriod·f_u)
};

/// The averaged (continuous-time) model of the 4046 loop: each comparator replaced by its mean
/// over one SIG cycle, valid when SIG is much faster than the loop (issue 12's search model).
///
/// Model. θ_in(t) (cycles) is SIG's phase: k at its k-th rising edge from t_begin on, linear in
/// time between rising edges. θ_v (cycles) is the VCO's phase, dθ_v/dt = f(V̄), V̄ the cycle mean
/// of VCO_IN. The comparator's mean drive, with R = R_drive + R3 + R4:
///   PC1 (XOR, push-pull): D(ℓ) = d + ½ − 2·|S ∩ V|, the mean of SIG (high on [0, d) of its cycle,
///     d its duty) XOR the VCO (high on [ℓ, ℓ + ½)), ℓ = frac(θ_in − θ_v) the lag;
///     C2·dV_C2/dt = (D·VDD − V_C2)/R,   V̄ = V_C2 + R4·(D·VDD − V_C2)/R.
///   PC2 (3-state): p = θ_in − θ_v − c ∈ (−1, 1) the pulse width in cycles (c: the PFD's lost
///     cycles; p reaching ±1 is a slip and moves c by ±1, so a frequency error gives the PFD's
///     sawtooth); the mean current i = p⁺·(VDD − V_C2)/R − p⁻·V_C2/R + (1 − |p|)·I_leak,
///     C2·dV_C2/dt = i, V̄ = V_C2 + R4·i.
/// The post-filter sections are driven by V̄ (or V_C2 where the readout reads the C2 node). The
/// comparator ripple the mean leaves out is added back at each sample as the quasi-static
/// periodic steady state of the comparator's waveform at that instant (its Fourier series at
/// SIG's local frequency f, harmonics k·f while they reach 1e-3 LSB, through the filter to the
/// reading and the loop's 1/(1 + L(j2πkf))), at SIG's phase there: its aliasing by the ADC is the
/// exact one for a steady wave.
///
/// Integration. Fixed step h (AveragedValidity::step_s) by the midpoint rule: the comparator is
/// evaluated at mid-step from a predicted VCO phase; V_C2 and each post section follow their exact
/// exponential over the step for that drive. Samples at k/f_s interpolate the state linearly
/// between steps. Slips (both comparators: |e − centre| ≥ 1 as in PllSimulator, e the VCO's lost
/// phase from count_slips_from_s) and the XOR's phase margin are checked at every step.
///
/// Cost. One pass over the rising edges to read θ_in (a comparison per edge) plus ~h⁻¹ steps
/// and the samples: a run costs tens of times less than the exact one at 1 kHz and more above.
/// What it leaves out: edge-to-edge dynamics within a SIG cycle (hence the validity bound), the
/// VCO law's curvature over the ripple, the ripple's own effect on the mean.
class AveragedPllSimulator {
 public:
  /// Steps per 1/f_u (the midpoint rule's phase error at the loop's rate is ~(2π/kSteps)²).
  static constexpr double kStepsPerLoopPeriod = 40.0;
  /// Valid where SIG's lowest frequency over the run is at least this many times f_u.
  static constexpr double kMinEdgeRateRatio = 10.0;

  /// @param sig_duty SIG's high fraction (the encoder's duty for 1×; PC1 only uses it).
  AveragedPllSimulator(const PllCircuit& circuit, double sig_duty);

  /// The loop's unity-gain rate (Hz) at the steepest point of the VCO law over SIG frequencies
  /// [f_lo, f_hi]: ω_u = max(min(K, √(K/τ)), K·R4/R) with K = 2·VDD·K_f (PC1, 1/s) and
  /// τ = R·C2; ω_u = max(√(K_f·I_p/C2), K_f·I_p·R4) with I_p = VDD/R (PC2); K_f = df/dV in Hz/V.
  double LoopRateHz(double f_lo_hz, double f_hi_hz) const;

  /// Whether the model holds for a run whose SIG frequency stays in [f_lo, f_hi]:
  /// f_lo ≥ kMinEdgeRateRatio·f_u.
  AveragedValidity Validity(double f_lo_hz, double f_hi_hz) const;

  /// The run on `edges` (the same edges and options PllSimulator::Run takes, max_events aside)
  /// with step `step_s`. events counts steps + samples; encoder_edges and vco_edges are 0.
  PllRunResult Run(const std::vector<EncoderEdge>& edges, const PllRunOptions& options, double step_s) const;

 private:
  PllCircuit c_;
  double duty_;
};

}  // namespace tachopll
