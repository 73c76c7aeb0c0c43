// Robust input design (docs/reproduction.md, "robust design over α"): one SDP with an application
// LMI per scenario α_i. The checks are independent of the robust formulation: each scenario's basis
// and Hessian are built here from its own plant, and CheckApplication (a generalized eigenvalue of
// the pair N M(c), κV'') or a least-costly design of that scenario alone judges the result.
#include "core/design/robust_design.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "core/model/continuous_model.h"
#include "core/model/zero_order_hold.h"

namespace foid {
namespace {

// The paper's model at α: k = 1, T = 1 s, one ORA pair on [0.1, 100] rad/s, Ts = 0.05 s,
// λ0 = 0.1, the numerator free (the paper's α = 0.9 experiment), relative-error criterion.
ScenarioRequirement Scenario(double alpha, int fir_length = 20) {
  const DiscreteOeModel model = OeModelFromStateSpace(DiscretizeZeroOrderHold(
      ApproximateFractionalPlant(FractionalInertialPlant(1.0, 1.0, alpha), {}).state_space, 0.05));
  std::vector<int> free(model.numerator_terms());
  std::iota(free.begin(), free.end(), 0);
  ScenarioRequirement scenario;
  scenario.basis = ComputeFisherInformationBasis(model, free, 0.1, fir_length);
  scenario.hessian = ApplicationHessian(model, free, ApplicationCriterion::kRelativeFrequencyError);
  return scenario;
}

InputDesignProblem Problem(DesignObjective objective, const ScenarioRequirement& nominal,
                           const std::vector<double>& alphas) {
  InputDesignProblem problem;
  problem.objective = objective;
  problem.samples = 500;
  if (objective != DesignObjective::kMinPower) problem.power_bound = 1000.0;  // above the least-costly powers (266 at α = 0.9)
  problem.application = ApplicationRequirement{100.0, 0.95, nominal.hessian};
  for (double alpha : alphas) problem.scenarios.push_back(Scenario(alpha));
  return problem;
}

// The least-costly design of one scenario alone (the paper's method at that α).
InputDesign LeastCostly(const ScenarioRequirement& scenario) {
  InputDesignProblem problem;
  problem.objective = DesignObjective::kMinPower;
  problem.samples = 500;
  problem.application = ApplicationRequirement{100.0, 0.95, scenario.hessian};
  const InputDesign design = DesignInput(scenario.basis, problem);
  EXPECT_EQ(design.status, SdpStatus::kOptimal) << design.reason;
  return design;
}

double LeastCostlyPower(const ScenarioRequirement& scenario) { return LeastCostly(scenario).power; }

ApplicationCheck Check(const ScenarioRequirement& scenario, const std::vector<double>& c) {
  return CheckApplication(scenario.basis, c, 500,
                          ApplicationRequirement{100.0, 0.95, scenario.hessian});
}

// The solvers are held to 1e-6 relative (the ladder's acceptance, input_design.h), so 1e-6
// is the tolerance of every comparison of two solves here.
constexpr double kSolveTolerance = 1e-6;

TEST(RobustDesign, TheNominalAlphaAsItsOnlyScenarioGivesTheNominalDesign) {
  const ScenarioRequirement nominal = Scenario(0.9);
  // A is strictly convex in M(c), not in c: with 2 free parameters M has 3 entries against
  // 20 coefficients, so many spectra share the optimal M and the backend may return any of
  // them (c differed by 0.4 % here). The FIM and the objective are unique, and compared;
  // min-power: the least power is unique. The objective is flat to first order at its
  // optimum, so a solve held to 1e-6 in the objective fixes M(c) only to about √1e-6 (CSDP's
  // two solves differed by 1.4e-5 relative in M and agreed to 1e-6 in the objective).
  const double fim_tolerance = std::sqrt(kSolveTolerance);
  const RobustDesign a = DesignRobustInput(nominal.basis, Problem(DesignObjective::kAOptimal, nominal, {0.9}));
  ASSERT_EQ(a.robust.status, SdpStatus::kOptimal) << a.robust.reason;
  ASSERT_EQ(a.nominal.status, SdpStatus::kOptimal) << a.nominal.reason;
  EXPECT_LT((a.robust.fim - a.nominal.fim).norm(), fim_tolerance * a.nominal.fim.norm());
  EXPECT_NEAR(a.robust.objective_value, a.nominal.objective_value,
              kSolveTolerance * a.nominal.objective_value);
  const RobustDesign p =
      DesignRobustInput(nominal.basis, Problem(DesignObjective::kMinPower, nominal, {0.9}));
  ASSERT_EQ(p.robust.status, SdpStatus::kOptimal) << p.robust.reason;
  EXPECT_NEAR(p.robust.power, p.nominal.power, kSolveTolerance * p.nominal.power);
  ASSERT_TRUE(p.price_of_robustness.has_value());
  EXPECT_NEAR(*p.price_of_robustness, 1.0, kSolveTolerance);
}

TEST(RobustDesign, MinPowerSatisfiesEveryScenarioAndCostsAtLeastEachAlone) {
  const ScenarioRequirement nominal = Scenario(0.9);
  const std::vector<double> alphas = {0.85, 0.95};
  const RobustDesign design =
      DesignRobustInput(nominal.basis, Problem(DesignObjective::kMinPower, nominal, alphas));
  ASSERT_EQ(design.robust.status, SdpStatus::kOptimal) << design.robust.reason;
  ASSERT_EQ(design.nominal.status, SdpStatus::kOptimal) << design.nominal.reason;
  double largest_alone = LeastCostlyPower(nominal);
  for (double alpha : alphas) {
    const ScenarioRequirement scenario = Scenario(alpha);  // built again, independently
    const ApplicationCheck check = Check(scenario, design.robust.c);
    EXPECT_GE(check.margin, -kSolveTolerance) << "alpha " << alpha;
    const double alone = LeastCostlyPower(scenario);
    EXPECT_GE(design.robust.power, alone * (1.0 - kSolveTolerance)) << "alpha " << alpha;
    largest_alone = std::max(largest_alone, alone);
  }
  ASSERT_TRUE(design.price_of_robustness.has_value());
  EXPECT_GE(*design.price_of_robustness, 1.0 - kSolveTolerance);
  EXPECT_GE(design.robust.power, largest_alone * (1.0 - kSolveTolerance));
  ASSERT_EQ(design.robust.scenario_checks.size(), alphas.size());
  for (const ApplicationCheck& check : design.robust.scenario_checks)
    EXPECT_GE(check.margin, -kSolveTolerance);
}

// α = 0.85 needs the most power of {0.85, 0.9, 0.95} (354 against 266 and 227 (input
// units)²). When the other two LMIs are slack at the robust point (margin well above the
// solvers' 1e-6), complementary slackness gives them zero multipliers, so the robust point
// is a KKT point of 0.85's least-costly problem alone (convex: its optimum): the robust
// power equals 0.85's own to the solvers' accuracy.
TEST(RobustDesign, WhenOneScenarioDominatesTheRobustPowerIsItsOwn) {
  const ScenarioRequirement nominal = Scenario(0.9);
  const ScenarioRequirement low = Scenario(0.85);
  const ScenarioRequirement high = Scenario(0.95);
  const double alone = LeastCostlyPower(low);
  EXPECT_GT(alone, LeastCostlyPower(nominal));
  EXPECT_GT(alone, LeastCostlyPower(high));
  const RobustDesign design =
      DesignRobustInput(nominal.basis, Problem(DesignObjective::kMinPower, nominal, {0.85, 0.95}));
  ASSERT_EQ(design.robust.status, SdpStatus::kOptimal) << design.robust.reason;
  ASSERT_GT(Check(nominal, design.robust.c).margin, 1e-3) << "0.9 is active: 0.85 does not dominate";
  ASSERT_GT(Check(high, design.robust.c).margin, 1e-3) << "0.95 is active: 0.85 does not dominate";
  EXPECT_NEAR(design.robust.power, alone, kSolveTolerance * alone);
  // The point of a robust design: the nominal one misses the set at α = 0.85.
  ASSERT_EQ(design.nominal_checks.size(), 2u);
  EXPECT_LT(design.nominal_checks[0].margin, 0.0);
  EXPECT_FALSE(design.nominal_checks[0].satisfied);
}

TEST(RobustDesign, RejectsScenariosOfAnotherFirLengthAndWithoutAnApplicationSet) {
  const ScenarioRequirement nominal = Scenario(0.9);
  InputDesignProblem problem = Problem(DesignObjective::kAOptimal, nominal, {});
  problem.scenarios.push_back(Scenario(0.95, 10));
  try {
    DesignInput(nominal.basis, problem);
    FAIL() << "a scenario with 10 FIM terms against 20 was accepted";
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "design.robust.scenarios[0]");
  }
  problem.scenarios = {Scenario(0.95)};
  problem.application.reset();
  try {
    DesignInput(nominal.basis, problem);
    FAIL() << "scenarios without an application set were accepted";
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "design.robust");
  }
}

}  // namespace
}  // namespace foid
