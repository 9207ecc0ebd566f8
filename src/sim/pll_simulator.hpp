#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "sim/encoder.hpp"
#include "sim/loop_filter.hpp"
#include "sim/pll_circuit.hpp"

namespace tachopll {

/// One ADC sample of the PLL's output.
struct PllSample {
  double t;        ///< s
  double vco_in;   ///< VCO_IN, V (pin 9)
  double pin10;    ///< demodulator output, V (VCO_IN − offset, ≥ 0)
  double adc_in;   ///< after the post-filter and readout scaling, V (clamped to the ADC's rail)
  std::int64_t code;  ///< ADC code, 0 … 2^bits − 1
  double speed;    ///< calibrated speed, m/s
};

struct PllRunOptions {
  Second t_begin{-1.0};   ///< start of the warm-up (< 0); the circuit starts locked there
  Second t_end{1.0};      ///< last instant simulated; ADC samples are taken at k/f_s in [0, t_end]
  double initial_frequency_hz{0.0};  ///< encoder frequency at t_begin (sets the locked state)
  long max_events{200'000'000};      ///< bound on work; the run fails past it
  /// Start out of lock: C2 (and the post-filter) at this VCO_IN, the VCO at phase 0 (NaN: the
  /// locked start).
  double unlocked_vco_in{std::numeric_limits<double>::quiet_NaN()};
  /// Slips and the XOR's phase margin are counted from here (≥ 0).
  double count_slips_from_s{0.0};
  /// A run sampled densely only where it is read densely (a phase kick's response): before the
  /// sample instant k/f_s ≥ dense_from_s that is a multiple of sparse_stride, only the instants
  /// k that are multiples of sparse_stride are sampled (the ADC's, when f_s is sparse_stride
  /// times its rate). 1: every instant (the default).
  int sparse_stride{1};
  double dense_from_s{0.0};
  /// The dense stretch ends at the first instant ≥ dense_until_s that is a multiple of
  /// sparse_stride; from there on only those multiples are sampled again (+∞: it runs to t_end).
  double dense_until_s{std::numeric_limits<double>::infinity()};
};

enum class SimulationStatus { kReachedEnd, kFailed };

/// The outcome of a run (Drake SimulatorStatus style): status, reason, figures.
struct PllRunResult {
  SimulationStatus status{SimulationStatus::kFailed};
  std::string message;
  std::vector<PllSample> samples;
  long events{0};          ///< encoder edges + VCO edges + ADC samples processed
  long encoder_edges{0};
  long vco_edges{0};
  /// Cycle slips in [0, t_end]: times the VCO's phase lost against SIG (counted at SIG rising
  /// edges) moved a full cycle away from where it was locked (then re-centred by one cycle).
  int cycle_slips{0};
  double first_slip_s{-1.0};        ///< the first slip (−1: none)
  double first_phase_limit_s{-1.0}; ///< PC1: first SIG edge with the phase outside (0, π)
  double min_phase_margin_rad{0.0}; ///< PC1: min distance of the phase from 0 and π
  double adc_in_max{0.0};           ///< the highest ADC input over the samples (V)
  /// The largest phase error |e − centre| seen at a SIG rising edge (cycles): a slip happens at
  /// 1, so 1 − this is the run's margin against slipping.
  double max_phase_error_cycles{0.0};
  /// samples[dense_begin] is at instant dense_begin_instant/f_s, the first dense one
  /// (PllRunOptions::sparse_stride); every sample from there on is at the next instant. 0 and 0
  /// for a run sampled at every instant.
  size_t dense_begin{0};
  long dense_begin_instant{0};
  /// samples[dense_end] is the first sample after the dense stretch (at a multiple of
  /// sparse_stride; PllRunOptions::dense_until_s); SIZE_MAX: the stretch runs to the last sample.
  size_t dense_end{std::numeric_limits<size_t>::max()};
  bool locked() const { return cycle_slips == 0 && first_phase_limit_s < 0; }
};

/// A run's densely sampled instants [begin, end) among the sample instants 0 … last at f_s
/// (PllRunOptions::sparse_stride, dense_from_s, dense_until_s): multiples of the stride, end ≥
/// begin; begin = last + 1 where the stretch never begins (a NaN or late dense_from_s); [0, last + 1)
/// for a stride of 1. PllSimulator and SmallSignalPllModel sample the same instants by it.
struct DenseStretch {
  long begin{0}, end{0};
};
DenseStretch DenseStretchOf(const PllRunOptions& options, double fs, long last);

/// The VCO phase (cycles) at `t_begin` of the locked start PllSimulator::Run uses: the VCO lags
/// the first SIG rising edge at or after t_begin by the phase its comparator needs at the locked
/// VCO_IN (PC1: V/(2·VDD) cycles, kept within 0.02…0.48; PC2: 1e-3). Netlists use it too, so that
/// ngspice starts from the same state.
double LockedStartTheta(const PllCircuit& circuit, const std::vector<EncoderEdge>& edges,
                        double t_begin, double initial_frequency_hz);

/// Event-driven transient simulation of a 4046 PLL fed by encoder edges.
///
/// Event semantics. The state is right-continuous: at an event instant the new value holds.
/// Events are (1) encoder edges, as given; (2) VCO edges: the VCO output rises when its phase θ
/// (cycles) reaches an integer and falls at integer + ½; (3) ADC samples at t = k/f_s,
/// k = 0, 1, … while t ≤ t_end. Events at the same instant are taken in that order, so a sample
/// sees the comparator after the edges of its instant. PC1 (XOR) drives the filter high while SIG
/// and the VCO differ. PC2 is the 4046's edge-triggered 3-state comparator: a SIG rising edge
/// moves its state up (−1 → 0 → +1, saturating), a VCO rising edge moves it down; +1 drives high,
/// −1 low, 0 floats (C2 holds, less the leakage). Falling edges do not affect PC2.
///
/// Exactness. Between events the filter evolves in closed form (LoopFilterModel). The VCO law is
/// linearised at the start of each segment (f ≈ f_s + K_s·(V − V_s)); its phase is then the exact
/// integral of that line over the exact V(t), so a linear VCO is integrated exactly and the chip
/// law leaves ½·|f''|·ΔV²·Δt per segment (f'' comes only from the law's small delay term). The next
/// VCO edge is found by safeguarded Newton on θ(t) to 1e-13 s.
class PllSimulator {
 public:
  explicit PllSimulator(const PllCircuit& circuit);
  PllRunResult Run(const std::vector<EncoderEdge>& edges, const PllRunOptions& options) const;
  const LoopFilterModel& filter() const { return filter_; }

 private:
  PllCircuit circuit_;
  LoopFilterModel filter_;
};

}  // namespace tachopll
