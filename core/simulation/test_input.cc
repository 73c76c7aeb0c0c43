#include "core/simulation/test_input.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

#include "core/invalid_argument.h"
#include "core/simulation/white_noise.h"
#include "core/invariant.h"

namespace foid {
namespace {

constexpr std::size_t kMaxSamples = 10'000'000;

// Feedback taps of maximum-length LFSRs, indexed by register length k (Xilinx XAPP052,
// table 3). Tap t means the bit delayed by t; each row is a primitive polynomial of degree
// k, so the register visits all 2^k − 1 non-zero states. Only lengths up to 24 are
// reachable (see the static_assert), so longer rows would be untested dead data.
struct LfsrTaps {
  int length;
  std::array<int, 4> taps;  // 0 marks an unused slot
};
// clang-format off
constexpr std::array<LfsrTaps, 23> kMaximumLengthTaps = {{
    {2, {2, 1, 0, 0}},       {3, {3, 2, 0, 0}},       {4, {4, 3, 0, 0}},
    {5, {5, 3, 0, 0}},       {6, {6, 5, 0, 0}},       {7, {7, 6, 0, 0}},
    {8, {8, 6, 5, 4}},       {9, {9, 5, 0, 0}},       {10, {10, 7, 0, 0}},
    {11, {11, 9, 0, 0}},     {12, {12, 6, 4, 1}},     {13, {13, 4, 3, 1}},
    {14, {14, 5, 3, 1}},     {15, {15, 14, 0, 0}},    {16, {16, 15, 13, 4}},
    {17, {17, 14, 0, 0}},    {18, {18, 11, 0, 0}},    {19, {19, 6, 2, 1}},
    {20, {20, 17, 0, 0}},    {21, {21, 19, 0, 0}},    {22, {22, 21, 0, 0}},
    {23, {23, 18, 0, 0}},    {24, {24, 23, 22, 17}},
}};
// clang-format on
constexpr int kLongestRegister = kMaximumLengthTaps.back().length;
static_assert((std::uint64_t{1} << kLongestRegister) - 1 >= kMaxSamples,
              "extend kMaximumLengthTaps: the longest register must cover kMaxSamples");

// The shortest register whose period covers the record, so that no stretch of the
// input is a copy of an earlier one.
const LfsrTaps& RegisterFor(std::size_t samples) {
  for (const LfsrTaps& row : kMaximumLengthTaps) {
    if ((std::uint64_t{1} << row.length) - 1 >= samples) return row;
  }
  FOID_UNREACHABLE("no LFSR long enough: samples ≤ kMaxSamples is checked before");
}

std::vector<double> MaximumLengthSequence(std::size_t samples, double amplitude,
                                          std::uint64_t seed) {
  const LfsrTaps& row = RegisterFor(samples);
  const int k = row.length;
  const std::uint64_t period = (std::uint64_t{1} << k) - 1;
  // State bit i holds the sequence value i steps ahead of the output bit 0, so the bit
  // delayed by t relative to the incoming one sits at position k − t.
  std::uint64_t feedback_mask = 0;
  for (int tap : row.taps) {
    if (tap != 0) feedback_mask |= std::uint64_t{1} << (k - tap);
  }
  // Any state in 1..2^k−1 lies on the single maximal cycle; zero is the lock-up state.
  std::mt19937_64 engine(seed);
  std::uint64_t state = engine() % period + 1;
  std::vector<double> sequence(samples);
  for (double& value : sequence) {
    value = (state & 1U) != 0 ? amplitude : -amplitude;
    const std::uint64_t incoming = std::popcount(state & feedback_mask) & 1U;
    state = (state >> 1) | (incoming << (k - 1));
  }
  return sequence;
}

}  // namespace

std::vector<double> GenerateTestInput(TestInputType type, std::size_t samples, double power,
                                      std::uint64_t seed) {
  RequireFinite(power, "input.power");
  Require(power > 0.0, "input.power", "must be > 0 (got " + FormatValue(power) + ")");
  Require(samples >= 1 && samples <= kMaxSamples, "samples",
          "must be between 1 and 10^7 (got " + std::to_string(samples) + ")");
  switch (type) {
    case TestInputType::kWhite:
      return WhiteGaussianNoise(samples, power, seed);
    case TestInputType::kPrbs:
      return MaximumLengthSequence(samples, std::sqrt(power), seed);
    case TestInputType::kStep:
      return std::vector<double>(samples, std::sqrt(power));
  }
  FOID_UNREACHABLE("a TestInputType outside the enum");
}

}  // namespace foid
