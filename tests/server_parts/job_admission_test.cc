#include "server/job_admission.h"

#include <fstream>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"

namespace foid::server {
namespace {

using nlohmann::json;

json Example(const std::string& name) {
  std::ifstream file(std::string(FOID_EXAMPLES) + "/" + name);
  return json::parse(file);
}

TEST(JobAdmission, ExtractsWhatQueriesFilterOnAndSplitsExperiments) {
  const store::NewJob job =
      AdmitJob(Example("paper_experiment_alpha_0.9.json"), "request", "client", {25, 0});
  EXPECT_EQ(job.kind, JobKind::kExperiment);
  EXPECT_EQ(job.alpha, 0.9);
  EXPECT_EQ(job.objective, "A");
  EXPECT_EQ(job.power_bound_min, 1.0);
  EXPECT_EQ(job.power_bound_max, 1000.0);
  EXPECT_EQ(job.units.size(), 12u);  // 3 bounds × 100 runs / 25
  EXPECT_EQ(json::parse(job.units[5]), (json{{"bound_index", 1}, {"first_run", 25}, {"run_count", 25}}));
  EXPECT_EQ(json::parse(job.spec_json), Example("paper_experiment_alpha_0.9.json"));
}

// An exact-recursion experiment of 10^4 runs of 500 samples is 20 units of 500 runs per bound,
// unless the daemon was told its runs per unit.
TEST(JobAdmission, ExactExperimentsGetLargerUnitsUnlessTheRunsPerUnitAreGiven) {
  json spec = Example("paper_experiment_alpha_0.9.json");
  spec["simulation"]["method"] = "exact";
  spec["experiment"]["runs"] = 10000;
  spec["experiment"]["power_bounds"] = {170};
  const store::NewJob by_cost = AdmitJob(spec, "r", "c", {25, 0});
  ASSERT_EQ(by_cost.units.size(), 20u);
  EXPECT_EQ(json::parse(by_cost.units[1]),
            (json{{"bound_index", 0}, {"first_run", 500}, {"run_count", 500}}));
  EXPECT_EQ(AdmitJob(spec, "r", "c", {25, 0, /*exact_units_by_samples=*/false}).units.size(), 400u);
}

TEST(JobAdmission, OneUnitForOtherKindsAndTheDefaultTimeLimit) {
  const store::NewJob design = AdmitJob(Example("design_alpha_1.0.json"), "r", "c", {25, 60});
  EXPECT_EQ(design.units.size(), 1u);
  EXPECT_EQ(design.power_bound_min, 1.0);
  EXPECT_EQ(design.time_limit_s, 60.0);
  json simulate = Example("simulate_alpha_0.9.json");
  simulate["limits"] = {{"time_s", 5}};
  const store::NewJob simulated = AdmitJob(simulate, "r", "c", {25, 60});
  EXPECT_EQ(simulated.objective, "");
  EXPECT_FALSE(simulated.power_bound_min.has_value());
  EXPECT_EQ(simulated.time_limit_s, 5.0);
}

TEST(JobAdmission, RejectsAnInvalidSpecByField) {
  json spec = Example("design_alpha_1.0.json");
  spec["design"]["fir_length"] = 1;
  try {
    AdmitJob(spec, "r", "c", {});
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "design.fir_length");
  }
}

// A part is told from other jobs by its request id (list hides it), so the two must agree.
TEST(JobAdmission, APartComesWithItsOwnRequestIdAndNoOtherJobTakesOne) {
  json part = Example("paper_experiment_alpha_0.9.json");
  part["placement"]["part"] = {{"job", "0123456789abcdef"}, {"coordinator", "d1"}, {"index", 1},
                               {"units", {{{"bound_index", 0}, {"first_run", 0}, {"run_count", 25}}}}};
  EXPECT_EQ(AdmitJob(part, "part:d1:0123456789abcdef:1", "c", {25, 0}).units.size(), 1u);
  const auto refused_field = [](const json& spec, const std::string& request_id) {
    try {
      AdmitJob(spec, request_id, "c", {25, 0});
    } catch (const InvalidArgument& error) {
      return error.field() + ": " + error.rule();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused_field(part, "part:d1:0123456789abcdef:2"),
            "placement.part: a part must be submitted with the request id "
            "part:d1:0123456789abcdef:1 (got \"part:d1:0123456789abcdef:2\")");
  EXPECT_EQ(refused_field(Example("design_alpha_1.0.json"), "part:d1:0123456789abcdef:1"),
            "request_id: must not begin with \"part:\", which only the parts of spread "
            "experiments use (got \"part:d1:0123456789abcdef:1\")");
}

}  // namespace
}  // namespace foid::server
