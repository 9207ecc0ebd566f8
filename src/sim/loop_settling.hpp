#pragma once

#include "sim/pll_circuit.hpp"

namespace tachopll {

/// The slowest time constant (s) of the locked loop's small-signal response at SIG frequency
/// f_hz, the loop's closed-loop modes and the post-filter's sections alike: how long a run
/// started in the ideal locked state takes to forget that start (the ripple's mean, the
/// comparator's true lock point, a leakage's offset and the disc's pattern switched on at once).
///
/// The loop, linearised at V = VCO_IN(f), K_v = 2π·df/dV (rad/s/V), τ1 = (R3 + R_drive)·C2,
/// τ2 = R4·C2 (0 for the RC filter), R = R_drive + R3 + R4:
///   PC1 (XOR, a voltage source of gain K_d = VDD/π V/rad through the filter; the datasheets'
///     model): τ_sum·s² + (1 + K·τ2)·s + K = 0, K = K_d·K_v (1/s), τ_sum = τ1 + τ2;
///   PC2 (3-state: it pumps a current through R and floats in between, so C2 does not relax
///     through R3 as a voltage-mode model assumes; the smaller of the pump-up and pump-down
///     currents, conservatively): C2·s² + K_i·K_v·R4·C2·s + K_i·K_v = 0,
///     K_i = min(V, VDD − V)/(2π·R) (A/rad).
/// The slowest mode decays at σ = the smallest |Re s| of the two roots; each post section at
/// 1/τ_k. Returns max(1/σ, τ_k), or +∞ where the loop has no damping (PC2 with the RC filter,
/// a VCO at its rail, K ≤ 0).
double SlowestSettlingTimeS(const PllCircuit& c, double f_hz);

}  // namespace tachopll
