#include "core/design/ora_advisor.h"

#include <string>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"

namespace foid {
namespace {

// The paper's α = 0.9 experiment (examples/paper_experiment_alpha_0.9.json): k = T = 1,
// model ORA 1 pair on [0.1, 100] rad/s, Ts = 0.05 s, N = 500, λ = 0.1, the numerator free;
// a white input of unit power.
OraAdviceProblem PaperProblem() {
  OraAdviceProblem problem;
  problem.plant = FractionalInertialPlant(1.0, 1.0, 0.9);
  problem.model_ora.band_low_rad_s = 0.1;
  problem.model_ora.band_high_rad_s = 100.0;
  problem.model_ora.pairs = 1;
  problem.sampling_period_s = 0.05;
  problem.samples = 500;
  problem.noise_variance = 0.1;
  problem.spectrum = {1.0};
  problem.free = AdvisedFree::kNumerator;
  return problem;
}

const OraAdvice& PaperAdvice() {
  static const OraAdvice advice = AdviseOra(PaperProblem());
  return advice;
}

const OraCandidate& Candidate(const OraAdvice& advice, const OraOptions& band, int pairs) {
  for (const OraCandidate& c : advice.candidates) {
    if (c.ora.pairs == pairs && c.ora.band_low_rad_s == band.band_low_rad_s &&
        c.ora.band_high_rad_s == band.band_high_rad_s)
      return c;
  }
  ADD_FAILURE() << "no candidate with " << pairs << " pairs";
  return advice.candidates.front();
}

// The paper's one-pair model of the α = 0.9 plant: even at unit input power its bias power
// (≈ 6.1e-4 (output units)²) is above λ n / N = 0.1 · 2 / 500 = 4e-4, and it is flagged.
TEST(OraAdvisorTest, ThePapersOnePairModelIsFlagged) {
  const OraAdvice& advice = PaperAdvice();
  EXPECT_EQ(advice.model_ora.parameters, 2);  // b_0, b_1: the numerator is free
  EXPECT_DOUBLE_EQ(advice.model_ora.error_power, 0.1 * 2 / 500);
  EXPECT_GT(advice.model_ora.ratio, 1.0);
  ASSERT_FALSE(advice.warnings.empty());
  EXPECT_EQ(advice.warnings[0].rfind("model_ora: 1 pair on [0.1, 1e+02] rad/s: bias power", 0), 0u)
      << advice.warnings[0];
}

// The choice meets the criterion, the same band with one pair fewer does not, and no
// candidate with fewer states meets it (the rule: fewest states, ties to the narrowest band).
TEST(OraAdvisorTest, TheChoiceMeetsTheCriterionAndOnePairFewerDoesNot) {
  const OraAdvice& advice = PaperAdvice();
  ASSERT_TRUE(advice.chosen.has_value());
  const OraCandidate& chosen = advice.candidates[*advice.chosen];
  EXPECT_LE(chosen.bias_power, chosen.error_power);
  ASSERT_GT(chosen.ora.pairs, 1);
  EXPECT_GT(Candidate(advice, chosen.ora, chosen.ora.pairs - 1).ratio, 1.0);
  const double width = chosen.ora.band_high_rad_s / chosen.ora.band_low_rad_s;
  for (const OraCandidate& c : advice.candidates) {
    if (c.states < chosen.states) {
      EXPECT_GT(c.ratio, 1.0) << c.ora.pairs;
    }
    if (c.states == chosen.states && c.ratio <= 1.0) {
      EXPECT_GE(c.ora.band_high_rad_s / c.ora.band_low_rad_s, width);
    }
  }
}

// On the widest band (the data band widened by 3 decades) the bias falls with every pair
// until the band's edges, not the pair density, set it: strictly for 1 … 8 pairs, and from
// there on within 1 % of that floor (measured: 1.75e-6 to 1.76e-6 for 8 … 20 pairs).
TEST(OraAdvisorTest, BiasFallsWithPairsOnThisPlant) {
  const OraAdvice& advice = PaperAdvice();
  const OraOptions widest = CandidateBands(PaperProblem().model_ora, 0.05, 500).back();
  for (int p = 2; p <= 8; ++p)
    EXPECT_LT(Candidate(advice, widest, p).bias_power, Candidate(advice, widest, p - 1).bias_power) << p;
  const double floor = Candidate(advice, widest, 8).bias_power;
  for (int p = 9; p <= 20; ++p)
    EXPECT_NEAR(Candidate(advice, widest, p).bias_power, floor, 0.01 * floor) << p;
  for (const OraCandidate& c : advice.candidates)
    EXPECT_LT(c.quadrature_error, 1e-6 * c.bias_power);
  // The reference itself moves the biases far less than the criterion's scale.
  EXPECT_LT(advice.reference_change, 0.01 * advice.model_ora.error_power);
}

// b² is linear in Φu: a white input of power 1000 multiplies every bias power by 1000
// (to rounding; the quadrature is the same sum with scaled weights).
TEST(OraAdvisorTest, BiasPowerScalesWithInputPower) {
  OraAdviceProblem problem = PaperProblem();
  problem.max_pairs = 3;
  problem.spectrum = {1000.0};
  const OraAdvice loud = AdviseOra(problem);
  for (std::size_t i = 0; i < loud.candidates.size(); ++i) {
    const OraCandidate& quiet = Candidate(PaperAdvice(), loud.candidates[i].ora, loud.candidates[i].ora.pairs);
    EXPECT_NEAR(loud.candidates[i].bias_power, 1000 * quiet.bias_power, 1e-10 * loud.candidates[i].bias_power);
  }
}

// At α = 1 every ORA model is the exact integer-order plant: no bias, one pair suffices.
TEST(OraAdvisorTest, AnIntegerOrderNeedsNoPairs) {
  OraAdviceProblem problem = PaperProblem();
  problem.plant = FractionalInertialPlant(1.0, 1.0, 1.0);
  problem.max_pairs = 2;
  const OraAdvice advice = AdviseOra(problem);
  for (const OraCandidate& c : advice.candidates) EXPECT_LT(c.bias_power, 1e-20);
  ASSERT_TRUE(advice.chosen.has_value());
  EXPECT_EQ(advice.candidates[*advice.chosen].ora.pairs, 1);
  EXPECT_TRUE(advice.warnings.empty());
}

std::string FieldOf(const OraAdviceProblem& problem) {
  try {
    AdviseOra(problem);
  } catch (const InvalidArgument& error) {
    return error.field();
  }
  return "";
}

TEST(OraAdvisorTest, BadProblemsNameTheField) {
  OraAdviceProblem problem = PaperProblem();
  problem.noise_variance = 0.0;
  EXPECT_EQ(FieldOf(problem), "noise_variance");
  problem = PaperProblem();
  problem.max_pairs = 0;
  EXPECT_EQ(FieldOf(problem), "advise.max_pairs");
  problem = PaperProblem();
  problem.spectrum = {};
  EXPECT_EQ(FieldOf(problem), "design.spectrum");
}

TEST(OraAdvisorTest, AFinerReferenceContainsEveryCandidate) {
  const OraOptions model = PaperProblem().model_ora;
  EXPECT_TRUE(IsFinerReference(DefaultReferenceOra(0.05, 500), model, 0.05, 500, 20));
  OraOptions coarse = DefaultReferenceOra(0.05, 500);
  coarse.pairs = 20;
  EXPECT_FALSE(IsFinerReference(coarse, model, 0.05, 500, 20));
  OraOptions narrow = DefaultReferenceOra(0.05, 500);
  narrow.band_high_rad_s = 1000.0;  // below the widest candidate's 1990 rad/s
  EXPECT_FALSE(IsFinerReference(narrow, model, 0.05, 500, 20));
}

}  // namespace
}  // namespace foid
