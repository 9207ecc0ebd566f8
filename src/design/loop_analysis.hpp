#pragma once

#include "design/circuit_design.hpp"
#include "spec/spec.hpp"

namespace tachopll {

/// The small-signal loop of a design (the datasheets' voltage-mode model, ON Fig. 3 / PH97):
/// phase comparator K_d (V/rad), VCO K_v = 2π·df/dV (rad/s/V) at mid-range, filter F(s).
///   RC:        F = 1/(1 + sτ),            ω_n = √(K_dK_v/τ),        ζ = 1/(2√(K_dK_vτ))
///   lag-lead:  F = (1 + sτ2)/(1 + s(τ1 + τ2)), ω_n = √(K_dK_v/(τ1 + τ2)),
///              ζ = (1 + K_dK_vτ2)/(2ω_n(τ1 + τ2))
/// and the closed-loop response of the reading to the input frequency,
///   H(s) = K_dK_vF/(s + K_dK_vF) · P(s)  (P: the post-filter), whose −3 dB point is f_c: the
/// paper's window f_vmax < f_c < f_emin becomes "H passes f_vmax" and "the ripple transfer
/// attenuates the ripple at the lowest speed".
struct LoopFigures {
  double kd_v_per_rad{0.0};
  double kv_rad_per_s_per_v{0.0};
  double natural_frequency_hz{0.0};
  double damping_ratio{0.0};
  double f_c_hz{0.0};          ///< −3 dB of the reading's response to speed (closed loop + post)
  double peaking_db{0.0};      ///< largest |H| above DC, dB (0 for a well-damped loop)
  /// How much the reading attenuates the comparator ripple at the lowest speed (dB, > 0 is
  /// attenuation): the ripple enters at the comparator and reaches the reading through
  /// F(s)·P(s)/(1 + K_dK_vF(s)/s), evaluated at the ripple frequency (2·f_emin PC1, f_emin PC2).
  double ripple_attenuation_db{0.0};
  double ripple_frequency_hz{0.0};
  double vco_gain_hz_per_v{0.0};
};

LoopFigures AnalyseLoop(const Spec& spec, const CircuitDesign& design);

}  // namespace tachopll
