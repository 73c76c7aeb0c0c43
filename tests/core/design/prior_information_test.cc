// InputDesignProblem::prior_information: the design of the total P + N M(c), checked against
// solutions derived without the prior code path (homogeneity of the least-costly program, the
// limit of a prior that pins one parameter, the other backend).
#include <cmath>

#include <gtest/gtest.h>

#include "core/design/input_design.h"
#include "core/invalid_argument.h"
#include "core/model/continuous_model.h"
#include "core/model/zero_order_hold.h"
#include "core/sdp/csdp_solver.h"
#include "core/sdp/dsdp_solver.h"

namespace foid {
namespace {

constexpr long kSamples = 500;

// The paper's model (k = 1, T = 1 s, one pair on [0.1, 100] rad/s, Ts = 0.05 s, λ0 = 0.1).
struct Case {
  FisherInformationBasis basis;
  ApplicationRequirement requirement;
};

Case Paper(double alpha, std::vector<int> free) {
  const DiscreteOeModel model = OeModelFromStateSpace(DiscretizeZeroOrderHold(
      ApproximateFractionalPlant(FractionalInertialPlant(1.0, 1.0, alpha), {}).state_space, 0.05));
  return {ComputeFisherInformationBasis(model, free, 0.1, 20),
          {100.0, 0.95, ApplicationHessian(model, free, ApplicationCriterion::kRelativeFrequencyError)}};
}

InputDesignProblem Problem(DesignObjective objective, const Case& paper) {
  InputDesignProblem problem;
  problem.objective = objective;
  problem.samples = kSamples;
  if (objective == DesignObjective::kMinPower) problem.application = paper.requirement;
  else problem.power_bound = 170.0;
  return problem;
}

double RelativeDifference(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(PriorInformation, AnExplicitZeroPriorIsTodaysDesignBitForBit) {
  const Case paper = Paper(0.9, {0, 1});
  for (DesignObjective objective : {DesignObjective::kMinPower, DesignObjective::kAOptimal,
                                    DesignObjective::kDOptimal, DesignObjective::kEOptimal}) {
    InputDesignProblem with_zero = Problem(objective, paper);
    with_zero.prior_information = Eigen::MatrixXd::Zero(2, 2);
    const InputDesign today = DesignInput(paper.basis, Problem(objective, paper));
    const InputDesign zero = DesignInput(paper.basis, with_zero);
    ASSERT_EQ(today.status, SdpStatus::kOptimal) << ToString(objective) << today.reason;
    ASSERT_EQ(zero.c.size(), today.c.size());
    for (std::size_t k = 0; k < today.c.size(); ++k)
      EXPECT_EQ(zero.c[k], today.c[k]) << ToString(objective) << " c_" << k;
    EXPECT_EQ(zero.objective_value, today.objective_value) << ToString(objective);
    EXPECT_EQ(zero.iterations, today.iterations) << ToString(objective);
  }
}

// One free parameter: N M(c) = N Σ_k c_k m_k is linear in c and the feasible set of
// N M(c) + p ≥ κ v is {c : Σ c_k m_k ≥ (κ v − p)/N}, the prior-free set scaled by
// (1 − p/(κ v)); the least power scales by the same factor (the prior-free optimum is the
// reference, solved without any prior).
TEST(PriorInformation, LeastCostlyPowerDropsByThePriorsShareOfTheRequirement) {
  const Case paper = Paper(1.0, {0});
  const InputDesign reference = DesignInput(paper.basis, Problem(DesignObjective::kMinPower, paper));
  ASSERT_EQ(reference.status, SdpStatus::kOptimal) << reference.reason;
  const double required = ApplicationScale(paper.requirement, 1) * paper.requirement.hessian(0, 0);
  for (double share : {0.1, 0.5, 0.9}) {
    InputDesignProblem problem = Problem(DesignObjective::kMinPower, paper);
    problem.prior_information = Eigen::MatrixXd::Constant(1, 1, share * required);
    const InputDesign design = DesignInput(paper.basis, problem);
    ASSERT_EQ(design.status, SdpStatus::kOptimal) << design.reason;
    // 1e-6: the backends' relative accuracy on the power.
    EXPECT_LT(RelativeDifference(design.power, (1.0 - share) * reference.power), 1e-6) << share;
    ASSERT_TRUE(design.application.has_value());
    EXPECT_TRUE(design.application->satisfied || design.application->margin > -1e-6) << share;
    EXPECT_LT(RelativeDifference(design.application->power_needed, design.power), 1e-6) << share;
  }
}

// A prior that pins b_0 (10^6 times the information a whole experiment gives about it)
// leaves tr (P + N M)⁻¹ = 1/P_00 + 1/(N S(c)) to first order, S the Schur complement of M's
// b_0 entry; as P_00 → ∞, S → M_11, so the A design must put its power where b_1 is learnt:
// the one-parameter design of b_1 alone (solved without a prior) is the reference.
TEST(PriorInformation, APriorThatPinsOneParameterLeavesTheOthersDesign) {
  const Case both = Paper(0.9, {0, 1});
  const Case second_alone = Paper(0.9, {1});
  const InputDesign alone = DesignInput(second_alone.basis, Problem(DesignObjective::kAOptimal, second_alone));
  ASSERT_EQ(alone.status, SdpStatus::kOptimal) << alone.reason;
  const InputDesign today = DesignInput(both.basis, Problem(DesignObjective::kAOptimal, both));
  InputDesignProblem problem = Problem(DesignObjective::kAOptimal, both);
  problem.prior_information = Eigen::MatrixXd::Zero(2, 2);
  problem.prior_information(0, 0) = 1e6 * kSamples * today.fim(0, 0);
  const InputDesign pinned = DesignInput(both.basis, problem);
  ASSERT_EQ(pinned.status, SdpStatus::kOptimal) << pinned.reason;
  // M_11 of the pinned design reaches the one-parameter optimum (1e-5: the solver's accuracy
  // with the b_0 term 10^6 times smaller than the prior's); today's design,
  // which must learn b_0 as well, gets measurably less.
  EXPECT_LT(RelativeDifference(pinned.fim(1, 1), alone.fim(0, 0)), 1e-5);
  EXPECT_LT(today.fim(1, 1), alone.fim(0, 0) * (1.0 - 1e-3));
  // The criterion against its limit 1/P_00 + 1/(N M_11*): measured 1.4e-5 apart (the
  // neglected Schur term is below 1e-6; the rest is the solver's accuracy on a program whose
  // information blocks span 10^6), held to 5e-5.
  EXPECT_NEAR(pinned.objective_value, 1.0 / problem.prior_information(0, 0) +
                                          1.0 / (kSamples * alone.fim(0, 0)),
              5e-5 * pinned.objective_value);
}

TEST(PriorInformation, DsdpAndCsdpAgreeWithAPrior) {
  const Case paper = Paper(0.9, {0, 1});
  const auto dsdp = MakeDsdpSolver();
  const auto csdp = MakeCsdpSolver();
  for (DesignObjective objective : {DesignObjective::kMinPower, DesignObjective::kAOptimal,
                                    DesignObjective::kDOptimal, DesignObjective::kEOptimal}) {
    InputDesignProblem problem = Problem(objective, paper);
    // Half the requirement's information, along its own shape (a prior from an earlier run).
    problem.prior_information =
        0.5 * ApplicationScale(paper.requirement, 2) * paper.requirement.hessian;
    const InputDesign a = DesignInput(paper.basis, problem, *dsdp);
    const InputDesign b = DesignInput(paper.basis, problem, *csdp);
    ASSERT_EQ(a.status, SdpStatus::kOptimal) << ToString(objective) << a.reason;
    ASSERT_EQ(b.status, SdpStatus::kOptimal) << ToString(objective) << b.reason;
    EXPECT_LT(RelativeDifference(a.objective_value, b.objective_value), 1e-6) << ToString(objective);
    const InputDesign today = DesignInput(paper.basis, Problem(objective, paper));
    // The prior is information: every criterion of the total is better than without it.
    if (objective == DesignObjective::kAOptimal || objective == DesignObjective::kMinPower)
      EXPECT_LT(b.objective_value, today.objective_value) << ToString(objective);
    else
      EXPECT_GT(b.objective_value, today.objective_value) << ToString(objective);
  }
}

void ExpectRefused(const InputDesignProblem& problem, const FisherInformationBasis& basis,
                   const std::string& rule_part) {
  try {
    DesignInput(basis, problem);
    ADD_FAILURE() << "accepted a prior that breaks: " << rule_part;
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "design.prior_information.fim");
    EXPECT_NE(error.rule().find(rule_part), std::string::npos) << error.rule();
  }
}

TEST(PriorInformation, AnIndefiniteAsymmetricOrMisSizedPriorIsRefusedByField) {
  const Case paper = Paper(0.9, {0, 1});
  InputDesignProblem problem = Problem(DesignObjective::kAOptimal, paper);
  problem.prior_information = Eigen::Matrix2d{{1.0, 2.0}, {2.0, 1.0}};  // eigenvalues 3, −1
  ExpectRefused(problem, paper.basis, "positive semidefinite");
  problem.prior_information = Eigen::Matrix2d{{1.0, 0.5}, {0.0, 1.0}};
  ExpectRefused(problem, paper.basis, "symmetric");
  problem.prior_information = Eigen::Matrix3d::Identity();
  ExpectRefused(problem, paper.basis, "must be 2×2");
}

}  // namespace
}  // namespace foid
