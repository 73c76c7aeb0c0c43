#pragma once

#include <cstdint>
#include <vector>

namespace foid {

/// Standard excitation signals for `simulate` jobs, each with mean-square value `power`.
enum class TestInputType {
  kWhite = 0,  ///< Gaussian white noise of variance `power` (WhiteGaussianNoise, `seed`).
  kPrbs = 1,   ///< Pseudo-random binary sequence ±√power (maximum-length LFSR, period 2^k−1).
  kStep = 2,   ///< Constant √power from t = 0 (`seed` is unused).
};

/// `samples` values of the chosen test signal.
///
/// PRBS: a Fibonacci linear-feedback shift register of length k, the smallest k ≥ 2 with
/// 2^k − 1 ≥ samples (k ≤ 24 because samples ≤ 10^7), with a primitive feedback polynomial
/// (taps from Xilinx XAPP052, "Efficient Shift Registers, LFSR Counters, and Long
/// Pseudo-Random Sequence Generators", 1996), so the bit sequence has the maximal period
/// 2^k − 1 and the record never repeats. The initial register state is derived from `seed`
/// (first std::mt19937_64 output) and is never zero. Bit 1 maps to +√power, bit 0 to −√power,
/// so every sample squares to `power`.
///
/// Throws InvalidArgument on "input.power" (must be finite, > 0) or "samples" (1..10^7).
std::vector<double> GenerateTestInput(TestInputType type, std::size_t samples, double power,
                                      std::uint64_t seed);

}  // namespace foid
