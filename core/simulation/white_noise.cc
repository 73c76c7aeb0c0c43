#include "core/simulation/white_noise.h"

#include <cmath>
#include <random>

#include "core/invalid_argument.h"

namespace foid {
namespace {

// A double in [0, 1) from the top 53 bits of one 64-bit output: every value is a multiple
// of 2^−53, exactly representable, and the same on every platform.
double UniformFromTop53Bits(std::mt19937_64& engine) {
  constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
  return static_cast<double>(engine() >> 11) * kTwoToMinus53;
}

}  // namespace

std::vector<double> WhiteGaussianNoise(std::size_t count, double variance, std::uint64_t seed) {
  RequireFinite(variance, "noise_variance");
  Require(variance >= 0.0, "noise_variance", "must be >= 0 (got " + FormatValue(variance) + ")");
  std::vector<double> samples(count, 0.0);
  if (variance == 0.0) return samples;
  const double standard_deviation = std::sqrt(variance);
  std::mt19937_64 engine(seed);
  for (std::size_t i = 0; i < count; i += 2) {
    double v1 = 0.0;
    double v2 = 0.0;
    double s = 0.0;
    // 2U − 1 is exact, so whether a pair is rejected is decided identically everywhere.
    // s == 0 is rejected because ln s would be −∞.
    do {
      v1 = 2.0 * UniformFromTop53Bits(engine) - 1.0;
      v2 = 2.0 * UniformFromTop53Bits(engine) - 1.0;
      s = v1 * v1 + v2 * v2;
    } while (s >= 1.0 || s == 0.0);
    const double scale = standard_deviation * std::sqrt(-2.0 * std::log(s) / s);
    samples[i] = v1 * scale;
    // An odd count drops the pair's second value, so sample i never depends on count.
    if (i + 1 < count) samples[i + 1] = v2 * scale;
  }
  return samples;
}

}  // namespace foid
