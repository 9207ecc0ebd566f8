#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "design/circuit_design.hpp"
#include "design/sig_front_end.hpp"
#include "sim/encoder.hpp"
#include "sim/profile.hpp"
#include "spec/spec.hpp"

namespace tachopll {

/// What an ngspice netlist of the front-end needs besides the circuit: the encoder stimulus and
/// the locked start.
struct SpiceRun {
  std::string title;
  std::vector<EncoderEdge> edges;  ///< what reaches SIG_IN in the simulator (its frame's times)
  std::string sig_source{"encoder square wave (edges from the motor and encoder model)"};
  /// A 2x/4x front end: the encoder's channels, which the netlist's gates (U5, U4, R10, C10 as
  /// on the board) turn into SIG; `edges` is then what the simulator makes of the same channels.
  SigFrontEnd front_end;
  std::vector<EncoderEdge> a_edges, b_edges;  ///< channel A (and B for 4x), the simulator's frame
  double t_begin{0.0};             ///< simulator time that becomes ngspice's t = 0
  double t_end{1.0};
  double initial_vco_in{0.0};      ///< C2 and the post-filter start here (locked state)
  double initial_theta{0.0};       ///< VCO phase in cycles at t_begin
  double max_step{1e-5};           ///< .tran maximum step (1e-5 s converges for 40–80 Hz loops)
  std::string output_file;         ///< wrdata target (see SpiceNetlist for its columns)
  Profile profile = Profile::Table("none", {{0.0, 0.0}}, Second(1.0));  ///< the speed the edges follow
};

/// The stimulus of netlist.cir: the range-steps profile (lowest → highest → lowest speed, each
/// held 3/f_vmax within 0.05 … 1.5 s, shortened to at most 1e6 ngspice steps and 1500 encoder
/// cycles) from
/// the locked state at the lowest speed, with the design experiment's encoder (same seed); the
/// step min(10 µs, 0.02/f_emax) resolves the fastest VCO period in 50 points.
SpiceRun NetlistStimulus(const Spec& spec, const CircuitDesign& design, std::uint64_t seed);

}  // namespace tachopll
