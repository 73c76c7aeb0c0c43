#pragma once

#include <cstdint>
#include <vector>

namespace foid {

/// `count` samples of zero-mean white Gaussian noise of the given variance, from a 64-bit
/// Mersenne Twister seeded with `seed` and the Marsaglia polar method. Both are fully
/// specified, so a seed gives the same samples on every platform and standard library
/// (std::normal_distribution does not promise that).
std::vector<double> WhiteGaussianNoise(std::size_t count, double variance, std::uint64_t seed);

}  // namespace foid
