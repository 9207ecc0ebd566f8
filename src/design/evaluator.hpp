#pragma once

#include <string>
#include <vector>

#include "design/circuit_design.hpp"
#include "sim/encoder.hpp"
#include "sim/metrics.hpp"
#include "sim/pll_simulator.hpp"
#include "sim/profile.hpp"
#include "spec/spec.hpp"

namespace tachopll {

/// One validation profile scored for one circuit.
struct ProfileScore {
  std::string profile;
  Metrics metrics;
  bool locked{true};
  int cycle_slips{0};
  double min_phase_margin_rad{0.0};
  bool steady{false};  ///< the true speed is constant: lag and correlation mean nothing there
};

/// Scores circuits on the spec's validation profiles. The motion and the encoder edges do not
/// depend on the circuit, so they are computed once and every candidate reuses them.
class Evaluator {
 public:
  Evaluator(const Spec& spec, const std::vector<Profile>& profiles, std::uint64_t seed);

  /// The score of a circuit on every profile.
  std::vector<ProfileScore> Score(const PllCircuit& circuit) const;
  /// The score of a circuit on profile `index` alone.
  ProfileScore ScoreProfile(const PllCircuit& circuit, size_t index) const;

  /// One number to minimise: the mean RMSE (m/s) over the profiles, plus max_speed per cycle
  /// slip and per profile out of lock (a wrong reading for a while, and a marginal loop), plus
  /// max_speed times the shortfall of the PC1 phase margin below 0.3 rad (relative), and the
  /// excess of the lag over requirements.max_lag_s times max_speed per second.
  double Cost(const std::vector<ProfileScore>& scores) const;

  const std::vector<Profile>& profiles() const { return profiles_; }
  const Spec& spec() const { return spec_; }

 private:
  struct Prepared {
    std::vector<EncoderEdge> edges;
    std::vector<double> truth;
    double t_begin{0.0}, t_end{0.0}, initial_frequency_hz{0.0};
  };
  Spec spec_;
  std::vector<Profile> profiles_;
  std::vector<Prepared> prepared_;
};

}  // namespace tachopll
