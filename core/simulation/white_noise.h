#pragma once

#include <cstdint>
#include <vector>

namespace foid {

/// `count` samples of zero-mean white Gaussian noise of the given variance λ:
///   e(t) = √λ · z(t),  z(t) ~ N(0, 1) independent.
///
/// The engine is std::mt19937_64 seeded with `seed` (its output sequence is fixed by the
/// C++ standard). Uniforms are U = (top 53 bits of one engine output) · 2^−53 ∈ [0, 1), and
/// z comes from the Marsaglia polar method (Marsaglia & Bray, SIAM Review 6(3), 1964):
/// draw v1, v2 = 2U − 1 until 0 < s = v1² + v2² < 1, then v1·√(−2 ln s / s) and
/// v2·√(−2 ln s / s) are two independent N(0, 1) samples. Both steps are written out here,
/// so a seed gives the same samples with every standard library (std::normal_distribution
/// does not promise that); only std::log may differ in the last bit between C libraries.
/// Sample i does not depend on `count`: a longer draw extends a shorter one.
///
/// Variance 0 gives zeros. Throws InvalidArgument on "noise_variance" unless it is finite
/// and ≥ 0.
std::vector<double> WhiteGaussianNoise(std::size_t count, double variance, std::uint64_t seed);

}  // namespace foid
