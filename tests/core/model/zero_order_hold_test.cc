#include "core/model/zero_order_hold.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/model/continuous_model.h"
#include "core/invalid_argument.h"

namespace foid {
namespace {

DiscreteOeModel PaperModel(double alpha) {
  const ContinuousModel model = ApproximateFractionalPlant(FractionalInertialPlant(1, 1, alpha), {});
  return OeModelFromStateSpace(DiscretizeZeroOrderHold(model.state_space, 0.05));
}

// The paper's printed models (k = 1, T = 1 s, Ts = 0.05 s, one pair on [0.1, 100] rad/s),
// eqs. (31), (34) and (36), within one unit of the last printed digit: the paper truncates
// some values (0.04877 → 0.0487) and rounds others (−0.02615 → −0.0262).
constexpr double kLastDigit = 1e-4;
TEST(PaperModels, AlphaOne) {
  const DiscreteOeModel model = PaperModel(1.0);
  EXPECT_EQ(model.delay, 1);
  ASSERT_EQ(model.b.size(), 1u);
  ASSERT_EQ(model.f.size(), 2u);
  EXPECT_NEAR(model.b[0], 0.0487, kLastDigit);
  EXPECT_NEAR(model.f[1], -0.9512, kLastDigit);
  // Closed form: b = 1 − e^{−Ts}, f_1 = −e^{−Ts}.
  EXPECT_NEAR(model.b[0], 1.0 - std::exp(-0.05), 1e-14);
  EXPECT_NEAR(model.f[1], -std::exp(-0.05), 1e-14);
}

TEST(PaperModels, AlphaZeroPointNine) {
  const DiscreteOeModel model = PaperModel(0.9);
  EXPECT_EQ(model.delay, 0);
  ASSERT_EQ(model.b.size(), 2u);
  ASSERT_EQ(model.f.size(), 2u);
  EXPECT_NEAR(model.b[0], 0.0156, kLastDigit);
  EXPECT_NEAR(model.b[1], 0.0379, kLastDigit);
  EXPECT_NEAR(model.f[1], -0.9397, kLastDigit);
}

TEST(PaperModels, AlphaOnePointOne) {
  // The paper prints θ1 + θ2 q⁻¹ over F; the plant is strictly proper, so the ZOH model
  // has one sample of delay in front of that numerator.
  const DiscreteOeModel model = PaperModel(1.1);
  EXPECT_EQ(model.delay, 1);
  ASSERT_EQ(model.b.size(), 2u);
  ASSERT_EQ(model.f.size(), 3u);
  EXPECT_NEAR(model.b[0], 0.0327, kLastDigit);
  EXPECT_NEAR(model.b[1], -0.0262, kLastDigit);
  EXPECT_NEAR(model.f[1], -1.86, 1e-2);  // printed to 3 digits
  EXPECT_NEAR(model.f[2], 0.8663, kLastDigit);
}

TEST(DiscretizeZeroOrderHold, FirstOrderClosedForm) {
  StateSpace plant;  // 2/(s + 3)
  plant.a = Eigen::MatrixXd::Constant(1, 1, -3.0);
  plant.b = Eigen::VectorXd::Constant(1, 1.0);
  plant.c = Eigen::RowVectorXd::Constant(1, 2.0);
  const StateSpace discrete = DiscretizeZeroOrderHold(plant, 0.2);
  EXPECT_NEAR(discrete.a(0, 0), std::exp(-0.6), 1e-15);
  EXPECT_NEAR(discrete.b(0), (1.0 - std::exp(-0.6)) / 3.0, 1e-15);
  EXPECT_DOUBLE_EQ(discrete.sampling_period_s, 0.2);
}

TEST(OeModelFromStateSpace, MatchesTheStateSpaceResponse) {
  const OraOptions three{.band_low_rad_s = 1e-2, .band_high_rad_s = 1e2, .pairs = 3};
  for (double alpha : {0.6, 1.1, 1.8}) {
    const StateSpace discrete = DiscretizeZeroOrderHold(
        ApproximateFractionalPlant(FractionalInertialPlant(1.5, 2.0, alpha), three).state_space,
        0.1);
    const DiscreteOeModel model = OeModelFromStateSpace(discrete);
    for (double w : {0.01, 0.3, 3.0, 30.0}) {
      EXPECT_NEAR(std::abs(model.FrequencyResponse(w) / discrete.FrequencyResponse(w) - 1.0), 0.0,
                  1e-7)
          << alpha << " " << w;
    }
  }
}

TEST(DiscretizeZeroOrderHold, RejectsBadSamplingTime) {
  const StateSpace plant = ApproximateFractionalPlant(FractionalInertialPlant(1, 1, 1), {}).state_space;
  for (double ts : {0.0, -0.05, std::nan(""), HUGE_VAL}) {
    try {
      DiscretizeZeroOrderHold(plant, ts);
      ADD_FAILURE() << ts;
    } catch (const InvalidArgument& error) {
      EXPECT_EQ(error.field(), "sampling_time");
    }
  }
}

}  // namespace
}  // namespace foid
