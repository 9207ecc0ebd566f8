#pragma once

#include <cstdint>
#include <vector>

#include "sim/motor_response.hpp"
#include "spec/spec.hpp"

namespace tachopll {

/// One transition of the encoder's square wave.
struct EncoderEdge {
  double t;     ///< time in s.
  bool rising;  ///< true: the IR path opens (a hole begins).
};

/// The optical encoder: a disc with n holes turning g times per wheel turn. Its phase in cycles is
/// φ = n·g·s/(π·d) for travelled distance s. Hole k (of n, repeating every turn) spans
/// φ ∈ [m + δ_k, m + duty + δ_k) for each whole cycle m ≡ k (mod n): a rising edge where φ
/// crosses m + δ_k, a falling edge at m + duty + δ_k, in whichever direction s moves (a wheel
/// that rolls back crosses the same holes the other way: the encoder cannot tell). δ_k is the
/// hole-position error (normal, σ = hole_position_error_rad·n/2π cycles, fixed per hole, seeded);
/// each edge time then gets its own normal jitter (σ = edge_jitter_s, seeded).
struct EncoderModel {
  int holes{1};
  double turns_per_wheel_turn{1.0};
  double wheel_diameter_m{0.1};
  double duty_cycle{0.5};
  double edge_jitter_s{0.0};
  double hole_position_error_rad{0.0};
  std::uint64_t seed{1};

  static EncoderModel FromSpec(const Spec& spec, std::uint64_t seed);

  /// Cycles of the encoder per metre travelled: n·g/(π·d).
  double CyclesPerMetre() const;

  /// Every edge in [t0, t1) of the trajectory, in time order (half-open: an edge at exactly t1
  /// belongs to the next window).
  std::vector<EncoderEdge> Edges(const MotorTrajectory& motion, Second t0, Second t1) const;
};

}  // namespace tachopll
