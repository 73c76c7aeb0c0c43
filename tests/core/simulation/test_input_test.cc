#include "core/simulation/test_input.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "core/simulation/white_noise.h"

namespace foid {
namespace {

double MeanSquare(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return sum / static_cast<double>(values.size());
}

std::vector<bool> Bits(const std::vector<double>& prbs) {
  std::vector<bool> bits;
  for (double v : prbs) bits.push_back(v > 0.0);
  return bits;
}

// The k-bit window starting at `start`, wrapping around the end of the record.
std::uint32_t Window(const std::vector<bool>& bits, std::size_t start, int k) {
  std::uint32_t window = 0;
  for (int j = 0; j < k; ++j) window = (window << 1) | bits[(start + j) % bits.size()];
  return window;
}

TEST(GenerateTestInput, PrbsTakesPlusMinusRootPowerAndHasMeanSquarePower) {
  constexpr double kPower = 2.7;
  const std::vector<double> prbs = GenerateTestInput(TestInputType::kPrbs, 1000, kPower, 7);
  ASSERT_EQ(prbs.size(), 1000U);
  for (double v : prbs) EXPECT_TRUE(v == std::sqrt(kPower) || v == -std::sqrt(kPower)) << v;
  // Every sample squares to the power, so only rounding separates the two.
  EXPECT_NEAR(MeanSquare(prbs), kPower, 1e-14 * kPower);
}

// A register of length k whose record is one full period 2^k − 1 shows every non-zero
// k-bit pattern exactly once as a cyclic window iff the sequence is maximal-length: no
// state repeats before 2^k − 1 steps and the zero state is never entered. This also checks
// that the shortest sufficient register is chosen (a longer one would repeat k-windows).
TEST(GenerateTestInput, PrbsHasMaximalPeriodForEveryRegisterLength) {
  for (int k = 2; k <= 23; ++k) {
    const std::size_t period = (std::size_t{1} << k) - 1;
    const std::vector<bool> bits =
        Bits(GenerateTestInput(TestInputType::kPrbs, period, 1.0, 1000 + k));
    std::vector<bool> seen(period + 1, false);
    std::size_t repeats = 0;
    for (std::size_t start = 0; start < period; ++start) {
      const std::uint32_t window = Window(bits, start, k);
      repeats += seen[window] || window == 0;
      seen[window] = true;
    }
    EXPECT_EQ(repeats, 0U) << "register length " << k;
    // An m-sequence has 2^(k−1) ones and 2^(k−1) − 1 zeros per period.
    EXPECT_EQ(std::count(bits.begin(), bits.end(), true), std::ptrdiff_t{1} << (k - 1)) << k;
  }
}

// The longest record uses the 24-bit register (2^23 − 1 < 10^7): no state repeats in it.
TEST(GenerateTestInput, LongestPrbsRecordNeverRepeatsAState) {
  constexpr int kRegister = 24;
  const std::vector<bool> bits = Bits(GenerateTestInput(TestInputType::kPrbs, 10'000'000, 1.0, 3));
  std::vector<bool> seen(std::size_t{1} << kRegister, false);
  std::size_t repeats = 0;
  for (std::size_t start = 0; start + kRegister <= bits.size(); ++start) {
    const std::uint32_t window = Window(bits, start, kRegister);
    repeats += seen[window];
    seen[window] = true;
  }
  EXPECT_EQ(repeats, 0U);
}

TEST(GenerateTestInput, PrbsIsSeededAndNeverLocksUp) {
  EXPECT_EQ(GenerateTestInput(TestInputType::kPrbs, 500, 1.0, 11),
            GenerateTestInput(TestInputType::kPrbs, 500, 1.0, 11));
  EXPECT_NE(GenerateTestInput(TestInputType::kPrbs, 500, 1.0, 11),
            GenerateTestInput(TestInputType::kPrbs, 500, 1.0, 12));
  // With k = 2 a zero initial state would give three −1s; no seed may produce it.
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const std::vector<double> prbs = GenerateTestInput(TestInputType::kPrbs, 3, 1.0, seed);
    EXPECT_GT(*std::max_element(prbs.begin(), prbs.end()), 0.0) << seed;
  }
}

TEST(GenerateTestInput, StepIsConstantRootPower) {
  EXPECT_EQ(GenerateTestInput(TestInputType::kStep, 4, 9.0, 1), std::vector<double>(4, 3.0));
  EXPECT_EQ(GenerateTestInput(TestInputType::kStep, 1, 2.0, 5),
            std::vector<double>(1, std::sqrt(2.0)));
}

TEST(GenerateTestInput, WhiteIsGaussianNoiseOfVariancePower) {
  constexpr std::size_t kSamples = 100000;
  constexpr double kPower = 3.0;
  const std::vector<double> white = GenerateTestInput(TestInputType::kWhite, kSamples, kPower, 5);
  EXPECT_EQ(white, WhiteGaussianNoise(kSamples, kPower, 5));
  // Standard error of the mean square of N(0, P) samples: P √(2/N) ≈ 0.013; allow 5.
  EXPECT_NEAR(MeanSquare(white), kPower, 5.0 * kPower * std::sqrt(2.0 / kSamples));
}

void ExpectInvalid(TestInputType type, std::size_t samples, double power,
                   const std::string& field) {
  try {
    GenerateTestInput(type, samples, power, 1);
    ADD_FAILURE() << "no throw for samples " << samples << ", power " << power;
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), field) << error.what();
  }
}

TEST(GenerateTestInput, BadArgumentsThrowNamingTheField) {
  for (TestInputType type : {TestInputType::kWhite, TestInputType::kPrbs, TestInputType::kStep}) {
    for (double power : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                         std::numeric_limits<double>::infinity()}) {
      ExpectInvalid(type, 10, power, "input.power");
    }
    ExpectInvalid(type, 0, 1.0, "samples");
    ExpectInvalid(type, 10'000'001, 1.0, "samples");
  }
  EXPECT_NO_THROW(GenerateTestInput(TestInputType::kStep, 10'000'000, 1.0, 1));
}

}  // namespace
}  // namespace foid
