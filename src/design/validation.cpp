#include "design/validation.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include <fmt/format.h>

#include "design/parallel_for.hpp"
#include "design/variation.hpp"


namespace tachopll {

int FineEncoderHoles(const Spec& spec) {
  return std::max(1, static_cast<int>(std::lround(4096.0 / spec.encoder.turns_per_wheel_turn)));
}

std::vector<Profile> CheckProfiles(const Spec& spec, const FrequencyWindow& w) {
  return {NamedProfile(ProfileId::kRamp, spec, w), NamedProfile(ProfileId::kStep, spec, w),
          NamedProfile(ProfileId::kUnlockedStart, spec, w)};
}

const ProfileScore* FindScore(const std::vector<ProfileScore>& scores, ProfileId id) {
  const auto it = std::find_if(scores.begin(), scores.end(), [id](const ProfileScore& s) { return s.id == id; });
  return it == scores.end() ? nullptr : &*it;
}

bool IsPaperProfile(ProfileId id) {
  return id == ProfileId::kSquare || id == ProfileId::kTriangle || id == ProfileId::kChirp;
}

Validation ValidateDesign(const DesignContext& c, const Candidate& chosen, std::uint64_t seed, int threads) {
  const PllCircuit circuit = BuildCircuit(c.spec, chosen.snapped);
  const Experiment& design = c.evaluator.experiment();
  ScenarioOptions o;
  o.baseline_holes = {c.spec.encoder.holes};
  const int fine = FineEncoderHoles(c.spec);
  if (fine != c.spec.encoder.holes) o.baseline_holes.push_back(fine);
  // The nominal board at the hot and cold ends of the range, calibrated at the calibration
  // temperature: the paper's profiles and the hold at the highest speed, where the drift is largest.
  const auto corner_circuit = [&](bool hot, double& temperature_c) {
    const BuildVariation corner = TemperatureCorner(c.spec, c.chip, hot);
    const CircuitDesign board = AtTemperature(AtCalibration(chosen.snapped, corner), corner, c.spec.environment.calibration_c);
    PllCircuit at = BuildCircuit(c.spec, board);
    at.pc2_leakage = Ampere(0.0);
    temperature_c = corner.temperature_c;
    return at;
  };
  constexpr size_t kCorners = 2;  // hot, then cold
  std::vector<size_t> corner_profiles;
  for (size_t i = 0; i < design.size(); ++i) {
    const ProfileId id = design.at(i).profile.id();
    if (IsPaperProfile(id) || id == ProfileId::kHoldMaxSpeed) corner_profiles.push_back(i);
  }

  // Every run is a job of its own, written to its own slot and gathered in the order below, so
  // the validation is the same on any thread count: the design profiles (the paper's with their
  // time series and baselines: the winner simulated again on the very runs the optimiser scored
  // it on), the checks, the temperature corners.
  // A job that throws leaves its exception in its slot, and the lowest job's is rethrown after
  // the join: the one the sequential order (design profiles, checks, corners) met first.
  const size_t n_design = design.size(), n_corner = kCorners * corner_profiles.size();
  std::vector<ScenarioResult> scenario(n_design);
  std::vector<ProfileScore> design_scores(n_design), corner_scores(n_corner);
  std::vector<ProfileScore> check_scores;
  const size_t jobs = n_design + 1 + n_corner;
  std::vector<std::exception_ptr> failed(jobs);
  const auto run = [&](int job) {
    const size_t k = static_cast<size_t>(job);
    try {
      if (k < n_design) {
        if (IsPaperProfile(design.at(k).profile.id())) {
          scenario[k] = RunScenario(design, k, circuit, o);
          design_scores[k] = scenario[k].score;
        } else {
          design_scores[k] = design.RunAndScore(circuit, k);
        }
      } else if (k == n_design) {
        check_scores = Evaluator(Experiment(c.spec, CheckProfiles(c.spec, c.w), seed)).Score(circuit);
      } else {
        const size_t j = k - n_design - 1;
        double temperature_c = 0.0;
        const PllCircuit at = corner_circuit(j / corner_profiles.size() == 0, temperature_c);
        ProfileScore score = design.RunAndScore(at, corner_profiles[j % corner_profiles.size()]);
        score.profile += fmt::format("@{:g}C", temperature_c);
        score.temperature_c = temperature_c;
        corner_scores[j] = score;
      }
    } catch (...) {
      failed[k] = std::current_exception();
    }
  };
  // The paper's runs with their baselines (the fine encoder's edges) first, then the corners'
  // paper runs, then the rest: the long jobs start first, the short ones fill in.
  std::vector<int> order;
  for (size_t k = 0; k < n_design; ++k) {
    if (IsPaperProfile(design.at(k).profile.id())) order.push_back(static_cast<int>(k));
  }
  for (size_t j = 0; j < n_corner; ++j) {
    if (IsPaperProfile(design.at(corner_profiles[j % corner_profiles.size()]).profile.id())) {
      order.push_back(static_cast<int>(n_design + 1 + j));
    }
  }
  for (size_t k = 0; k < jobs; ++k) {
    if (std::find(order.begin(), order.end(), static_cast<int>(k)) == order.end()) order.push_back(static_cast<int>(k));
  }
  ParallelForInOrder(order, threads, run);
  for (const std::exception_ptr& e : failed) {
    if (e) std::rethrow_exception(e);
  }

  Validation v;
  for (size_t k = 0; k < n_design; ++k) {
    if (IsPaperProfile(design.at(k).profile.id())) v.runs.push_back(std::move(scenario[k]));
    v.scores.push_back(design_scores[k]);
  }
  for (const ProfileScore& s : check_scores) v.scores.push_back(s);
  for (const ProfileScore& s : corner_scores) v.scores.push_back(s);
  return v;
}

}  // namespace tachopll
