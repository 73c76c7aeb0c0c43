#include "core/job/job_work_bounds.h"

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "tests/core/job/rejected_field.h"
#include "core/model/continuous_model.h"

namespace foid {
namespace {

using nlohmann::json;

json ExperimentSpec() {
  return json::parse(R"({
    "kind": "experiment",
    "plant": {"gain": 1.0, "time_constant": 1.0, "alpha": 0.9},
    "model_ora": {"band": [0.1, 100.0], "pairs": 1},
    "sampling_time": 0.05, "samples": 500, "noise_variance": 0.1,
    "design": {"objective": "A", "fir_length": 20},
    "experiment": {"runs": 100, "seed": 1, "power_bounds": [1, 170, 1000]}
  })");
}

// The bound must hold for the realization itself: compare with the states it really has.
TEST(ModelStatesBound, IsAtLeastTheStatesOfTheRealization) {
  const std::vector<FractionalTransferFunction> plants = {
      FractionalInertialPlant(1.0, 1.0, 0.9),
      FractionalInertialPlant(2.0, 0.5, 1.7),
      ValidatedPlant({{{1.0, 0.0}}, {{1.0, 2.3}, {3.0, 1.6}, {0.5, 0.4}, {1.0, 0.0}}}),
      ValidatedPlant({{{1.0, 0.5}, {2.0, 0.0}}, {{1.0, 3.5}, {1.0, 1.5}, {1.0, 0.0}}}),
      ValidatedPlant({{{1.0, 0.0}}, {{1.0, 6.0}, {2.0, 3.0}, {1.0, 0.0}}}),
  };
  for (const FractionalTransferFunction& plant : plants) {
    for (int pairs : {1, 3, 8}) {
      OraOptions options;
      options.pairs = pairs;
      const int states = ApproximateFractionalPlant(plant, options).state_space.states();
      EXPECT_GE(ModelStatesBound(plant, pairs), states) << "pairs " << pairs;
    }
  }
  // k/(T s^0.9 + 1): one integrator's worth of order, one fractional part.
  EXPECT_EQ(ModelStatesBound(FractionalInertialPlant(1.0, 1.0, 0.9), 5), 1 + 2 * 5);
}

TEST(RequireBoundedWork, TheExamplesSizeIsAdmitted) { EXPECT_EQ(RejectedField(ExperimentSpec()), ""); }

TEST(RequireBoundedWork, RunsTimesPowerBoundsIsBounded) {
  json spec = ExperimentSpec();
  spec["experiment"]["runs"] = 33'333;  // × 3 bounds = 99 999
  EXPECT_EQ(RejectedField(spec), "");
  spec["experiment"]["runs"] = 33'334;
  EXPECT_EQ(RejectedField(spec), "experiment.runs");
}

TEST(RequireBoundedWork, SimulatedSamplesAreBounded) {
  json spec = ExperimentSpec();
  spec["experiment"]["runs"] = 1000;
  spec["samples"] = 333'333;  // 3000 × 333 333 < 10^9
  EXPECT_EQ(RejectedField(spec), "");
  spec["samples"] = 333'334;
  EXPECT_EQ(RejectedField(spec), "samples");
}

TEST(RequireBoundedWork, ModelStatesAreBounded) {
  json spec = ExperimentSpec();
  spec["model_ora"]["pairs"] = 50;  // 1 + 100 states
  EXPECT_EQ(RejectedField(spec), "");
  spec["plant"] = json::parse(R"({"num": [[1, 0]], "den": [[1, 2.5], [1, 1.25], [1, 0]]})");
  EXPECT_EQ(RejectedField(spec), "model_ora.pairs");  // 3 + 2·50·2 = 203
  spec["model_ora"]["pairs"] = 1;
  spec["plant_ora"] = {{"pairs", 50}};
  EXPECT_EQ(RejectedField(spec), "plant_ora.pairs");
}

}  // namespace
}  // namespace foid
