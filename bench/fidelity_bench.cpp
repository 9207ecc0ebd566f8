// Fidelity benchmark: the averaged model (sim/averaged_pll_simulator.hpp), section 1, and the
// small-signal model (sim/small_signal_pll_model.hpp), section 2, against the exact event-driven
// simulator on every design profile of each sample's checked-in design
// (reports/NAME/design.json): each profile's RMSE on both, their relative difference, and the
// wall time of each run and its ratio. Profiles where the averaged model does not hold for the
// design (SIG's lowest frequency < 10 f_u) are listed as exact-only. Run by scripts/bench.
#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "design/design_file.hpp"
#include "design/designer.hpp"
#include "sim/averaged_pll_simulator.hpp"
#include "sim/experiment.hpp"
#include "sim/heap_tuning.hpp"
#include "spec/spec_json.hpp"
#include "window/frequency_window.hpp"

using namespace tachopll;

namespace {

template <typename F>
double Seconds(F&& f, int repeats) {
  double best = 1e9;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

constexpr const char* kSamples[] = {"pioneer-2dx", "hobby-2wd-20slot", "geared-motor-12ppr", "fast-amr-500line",
                                    "quadrature-2wd"};

// A sample's committed design (reports/NAME/design.json), its design experiment and circuit.
struct SampleRuns {
  LoadedDesign loaded;
  Experiment ex;
  PllCircuit circuit;
  SampleRuns(const std::string& dir, const std::string& name)
      : loaded(LoadDesignFile(dir + "/reports/" + name + "/design.json", ChipLibrary::Builtin())),
        ex(loaded.spec, DesignProfiles(loaded.spec, ComputeFrequencyWindow(loaded.spec)), 1),
        circuit(BuildCircuit(loaded.spec, loaded.design)) {}
};

}  // namespace

int main(int argc, char** argv) {
  KeepLargeBlocksInHeap();  // as the CLI runs (src/cli/main.cpp)
  const std::string dir = argc > 1 ? argv[1] : ".";
  fmt::print("tachopll fidelity benchmark: averaged model vs exact simulator, each sample's design\n\n");
  fmt::print("{:<20} {:<22} {:>9} {:>8} {:>10} {:>10} {:>7} {:>9} {:>9} {:>7}\n", "sample", "profile", "f_sig_min",
             "f_u", "rmse exact", "averaged", "rel", "t exact", "t avg", "speedup");
  double worst = 0.0;
  for (const char* name : kSamples) {
    const SampleRuns sample(dir, name);
    const Experiment& ex = sample.ex;
    const PllCircuit& circuit = sample.circuit;
    for (size_t i = 0; i < ex.size(); ++i) {
      const PreparedProfile& q = ex.at(i);
      const AveragedValidity v = AveragedPllSimulator(circuit, ex.sig_duty()).Validity(q.sig_min_hz, q.sig_max_hz);
      ProfileScore exact, averaged;
      const double te = Seconds([&] { exact = ex.RunAndScore(circuit, i); }, 3);
      if (!v.valid) {
        fmt::print("{:<20} {:<22} {:>6.0f} Hz {:>5.1f} Hz {:>10.5f} {:>10} \n", name, q.profile.name(), q.sig_min_hz,
                   v.loop_rate_hz, exact.metrics.rmse_m_s, "exact-only");
        continue;
      }
      std::optional<Experiment::Run> run;
      const double ta = Seconds([&] { run = ex.RunProfileAveraged(circuit, i); }, 3);
      averaged = run->score;
      const double rel = std::abs(averaged.metrics.rmse_m_s - exact.metrics.rmse_m_s) / exact.metrics.rmse_m_s;
      worst = std::max(worst, rel);
      fmt::print("{:<20} {:<22} {:>6.0f} Hz {:>5.1f} Hz {:>10.5f} {:>10.5f} {:>6.1f}% {:>7.2f}ms {:>7.2f}ms {:>6.1f}x{}\n",
                 name, q.profile.name(), q.sig_min_hz, v.loop_rate_hz, exact.metrics.rmse_m_s,
                 averaged.metrics.rmse_m_s, 100 * rel, 1e3 * te, 1e3 * ta, te / ta,
                 q.kick_s >= 0 ? fmt::format("  damping {:.3f}/{:.3f}", exact.ringing.damping, averaged.ringing.damping)
                               : "");
    }
  }
  fmt::print("\nworst relative RMSE difference where the averaged model holds: {:.1f} %\n", 100 * worst);

  // 2. The small-signal model (sim/small_signal_pll_model.hpp) on the same runs: every profile but
  // an unlocked start, whether it pays or not.
  fmt::print("\n2. Small-signal model vs exact simulator, each sample's design\n\n");
  fmt::print("{:<20} {:<22} {:>10} {:>10} {:>7} {:>9} {:>9} {:>9} {:>9} {:>7} {:>5}\n", "sample", "profile",
             "rmse exact", "small-sig", "rel", "lag ex", "lag ss", "t exact", "t ss", "speedup", "pays");
  double worst_ss = 0.0;
  for (const char* name : kSamples) {
    const SampleRuns sample(dir, name);
    const Experiment& ex = sample.ex;
    const PllCircuit& circuit = sample.circuit;
    for (size_t i = 0; i < ex.size(); ++i) {
      const PreparedProfile& q = ex.at(i);
      ProfileScore exact;
      const double te = Seconds([&] { exact = ex.RunAndScore(circuit, i); }, 3);
      std::optional<Experiment::Run> run;
      const double ts = Seconds([&] { run = ex.RunProfileSmallSignal(circuit, i); }, 3);
      if (!run) {
        fmt::print("{:<20} {:<22} {:>10.5f} {:>10}\n", name, q.profile.name(), exact.metrics.rmse_m_s, "exact-only");
        continue;
      }
      const ProfileScore& ss = run->score;
      const double rel = std::abs(ss.metrics.rmse_m_s - exact.metrics.rmse_m_s) / exact.metrics.rmse_m_s;
      worst_ss = std::max(worst_ss, rel);
      fmt::print("{:<20} {:<22} {:>10.5f} {:>10.5f} {:>6.1f}% {:>7.2f}ms {:>7.2f}ms {:>7.2f}ms {:>7.3f}ms {:>6.1f}x {:>5}{}\n",
                 name, q.profile.name(), exact.metrics.rmse_m_s, ss.metrics.rmse_m_s, 100 * rel,
                 1e3 * exact.metrics.lag_s, 1e3 * ss.metrics.lag_s, 1e3 * te, 1e3 * ts, te / ts,
                 ex.SmallSignalPays(circuit, i) ? "yes" : "no",
                 q.kick_s >= 0 ? fmt::format("  damping {:.3f}/{:.3f} peak {:.4f}/{:.4f}", exact.ringing.damping,
                                             ss.ringing.damping, exact.ringing.peak_m_s, ss.ringing.peak_m_s)
                               : fmt::format("  slips {}/{} phase {:.3f}/{:.3f}", exact.cycle_slips, ss.cycle_slips,
                                             exact.max_phase_error_cycles, ss.max_phase_error_cycles));
    }
  }
  fmt::print("\nworst relative RMSE difference of the small-signal model: {:.1f} %\n", 100 * worst_ss);

  // 3. The search with its global stage on the small-signal model (DesignOptions::search_fidelity
  // = kSmallSignal, the design's default) against the exact search (the reference), no
  // validation, one run each.
  fmt::print("\n3. Search: global stage on the small-signal model vs the exact search (no validation, 2 threads)\n\n");
  fmt::print("{:<20} {:>9} {:>9} {:>11} {:>11} {:>8} {:>10} {:>10} {:>6} {}\n", "sample", "t exact", "t small",
             "cost exact", "cost small", "change", "exact runs", "small runs", "parts", "fallbacks (rel. difference)");
  for (const char* name : kSamples) {
    const Spec spec = LoadSpecFile(dir + "/designs/" + name + ".json");
    DesignOptions exact_options, small_options;
    exact_options.validate = small_options.validate = false;
    exact_options.search_fidelity = RunFidelity::kExact;
    small_options.search_fidelity = RunFidelity::kSmallSignal;
    DesignResult e, s;
    const double te = Seconds([&] { e = RunDesign(spec, name, ChipLibrary::Builtin(), exact_options); }, 1);
    const double tsm = Seconds([&] { s = RunDesign(spec, name, ChipLibrary::Builtin(), small_options); }, 1);
    int exact_runs = 0, small_exact = 0, small_runs = 0;
    std::string fallbacks;
    for (const Candidate& c : e.candidates) exact_runs += c.fidelity.exact_runs;
    for (const Candidate& c : s.candidates) {
      small_exact += c.fidelity.exact_runs;
      small_runs += c.fidelity.small_signal_runs;
      fallbacks += fmt::format(" {}{}({:.0f} %)", c.fidelity.global_fallback ? "FALLBACK " : "", ToString(c.topology),
                               100 * c.fidelity.global_rel_difference);
    }
    fmt::print("{:<20} {:>8.2f}s {:>8.2f}s {:>11.7f} {:>11.7f} {:>+7.2f}% {:>10} {:>10} {:>6}{}\n", name, te, tsm,
               e.chosen.cost, s.chosen.cost, 100 * (s.chosen.cost / e.chosen.cost - 1), exact_runs,
               fmt::format("{}+{}", small_exact, small_runs),
               e.chosen.snapped.SameParts(s.chosen.snapped, spec) ? "same" : "other", fallbacks);
  }
  return 0;
}
