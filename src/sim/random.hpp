#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace tachopll {

/// A seeded source of normal deviates that gives the same sequence on every platform:
/// std::mt19937_64 is fully specified, and Box–Muller is done here rather than by
/// std::normal_distribution (whose algorithm the standard leaves to the library).
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed) : engine_(seed) {}

  /// A deviate of mean 0 and standard deviation `sigma`.
  double Next(double sigma) {
    if (sigma == 0.0) return 0.0;
    if (has_spare_) {
      has_spare_ = false;
      return sigma * spare_;
    }
    // Uniforms in (0, 1]: 53 random bits, never zero, so the logarithm is finite.
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * 3.14159265358979323846 * u2);
    has_spare_ = true;
    return sigma * r * std::cos(2.0 * 3.14159265358979323846 * u2);
  }

  /// A uniform deviate in [0, 1).
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
  double spare_{0.0};
  bool has_spare_{false};
};

}  // namespace tachopll
