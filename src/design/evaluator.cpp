#include "design/evaluator.hpp"

#include <algorithm>
#include <cmath>

#include "sim/motor_response.hpp"
#include "sim/scenario.hpp"

namespace tachopll {
namespace {

// The XOR phase margin the designer keeps at every instant of the validation runs (rad).
constexpr double kMinPhaseMarginRad = 0.3;

}  // namespace

Evaluator::Evaluator(const Spec& spec, const std::vector<Profile>& profiles, std::uint64_t seed)
    : spec_(spec), profiles_(profiles) {
  const EncoderModel encoder = EncoderModel::FromSpec(spec, seed);
  const double ts = 1.0 / spec.adc.sample_rate.value();
  for (const Profile& p : profiles) {
    CheckRunSize(spec, p, spec.encoder.holes);
    Prepared q;
    q.t_end = p.duration().value();
    q.initial_frequency_hz = p.Speed(Second(0.0)).value() * encoder.CyclesPerMetre();
    // The candidates start locked; this warm-up lets loop and post-filter transients die out.
    q.t_begin = -std::clamp(30.0 / std::max(q.initial_frequency_hz, 1e-3), 1.0, 10.0);
    const double step = std::min(1e-3, 0.01 / std::max(spec.motor.natural_frequency.value(), 1e-3));
    const MotorTrajectory m =
        MotorTrajectory::Simulate(spec.motor, p, Second(q.t_begin), p.duration(), Second(step));
    q.edges = encoder.Edges(m, Second(q.t_begin), p.duration());
    const long n = static_cast<long>(std::floor(q.t_end / ts + 1e-9)) + 1;
    for (long k = 0; k < n; ++k) q.truth.push_back(m.Speed(Second(k * ts)).value());
    prepared_.push_back(std::move(q));
  }
}

std::vector<ProfileScore> Evaluator::Score(const PllCircuit& circuit) const {
  std::vector<ProfileScore> out;
  for (size_t i = 0; i < prepared_.size(); ++i) out.push_back(ScoreProfile(circuit, i));
  return out;
}

ProfileScore Evaluator::ScoreProfile(const PllCircuit& circuit, size_t i) const {
  const PllSimulator sim(circuit);
  const double ts = 1.0 / spec_.adc.sample_rate.value();
  const Prepared& q = prepared_[i];
  PllRunOptions o;
  o.t_begin = Second(q.t_begin);
  o.t_end = Second(q.t_end);
  o.initial_frequency_hz = q.initial_frequency_hz;
  o.max_events = 50'000'000;
  const PllRunResult r = sim.Run(q.edges, o);
  std::vector<double> measured;
  measured.reserve(r.samples.size());
  for (const PllSample& s : r.samples) measured.push_back(s.speed);
  ProfileScore score;
  score.profile = profiles_[i].name();
  score.metrics = ComputeMetrics(q.truth, measured, ts, spec_.motion.min_speed.value(),
                                 std::min(1.0, q.t_end / 4));
  score.locked = r.locked() && r.status == SimulationStatus::kReachedEnd;
  score.cycle_slips = r.cycle_slips;
  score.min_phase_margin_rad = r.min_phase_margin_rad;
  const auto [lo, hi] = std::minmax_element(q.truth.begin(), q.truth.end());
  score.steady = *hi - *lo < 1e-6 * spec_.motion.max_speed.value();
  return score;
}

double Evaluator::Cost(const std::vector<ProfileScore>& scores) const {
  const double vmax = spec_.motion.max_speed.value();
  double cost = 0.0;
  for (const ProfileScore& s : scores) {
    cost += s.metrics.rmse_m_s;
    cost += vmax * std::min(s.cycle_slips, 20);
    if (!s.locked) cost += vmax;
    // PC1 only: keep the XOR phase away from its limits (0 and π), or tolerances will break lock.
    if (s.min_phase_margin_rad > 0.0 && s.min_phase_margin_rad < kMinPhaseMarginRad) {
      cost += vmax * (kMinPhaseMarginRad - s.min_phase_margin_rad) / kMinPhaseMarginRad;
    }
    if (!s.steady && s.metrics.lag_s > spec_.requirements.max_lag.value()) {
      cost += vmax * (s.metrics.lag_s - spec_.requirements.max_lag.value());
    }
  }
  return cost / static_cast<double>(std::max<size_t>(scores.size(), 1));
}

}  // namespace tachopll
