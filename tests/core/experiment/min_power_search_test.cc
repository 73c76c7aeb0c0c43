#include "core/experiment/min_power_search.h"

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "core/model/continuous_model.h"
#include "core/model/zero_order_hold.h"

namespace foid {
namespace {

// The paper's α = 0.9 plant (one ORA pair, Ts = 0.05 s, b free), short records and an
// application set on b so that one level of 30 runs is quick.
MonteCarloSetup SearchSetup() {
  MonteCarloSetup setup;
  setup.plant = ApproximateFractionalPlant(FractionalInertialPlant(1.0, 1.0, 0.9), {}).state_space;
  setup.model = OeModelFromStateSpace(DiscretizeZeroOrderHold(setup.plant, 0.05));
  setup.free = {0, 1};
  setup.spectrum = {2.0, 0.8, 0.3};
  setup.samples = 200;
  setup.simulation.method = SimulationMethod::kExactRecursion;
  setup.seed = 5;
  setup.application_hessian = Eigen::MatrixXd::Identity(2, 2) * 1e4;
  setup.gamma = 1.0;
  return setup;
}

constexpr int kRuns = 30;

int InsideAt(const MonteCarloSetup& setup, double scale) {
  MonteCarloSetup scaled = setup;
  for (double& c : scaled.spectrum) c *= scale;
  int inside = 0;
  for (const MonteCarloRun& run : RunMonteCarloTrials(scaled, 0, kRuns))
    inside += run.simulation_succeeded && run.inside_application ? 1 : 0;
  return inside;
}

// The answer's defining property, recomputed from RunMonteCarloTrials itself: at s the share
// reaches p, one grid step (1 + tol) lower it does not.
TEST(SearchMinimumPower, AnswerIsTheLeastGridPowerThatReachesTheProbability) {
  const MonteCarloSetup setup = SearchSetup();
  MinPowerSearchOptions options;
  options.probability = 0.8;
  options.relative_tolerance = 0.05;
  std::vector<MinPowerStep> reported;
  const MinPowerSearchResult result = SearchMinimumPower(
      setup, kRuns, options, [&](const MinPowerStep& step) { reported.push_back(step); });
  ASSERT_TRUE(result.found) << result.message;
  EXPECT_EQ(result.asymptotic_power, 2.0);
  EXPECT_DOUBLE_EQ(result.monte_carlo_power, result.scale * 2.0);
  EXPECT_EQ(result.ratio, result.scale);
  const MinPowerStep& answer = result.steps[result.answer_step];
  const MinPowerStep& below = result.steps[result.below_step];
  EXPECT_EQ(answer.grid_index, below.grid_index + 1);
  // Grid neighbours: the scales' ratio is (1 + tol) up to rounding of pow.
  EXPECT_NEAR(answer.scale / below.scale, 1.05, 1e-12);
  const int inside = InsideAt(setup, answer.scale);
  EXPECT_EQ(inside, answer.inside);
  EXPECT_GE(static_cast<double>(inside) / kRuns, options.probability);
  EXPECT_LT(static_cast<double>(InsideAt(setup, below.scale)) / kRuns, options.probability);
  // Every level went to the progress callback, in order.
  ASSERT_EQ(reported.size(), result.steps.size());
  for (std::size_t k = 0; k < reported.size(); ++k)
    EXPECT_EQ(reported[k].grid_index, result.steps[k].grid_index);
  EXPECT_EQ(result.steps.front().grid_index, 0);  // the search starts at the given spectrum
  EXPECT_LE(result.interval.low, answer.inside_fraction);
  EXPECT_GE(result.interval.high, answer.inside_fraction);
}

TEST(SearchMinimumPower, SameResultOnRepeat) {
  const MonteCarloSetup setup = SearchSetup();
  MinPowerSearchOptions options;
  options.probability = 0.6;
  options.relative_tolerance = 0.1;
  const MinPowerSearchResult first = SearchMinimumPower(setup, kRuns, options);
  const MinPowerSearchResult second = SearchMinimumPower(setup, kRuns, options);
  ASSERT_TRUE(first.found) << first.message;
  EXPECT_EQ(first.scale, second.scale);
  ASSERT_EQ(first.steps.size(), second.steps.size());
  for (std::size_t k = 0; k < first.steps.size(); ++k) {
    EXPECT_EQ(first.steps[k].grid_index, second.steps[k].grid_index);
    EXPECT_EQ(first.steps[k].inside, second.steps[k].inside);
  }
}

// Too few levels to bracket: an outcome, not an exception, and it says why.
TEST(SearchMinimumPower, ReportsAnUnbracketedSearch) {
  MonteCarloSetup setup = SearchSetup();
  setup.gamma = 1e12;  // Θapp so small that no estimate of 200 samples lands in it
  MinPowerSearchOptions options;
  options.max_steps = 3;
  const MinPowerSearchResult result = SearchMinimumPower(setup, 5, options);
  EXPECT_FALSE(result.found);
  EXPECT_EQ(result.steps.size(), 3U);
  EXPECT_NE(result.message.find("experiment.max_steps"), std::string::npos) << result.message;
  EXPECT_GT(result.steps.back().scale, result.steps.front().scale);  // it went up
}

void ExpectField(const MonteCarloSetup& setup, int runs, const MinPowerSearchOptions& options,
                 const std::string& field) {
  try {
    SearchMinimumPower(setup, runs, options);
    ADD_FAILURE() << "expected an error naming " << field;
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), field) << error.what();
  }
}

TEST(SearchMinimumPower, BadArgumentsNameTheirField) {
  const MonteCarloSetup setup = SearchSetup();
  MinPowerSearchOptions options;
  options.probability = 1.0;
  ExpectField(setup, 10, options, "experiment.probability");
  options = {};
  options.relative_tolerance = 0.0;
  ExpectField(setup, 10, options, "experiment.relative_tolerance");
  options = {};
  options.max_steps = 1;
  ExpectField(setup, 10, options, "experiment.max_steps");
  ExpectField(setup, 0, {}, "experiment.runs");
  MonteCarloSetup no_set = setup;
  no_set.application_hessian.reset();
  ExpectField(no_set, 10, {}, "design.application");
}

// Newcombe (1998), Stat. Med. 17:857, Table I, method 3 (score interval without continuity
// correction), printed to 4 decimals: the tolerance is half their last digit.
TEST(WilsonInterval, MatchesNewcombesTable) {
  struct Case { int x, n; double low, high; };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
                        Case{0, 20, 0.0, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    const ShareInterval interval = WilsonInterval(c.x, c.n, 0.95);
    EXPECT_NEAR(interval.low, c.low, 5e-5) << c.x << "/" << c.n;
    EXPECT_NEAR(interval.high, c.high, 5e-5) << c.x << "/" << c.n;
  }
}

}  // namespace
}  // namespace foid
