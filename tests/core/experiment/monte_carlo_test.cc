#include "core/experiment/monte_carlo.h"

#include <gtest/gtest.h>

#include "core/model/continuous_model.h"
#include "core/model/zero_order_hold.h"

namespace foid {
namespace {

// The paper's α = 0.9 setup (one ORA pair, Ts = 0.05 s, b free) under a coloured spectrum,
// short records so that the test is quick.
MonteCarloSetup PaperSetup() {
  MonteCarloSetup setup;
  setup.plant =
      ApproximateFractionalPlant(FractionalInertialPlant(1.0, 1.0, 0.9), {}).state_space;
  setup.model = OeModelFromStateSpace(DiscretizeZeroOrderHold(setup.plant, 0.05));
  setup.free = {0, 1};
  setup.spectrum = {2.0, 0.8, 0.3};
  setup.samples = 200;
  setup.simulation.method = SimulationMethod::kExactRecursion;
  setup.seed = 11;
  return setup;
}

// A block of runs shares the spectral factor; every run is still the run of its index alone.
TEST(RunMonteCarloTrials, EqualsEachRunAlone) {
  const MonteCarloSetup setup = PaperSetup();
  const std::vector<MonteCarloRun> block = RunMonteCarloTrials(setup, 3, 4);
  ASSERT_EQ(block.size(), 4U);
  for (int k = 0; k < 4; ++k) {
    const MonteCarloRun alone = RunMonteCarloTrial(setup, 3 + k);
    EXPECT_EQ(block[k].index, 3 + k);
    EXPECT_EQ(block[k].theta, alone.theta) << k;
    EXPECT_EQ(block[k].sample_power, alone.sample_power) << k;
    EXPECT_EQ(block[k].max_instantaneous_power, alone.max_instantaneous_power) << k;
    EXPECT_EQ(block[k].status, alone.status) << k;
  }
  EXPECT_NE(block[0].theta, block[1].theta);  // the runs differ from one another
  EXPECT_TRUE(RunMonteCarloTrials(setup, 0, 0).empty());
}

}  // namespace
}  // namespace foid
