#pragma once

#include <cstdint>
#include <vector>

namespace foid {

/// Standard excitation signals for `simulate` jobs, each with mean-square value `power`.
enum class TestInputType {
  kWhite = 0,  ///< Gaussian white noise of variance `power`.
  kPrbs = 1,   ///< Pseudo-random binary sequence ±√power (maximum-length LFSR, period 2^k−1).
  kStep = 2,   ///< Constant √power from t = 0.
};

/// Throws InvalidArgument on "input.power" (must be finite, > 0) or "samples" (1..10^7).
std::vector<double> GenerateTestInput(TestInputType type, std::size_t samples, double power,
                                      std::uint64_t seed);

}  // namespace foid
