#include "design/direction.hpp"

#include <fmt/format.h>

#include <cmath>

#include "sim/direction_detector.hpp"
#include "sim/experiment.hpp"

namespace tachopll {

DirectionCheck CheckDirection(const Spec& spec, const CircuitDesign& design, const FrequencyWindow& w,
                              const StandstillDesign& standstill, std::uint64_t seed) {
  DirectionCheck d;
  if (spec.encoder.channels != 2 || !standstill.present) return d;
  d.present = true;
  const Experiment ex(spec, {NamedProfile(ProfileId::kReverse, spec, w)}, seed);
  const PreparedProfile& q = ex.at(0);
  const std::vector<double> magnitude = Speeds(ex.RunProfile(BuildCircuit(spec, design), 0).pll);
  // The same disc as the experiment's (its seed): channel A's and B's own edges, not SIG's.
  const EncoderModel enc = EncoderModel::FromSpec(spec, seed);
  const std::vector<EncoderEdge> a = enc.Edges(q.motion, Second(q.t_begin), q.motion.end());
  const std::vector<EncoderEdge> b = enc.ChannelB().Edges(q.motion, Second(q.t_begin), q.motion.end());
  const std::vector<bool> forward = ForwardFlags(a, b, q.t);
  const StandstillFlags moving =
      DetectStandstill(q.edges, q.t_begin, q.t, {standstill.timeout.nominal_s, standstill.holdoff.nominal_s});
  const double ts = q.t.size() > 1 ? q.t[1] - q.t[0] : 0.0, floor = 0.01 * spec.motion.min_speed.value();
  double sum_signed = 0.0, sum_unsigned = 0.0;
  for (size_t k = 0; k < q.t.size() && k < magnitude.size(); ++k) {
    const double u = q.truth[k];
    const double host = moving.moving[k] ? (forward[k] ? magnitude[k] : -magnitude[k]) : 0.0;
    const double unsigned_host = moving.moving[k] ? magnitude[k] : 0.0;
    sum_signed += (host - u) * (host - u);
    sum_unsigned += (unsigned_host - u) * (unsigned_host - u);
    if (!moving.moving[k] || std::abs(u) < floor) continue;
    if ((host > 0) != (u > 0)) {
      d.wrong_sign_s += ts;
    } else {
      d.peak_excess_m_s = std::max(d.peak_excess_m_s, std::abs(host) - std::abs(u));
    }
  }
  const double n = static_cast<double>(std::max<size_t>(magnitude.size(), 1));
  d.rmse_signed_m_s = std::sqrt(sum_signed / n);
  d.rmse_unsigned_m_s = std::sqrt(sum_unsigned / n);
  d.duration_s = q.t_end;
  d.meets = d.wrong_sign_s == 0.0 && d.peak_excess_m_s <= kPeakExcessLimitMps;
  d.message = fmt::format(
      "on the reverse run ({:.3g} s: forward, stop, backward at the same speed, stop, forward) the signed reading "
      "{} the wrong sign{} and is never more than {:.3g} m/s above the wheel's speed while MOVING is up (limit {:g} "
      "m/s); RMSE {:.4f} m/s signed, {:.4f} m/s without DIR",
      d.duration_s, d.wrong_sign_s == 0.0 ? "never has" : fmt::format("has for {:.3g} s", d.wrong_sign_s),
      d.wrong_sign_s == 0.0 ? "" : " (limit 0)", d.peak_excess_m_s, kPeakExcessLimitMps, d.rmse_signed_m_s,
      d.rmse_unsigned_m_s);
  return d;
}

}  // namespace tachopll
