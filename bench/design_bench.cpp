// Design benchmark: the wall time of a full `tachopll design` computation (check, three
// topologies optimised against the simulation, E-series snapping, 1000 Monte Carlo builds) on the
// sample robots, on all cores. Target: under 2 s for the Pioneer 2-DX. Run by scripts/bench.
#include <fmt/format.h>

#include <chrono>
#include <thread>

#include "design/designer.hpp"
#include "spec/spec_json.hpp"

using namespace tachopll;

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  fmt::print("tachopll design benchmark ({} hardware threads, 1000 Monte Carlo builds)\n\n",
             std::thread::hardware_concurrency());
  for (const char* name : {"pioneer-2dx", "hobby-2wd-20slot", "geared-motor-12ppr"}) {
    const Spec spec = LoadSpecFile(dir + "/designs/" + name + ".json");
    DesignOptions options;
    double best = 1e9;
    DesignResult r;
    for (int i = 0; i < 3; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      r = RunDesign(spec, name, ChipLibrary::Builtin(), options);
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    int evaluations = 0;
    for (const Candidate& c : r.candidates) evaluations += c.summary.evaluations;
    fmt::print("{:<20} {:.2f} s (best of 3): {} optimiser evaluations over {} topologies, {} builds, "
               "yield {:.1f} %{}\n",
               name, best, evaluations, r.candidates.size(), r.tolerance.builds, 100 * r.tolerance.yield,
               std::string(name) == "pioneer-2dx" ? fmt::format(" (target < 2 s: {})", best < 2.0 ? "met" : "MISSED") : "");
  }
  return 0;
}
