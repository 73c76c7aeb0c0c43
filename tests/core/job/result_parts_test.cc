// result_parts: a model as the result reports it reads back into core's types unchanged, so a
// reader draws the job's own model.

#include "core/job/result_parts.h"

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "core/job/job_result.h"
#include "core/job/job_runner.h"
#include "core/job/job_spec.h"
#include "core/job/json_archive.h"

namespace foid {
namespace {

using nlohmann::json;

JobSpec PaperModelSpec() {
  std::ifstream file(std::string(FOID_EXAMPLES) + "/paper_model_alpha_1.1.json");
  return ParseModelSpec(json::parse(file));
}

// Through the JSON too, as a client reads a stored result: doubles print with 17 digits, so
// the round trip is exact.
result::Model ThroughJson(const result::Model& model) {
  const json text = json::parse(WriteJsonValue(model).dump());
  result::Model back;
  ReadJsonValue(text, "model", back);
  return back;
}

TEST(PlantModelOf, ReadsBackTheModelThatModelResultReported) {
  const JobSpec spec = PaperModelSpec();
  const PlantModel built = BuildPlantModel(spec.plant, spec.model_ora, spec.sampling_period_s);
  for (const result::Model& reported :
       {ModelResult(built, {0, 1}), ThroughJson(ModelResult(built, {0, 1}))}) {
    const PlantModel read = PlantModelOf(reported);
    EXPECT_EQ(read.continuous.state_space.a, built.continuous.state_space.a);
    EXPECT_EQ(read.continuous.state_space.b, built.continuous.state_space.b);
    EXPECT_EQ(read.continuous.state_space.c, built.continuous.state_space.c);
    EXPECT_EQ(read.continuous.state_space.d, built.continuous.state_space.d);
    EXPECT_FALSE(read.continuous.state_space.is_discrete());
    EXPECT_EQ(read.continuous.numerator, built.continuous.numerator);
    EXPECT_EQ(read.continuous.denominator, built.continuous.denominator);
    EXPECT_EQ(read.discrete.a, built.discrete.a);
    EXPECT_EQ(read.discrete.b, built.discrete.b);
    EXPECT_EQ(read.discrete.c, built.discrete.c);
    EXPECT_EQ(read.discrete.sampling_period_s, spec.sampling_period_s);
    EXPECT_EQ(read.oe.b, built.oe.b);
    EXPECT_EQ(read.oe.f, built.oe.f);
    EXPECT_EQ(read.oe.delay, built.oe.delay);
    EXPECT_EQ(read.oe.sampling_period_s, built.oe.sampling_period_s);
    // The same frequency response, to the last bit, at a frequency inside the ORA band.
    EXPECT_EQ(read.continuous.state_space.FrequencyResponse(3.0),
              built.continuous.state_space.FrequencyResponse(3.0));
  }
}

TEST(PlantModelOf, RefusesAModelWithoutARealizationOrOfTheWrongShape) {
  const JobSpec spec = PaperModelSpec();
  const PlantModel built = BuildPlantModel(spec.plant, spec.model_ora, spec.sampling_period_s);
  result::Model structure_only = ModelResult(built, {0, 1});
  structure_only.realization.reset();
  try {
    PlantModelOf(structure_only);
    FAIL() << "a model without a realization was read";
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "result.model.continuous");
  }
  result::Model ragged = ModelResult(built, {0, 1});
  ragged.realization->state_space.c = Eigen::MatrixXd::Ones(2, ragged.realization->state_space.a.cols());
  try {
    PlantModelOf(ragged);
    FAIL() << "a state space whose c has two rows was read";
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "result.model.state_space.c");
  }
}

}  // namespace
}  // namespace foid
