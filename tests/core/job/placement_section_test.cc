#include <gtest/gtest.h>

#include "core/job/experiment_units.h"
#include "core/job/job_spec.h"
#include "tests/core/job/rejected_field.h"

namespace foid {
namespace {

using nlohmann::json;

json Experiment() {
  return {{"kind", "experiment"},
          {"plant", {{"alpha", 0.9}}},
          {"samples", 100},
          {"noise_variance", 0.1},
          {"design", {{"objective", "A"}, {"fir_length", 5}}},
          {"experiment", {{"runs", 10}, {"power_bounds", {1.0, 2.0}}}}};
}

json Part(json units) {
  return {{"job", "0123456789abcdef"}, {"coordinator", "a"}, {"index", 1}, {"units", units}};
}

json WithPart(json units) {
  json spec = Experiment();
  spec["placement"]["part"] = Part(std::move(units));
  return spec;
}

TEST(PlacementSection, SpreadIsABoolean) {
  json spec = Experiment();
  spec["placement"] = {{"spread", true}};
  EXPECT_TRUE(ParseJobSpec(spec).placement.spread);
  spec["placement"]["spread"] = 1;
  EXPECT_EQ(RejectedField(spec), "placement.spread");
  spec["placement"] = {{"spred", true}};
  EXPECT_EQ(RejectedField(spec), "placement.spred");
}

// A part is planned as the units it names, and its result is their outputs unmerged.
TEST(PlacementSection, APartIsTheUnitsItNames) {
  const JobSpec spec = ParseJobSpec(WithPart({{{"bound_index", 0}, {"first_run", 5}, {"run_count", 5}},
                                              {{"bound_index", 1}, {"first_run", 0}, {"run_count", 3}}}));
  const std::vector<JobUnit> units = PlanJobUnits(spec, 25);
  ASSERT_EQ(units.size(), 2u);
  EXPECT_EQ(units[0].first_run, 5);
  EXPECT_EQ(units[1].bound_index, 1);
  EXPECT_EQ(units[1].run_count, 3);
  const json result = MergePartUnits(spec, {json{{"a", 1}}, json{{"b", 2}}});
  EXPECT_EQ(result["part"]["index"], 1);
  EXPECT_EQ(result["units"][1]["b"], 2);
  EXPECT_EQ(result["status"], "done");
}

// Everything a hostile coordinator could send is bounded by the experiment's own plan.
TEST(PlacementSection, HostilePartsAreRefusedNamingTheField) {
  const json unit = {{"bound_index", 0}, {"first_run", 0}, {"run_count", 5}};
  EXPECT_EQ(RejectedField(WithPart(json::array())), "placement.part.units");
  EXPECT_EQ(RejectedField(WithPart({unit, unit})), "placement.part.units[1]");  // twice
  EXPECT_EQ(RejectedField(WithPart({{{"bound_index", 2}, {"first_run", 0}, {"run_count", 1}}})),
            "placement.part.units[0].bound_index");
  EXPECT_EQ(RejectedField(WithPart({{{"bound_index", 0}, {"first_run", 8}, {"run_count", 5}}})),
            "placement.part.units[0].run_count");
  EXPECT_EQ(RejectedField(WithPart({{{"bound_index", 0}, {"first_run", 0}, {"run_count", 0}}})),
            "placement.part.units[0].run_count");
  EXPECT_EQ(RejectedField(WithPart({{{"bound_index", -1}, {"first_run", 0}, {"run_count", 1}}})),
            "placement.part.units[0].bound_index");
  json extra = WithPart({unit});
  extra["placement"]["part"]["units"][0]["x"] = 1;
  EXPECT_EQ(RejectedField(extra), "placement.part.units[0]");
  json both = WithPart({unit});
  both["placement"]["spread"] = true;
  EXPECT_EQ(RejectedField(both), "placement.part");
  json long_id = WithPart({unit});
  long_id["placement"]["part"]["job"] = std::string(200, 'a');
  EXPECT_EQ(RejectedField(long_id), "placement.part.job");
  json simulate = {{"kind", "simulate"}, {"plant", {{"alpha", 0.9}}}, {"placement", {{"part", Part({unit})}}}};
  EXPECT_EQ(RejectedField(simulate), "placement.part");
}

}  // namespace
}  // namespace foid
