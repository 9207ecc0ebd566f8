#pragma once

#include "sim/pll_circuit.hpp"

namespace tachopll {

/// A settling time constant (s) of the locked loop's small-signal response at SIG frequency
/// f_hz, the loop's closed-loop modes and the post-filter's sections together: how long a run
/// started in the ideal locked state takes to forget that start (the ripple's mean, the
/// comparator's true lock point, a leakage's offset and the disc's pattern switched on at once).
///
/// The loop, linearised at V = VCO_IN(f), K_v = 2π·df/dV (rad/s/V), τ1 = (R3 + R_drive)·C2,
/// τ2 = R4·C2 (0 for the RC filter), R = R_drive + R3 + R4:
///   PC1 (XOR, a voltage source of gain K_d = VDD/π V/rad through the filter; the datasheets'
///     model): τ_sum·s² + (1 + K·τ2)·s + K = 0, K = K_d·K_v (1/s), τ_sum = τ1 + τ2;
///   PC2 (3-state: it pumps a current through R and floats in between, so C2 does not relax
///     through R3 as a voltage-mode model assumes): C2·s² + K_i·K_v·R4·C2·s + K_i·K_v = 0 with
///     the pump-up current, K_i = (VDD − V)/(2π·R) A/rad, and with the pump-down one, V/(2π·R);
///     the slower of the two.
/// The loop's term is 1/σ, σ the smallest decay rate of its roots; each post section adds its
/// τ_k (a sum, so that sections of near-equal τ, a double pole, stay covered). Returns the
/// sum, or +∞ where the loop has no damping or no gain (PC2 with the RC filter, PC2 with VCO_IN
/// at a rail, K ≤ 0).
double SlowestSettlingTimeS(const PllCircuit& c, double f_hz);

}  // namespace tachopll
