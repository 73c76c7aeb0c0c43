#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "core/job/experiment_input_cache.h"
#include "core/job/experiment_units.h"
#include "core/job/job_runner.h"

namespace foid {
namespace {

using nlohmann::json;

json Experiment(const json& bounds, int runs) {
  return {{"kind", "experiment"},
          {"plant", {{"alpha", 0.9}}},
          {"samples", 300},
          {"noise_variance", 0.1},
          {"model", {{"free", "numerator"}}},
          {"design", {{"objective", "A"}, {"fir_length", 10},
                      {"application", {{"gamma", 100}, {"mode", "check"}}}}},
          {"simulation", {{"method", "exact"}}},
          {"experiment", {{"runs", runs}, {"seed", 7}, {"power_bounds", bounds}}}};
}

// Everything but the solver's own wall-clock time, which differs between any two solves.
json WithoutSolverSeconds(json result) {
  for (json& row : result["result"]["monte_carlo"]["table"]) {
    json& solver = row["design"]["solver"];
    solver.erase("seconds");
    for (json& attempt : solver["attempts"]) attempt.erase("seconds");  // one per solve
  }
  return result;
}

TEST(JobUnits, NonExperimentsAreOneWholeJobUnit) {
  json spec = Experiment({1.0}, 3);
  spec["kind"] = "design";
  spec.erase("experiment");
  spec.erase("simulation");
  const std::vector<JobUnit> units = PlanJobUnits(ParseJobSpec(spec), 2);
  ASSERT_EQ(units.size(), 1u);
  EXPECT_EQ(units[0].run_count, 0);
}

// Exact-recursion runs are cheap, so their units hold ≥ 250 000 simulated samples; CVODE runs
// and other kinds keep the daemon's number.
TEST(JobUnits, ExactRunsGetUnitsOfAtLeastAQuarterMillionSamples) {
  json exact = Experiment({1.0}, 10000);
  exact["samples"] = 500;
  EXPECT_EQ(RunsPerUnitByCost(ParseJobSpec(exact), 25), 500);
  exact["samples"] = 100000;  // 3 runs make the samples: the daemon's 25 stand
  EXPECT_EQ(RunsPerUnitByCost(ParseJobSpec(exact), 25), 25);
  exact["samples"] = 500;
  exact["experiment"]["runs"] = 300;  // never more than the experiment has
  EXPECT_EQ(RunsPerUnitByCost(ParseJobSpec(exact), 25), 300);
  json cvode = Experiment({1.0}, 10000);
  cvode["simulation"]["method"] = "cvode";
  EXPECT_EQ(RunsPerUnitByCost(ParseJobSpec(cvode), 25), 25);
  json design = Experiment({1.0}, 3);
  design["kind"] = "design";
  design.erase("experiment");
  design.erase("simulation");
  EXPECT_EQ(RunsPerUnitByCost(ParseJobSpec(design), 25), 25);
}

TEST(JobUnits, PlanCoversEveryRunOfEveryBoundOnce) {
  const std::vector<JobUnit> units = PlanJobUnits(ParseJobSpec(Experiment({1.0, 10.0}, 7)), 3);
  ASSERT_EQ(units.size(), 6u);  // per bound: runs 0-2, 3-5, 6
  EXPECT_EQ(units[2].first_run, 6);
  EXPECT_EQ(units[2].run_count, 1);
  EXPECT_EQ(units[3].bound_index, 1);
  EXPECT_EQ(JobUnitFromJson(ToJson(units[4])).first_run, 3);
}

// The split and the order in which units finish must not change a single number.
TEST(JobUnits, MergedUnitsEqualTheWholeJobInAnyOrder) {
  const JobSpec spec = ParseJobSpec(Experiment({1.0, 170.0}, 5));
  const json whole = RunJobJson(spec);
  std::vector<json> outputs;
  for (const JobUnit& unit : PlanJobUnits(spec, 2)) {
    outputs.push_back(json::parse(RunJobUnit(spec, JobUnitFromJson(ToJson(unit))).dump()));
  }
  std::shuffle(outputs.begin(), outputs.end(), std::mt19937(3));
  EXPECT_EQ(WithoutSolverSeconds(ToJson(MergeJobUnits(spec, outputs))), WithoutSolverSeconds(whole));
}

// The design and the realized input of a bound are carried once, by its first unit, and the
// input is the one a design job at that bound realizes.
TEST(JobUnits, OnlyABoundsFirstUnitCarriesItsDesignAndSignal) {
  const JobSpec spec = ParseJobSpec(Experiment({1.0}, 4));
  for (const JobUnit& unit : PlanJobUnits(spec, 2)) {
    const json output = RunJobUnit(spec, unit);
    EXPECT_EQ(output["row"].contains("signal"), unit.first_run == 0) << unit.first_run;
    EXPECT_EQ(output["row"].contains("design"), unit.first_run == 0) << unit.first_run;
    EXPECT_EQ(output["runs"].size(), 2u);
  }
  json design = Experiment({1.0}, 4);
  design["kind"] = "design";
  design["design"]["power_bound"] = 1.0;
  design.erase("experiment");
  design.erase("simulation");
  const json designed = RunJobJson(ParseJobSpec(design));
  const json merged = RunJobJson(spec);
  const json& row = merged["result"]["monte_carlo"]["table"][0];
  ASSERT_TRUE(row.contains("signal"));
  EXPECT_EQ(row["signal"]["u"], designed["result"]["signal"]["u"]);
  EXPECT_EQ(row["signal"]["u"].size(), 300u);
}

// A unit's output less the solver's wall-clock time (only a bound's first unit has a design).
json UnitWithoutSolverSeconds(json output) {
  if (!output["row"].contains("design")) return output;
  json& solver = output["row"]["design"]["solver"];
  solver.erase("seconds");
  for (json& attempt : solver["attempts"]) attempt.erase("seconds");
  return output;
}

// The units of a job through one input cache give the outputs they give alone, with one
// design per power bound.
TEST(JobUnits, UnitsThroughAnInputCacheEqualUnitsAlone) {
  const json document = Experiment({1.0, 170.0}, 6);
  const JobSpec spec = ParseJobSpec(document);
  const std::string key = document.dump();
  ExperimentInputCache cache;
  const std::vector<JobUnit> units = PlanJobUnits(spec, 2);
  ASSERT_EQ(units.size(), 6u);
  for (const JobUnit& unit : units) {
    EXPECT_EQ(UnitWithoutSolverSeconds(RunJobUnit(spec, unit, cache, key)),
              UnitWithoutSolverSeconds(RunJobUnit(spec, unit)))
        << unit.bound_index << " " << unit.first_run;
  }
  EXPECT_EQ(cache.misses(), 2u);
  EXPECT_EQ(cache.hits(), 4u);
  // A unit outside the spec is refused before the cache is asked.
  EXPECT_THROW(RunJobUnit(spec, JobUnit{2, 0, 2}, cache, key), InvalidArgument);
  EXPECT_EQ(cache.misses() + cache.hits(), 6u);
}

TEST(JobUnits, MergeRefusesAMissingUnit) {
  const JobSpec spec = ParseJobSpec(Experiment({1.0}, 4));
  std::vector<json> outputs;
  for (const JobUnit& unit : PlanJobUnits(spec, 2)) outputs.push_back(RunJobUnit(spec, unit));
  EXPECT_THROW(MergeJobUnits(spec, {outputs[0]}), InvalidArgument);  // runs 2-3 missing
  try {
    MergeJobUnits(spec, {outputs[1]});  // the first unit, which carries the design, missing
    ADD_FAILURE() << "merged without the bound's first unit";
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "units");
    EXPECT_NE(error.rule().find("first unit"), std::string::npos) << error.rule();
  }
}

TEST(JobUnits, RejectsAUnitOutsideTheExperiment) {
  const JobSpec spec = ParseJobSpec(Experiment({1.0}, 4));
  EXPECT_THROW(RunJobUnit(spec, JobUnit{1, 0, 2}), InvalidArgument);
  EXPECT_THROW(RunJobUnit(spec, JobUnit{0, 3, 2}), InvalidArgument);
  EXPECT_THROW(JobUnitFromJson(json{{"bound_index", -1}, {"first_run", 0}, {"run_count", 1}}),
               InvalidArgument);
}

}  // namespace
}  // namespace foid
