#include "core/job/advise_jobs.h"

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "core/job/job_runner.h"
#include "core/job/job_spec.h"
#include "tests/core/job/rejected_field.h"

namespace foid {
namespace {

using nlohmann::json;

json Example(const std::string& name) {
  std::ifstream file(std::string(FOID_EXAMPLES) + "/" + name);
  return json::parse(file);
}

// The paper's α = 0.9 setup with a white input and few candidates: quick.
json WhiteAdviseSpec() {
  return json::parse(R"({
    "kind": "advise", "plant": {"alpha": 0.9}, "model_ora": {"band": [0.1, 100], "pairs": 1},
    "sampling_time": 0.05, "samples": 500, "noise_variance": 0.1, "model": {"free": "numerator"},
    "advise": {"max_pairs": 3, "input_power": 1.0}})");
}

TEST(AdviseJobs, ParsesTheAdviseSection) {
  const JobSpec spec = ParseJobSpec(WhiteAdviseSpec());
  EXPECT_EQ(spec.kind, JobKind::kAdvise);
  EXPECT_EQ(spec.advise.max_pairs, 3);
  EXPECT_FALSE(spec.advise.has_design);
  EXPECT_TRUE(ParseJobSpec(Example("advise_alpha_0.9.json")).advise.has_design);
}

TEST(AdviseJobs, BadSpecsNameTheField) {
  auto with = [](const std::string& key, const json& value) {
    json spec = WhiteAdviseSpec();
    spec[key] = value;
    return spec;
  };
  EXPECT_EQ(RejectedField(with("advise", {{"max_pairs", 21}})), "advise.max_pairs");
  EXPECT_EQ(RejectedField(with("advise", {{"input_power", -1.0}})), "advise.input_power");
  EXPECT_EQ(RejectedField(with("advise", {{"pairs", 3}})), "advise.pairs");
  EXPECT_EQ(RejectedField(with("noise_variance", 0.0)), "noise_variance");
  EXPECT_EQ(RejectedField(with("plant_ora", {{"pairs", 30}})), "plant_ora");  // band too narrow
  EXPECT_EQ(RejectedField(with("identification", json::object())), "identification");
  EXPECT_EQ(RejectedField(with("data", {{"u", {1.0}}, {"y", {1.0}}})), "input");
  json designed = Example("advise_alpha_0.9.json");
  designed["advise"]["input_power"] = 2.0;
  EXPECT_EQ(RejectedField(designed), "advise.input_power");
  json design = Example("design_alpha_1.0.json");
  design["advise"] = json::object();
  EXPECT_EQ(RejectedField(design), "advise");
  // Two fractional orders: a 50-pair reference would exceed 200 states.
  json many = WhiteAdviseSpec();
  many["plant"] = {{"num", {{1.0, 0.0}}}, {"den", {{1.0, 2.5}, {1.0, 1.3}, {1.0, 0.7}, {1.0, 0.0}}}};
  EXPECT_EQ(RejectedField(many), "plant");
}

TEST(AdviseJobs, TheJobReportsEveryCandidateAndTheChoice) {
  const json out = RunJobJson(ParseJobSpec(WhiteAdviseSpec()));
  ASSERT_EQ(out["status"], "done") << out["error"];
  const json& advice = out["result"]["advice"];
  EXPECT_EQ(advice["candidates"].size(), 12u);  // 4 bands × 3 pairs
  EXPECT_EQ(advice["input"]["source"], "white");
  EXPECT_EQ(advice["reference"]["source"], "default");
  EXPECT_EQ(advice["model_ora"]["pairs"], 1);
  EXPECT_FALSE(advice["model_ora"]["meets"].get<bool>());
  ASSERT_FALSE(advice["chosen"].is_null());
  EXPECT_EQ(advice["choice"], advice["candidates"][advice["chosen"].get<std::size_t>()]);
  EXPECT_TRUE(advice["choice"]["meets"].get<bool>());
  EXPECT_TRUE(out["result"]["design"].is_null());
}

// `foid advise` on the paper's experiment spec designs at its largest power bound, 1000: the
// same job as examples/advise_alpha_0.9.json, which gives that bound itself.
TEST(AdviseJobs, AnExperimentSpecIsAdvisedAtItsLargestPowerBound) {
  const JobSpec spec = AsAdviseSpec(ParseJobSpec(Example("paper_experiment_alpha_0.9.json")));
  EXPECT_EQ(spec.kind, JobKind::kAdvise);
  EXPECT_TRUE(spec.advise.has_design);
  ASSERT_TRUE(spec.design.power_bound.has_value());
  EXPECT_EQ(*spec.design.power_bound, 1000.0);
  const json out = RunJobJson(spec);
  ASSERT_EQ(out["status"], "done") << out["error"];
  const json example = RunJobJson(ParseJobSpec(Example("advise_alpha_0.9.json")));
  EXPECT_EQ(out["result"]["advice"], example["result"]["advice"]);
  const json& advice = out["result"]["advice"];
  EXPECT_EQ(advice["input"]["source"], "design");
  EXPECT_NEAR(advice["input"]["power"].get<double>(), 1000.0, 1e-6);
  ASSERT_FALSE(advice["warnings"].empty());
  EXPECT_TRUE(advice["choice"]["meets"].get<bool>());
}

TEST(AdviseJobs, AnIdentifySpecHasNoNoiseVarianceToCompareWith) {
  json identify = Example("identify_alpha_0.9.json");
  identify["data"] = {{"u", {1.0, 0.0, -1.0}}, {"y", {0.0, 0.1, 0.0}}};
  identify.erase("samples");
  const JobSpec spec = AsAdviseSpec(ParseJobSpec(identify));
  try {
    RunJobJson(spec);
    ADD_FAILURE() << "an identify spec was advised";
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "noise_variance");
  }
}

}  // namespace
}  // namespace foid
