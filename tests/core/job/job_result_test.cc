#include "core/job/job_result.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "core/job/job_runner.h"
#include "core/job/job_spec.h"

namespace foid {
namespace {

using nlohmann::json;

json ReadExample(const std::string& name) {
  std::ifstream file(std::string(FOID_EXAMPLES) + "/" + name);
  return json::parse(file);
}

// An in-process result as `foid run --json` prints it (job null, timing of this process).
json RunEnvelope(const json& spec) {
  json out = RunJobJson(ParseJobSpec(spec));
  out["job"] = nullptr;
  out["timing"] = {{"seconds", 0.25}};
  return out;
}

// The samples a simulate example produces, as an identify spec's data.
json SimulatedData(const std::string& simulate_example) {
  const json simulated = RunJobJson(ParseJobSpec(ReadExample(simulate_example)));
  return {{"u", simulated["result"]["simulation"]["u"]}, {"y", simulated["result"]["simulation"]["y"]}};
}

// An example spec made quick enough for a test: at most `runs` Monte-Carlo runs. The result
// has the same fields as the full run's.
json QuickSpec(json spec, int runs) {
  if (spec.contains("experiment") && spec["experiment"].value("runs", 0) > runs)
    spec["experiment"]["runs"] = runs;
  return spec;
}

void ExpectRoundTrip(const json& document, const std::string& what) {
  SCOPED_TRACE(what);
  JobResult typed;
  ASSERT_NO_THROW(typed = JobResultFromJson(document)) << [&] {
    try {
      JobResultFromJson(document);
    } catch (const InvalidArgument& error) {
      return error.field() + ": " + error.rule();
    }
    return std::string();
  }();
  const json again = ToJson(typed);
  EXPECT_EQ(again, document) << json::diff(document, again).dump(1).substr(0, 4000);
}

TEST(JobResult, EveryExampleRoundTrips) {
  const json identify_data = SimulatedData("simulate_alpha_0.9.json");
  const json high_fidelity_data = SimulatedData("simulate_alpha_0.9_high_fidelity.json");
  int examples = 0;
  for (const auto& entry : std::filesystem::directory_iterator(FOID_EXAMPLES)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".json") continue;
    json spec = QuickSpec(ReadExample(name), name.find("min_power") != std::string::npos ? 40 : 4);
    if (spec["kind"] == "identify") {
      spec["data"] = name.find("order") != std::string::npos ? high_fidelity_data : identify_data;
    }
    ExpectRoundTrip(RunEnvelope(spec), name);
    ++examples;
  }
  EXPECT_GE(examples, 20);
}

TEST(JobResult, KindsAndOutcomesAreTyped) {
  const JobResult design = JobResultFromJson(RunEnvelope(ReadExample("design_alpha_1.0.json")));
  EXPECT_EQ(design.kind, JobKind::kDesign);
  EXPECT_TRUE(design.Done());
  ASSERT_TRUE(design.result);
  const DesignJobResult& result = std::get<DesignJobResult>(*design.result);
  EXPECT_TRUE(result.design.Solved());
  EXPECT_EQ(result.design.solver.status, SdpStatus::kOptimal);
  EXPECT_EQ(result.design.objective.name, DesignObjective::kAOptimal);  // "objective": "A"
  ASSERT_TRUE(result.design.signal);
  ASSERT_TRUE(result.design.signal->u);
  EXPECT_EQ(result.design.signal->u->size(), static_cast<std::size_t>(result.setup.samples));
}

// The parts that only some specs produce: a failed design, a failed row, a periodic
// simulation input, a refined ORA, binary and multisine signals.
TEST(JobResult, FailuresAndVariantsRoundTrip) {
  json failed_design = ReadExample("design_alpha_1.0.json");
  failed_design["design"]["objective"] = "min-power";
  failed_design["design"]["power_bound"] = 1e-6;
  const json failed = RunEnvelope(failed_design);
  EXPECT_EQ(failed["status"], "failed");
  ExpectRoundTrip(failed, "a design below the least-costly power");

  json rows = QuickSpec(ReadExample("paper_experiment_alpha_1.0.json"), 3);
  rows["experiment"]["power_bounds"] = {1e-6, 1.0};
  rows["design"]["signal"] = {{"type", "binary"}, {"amplitude_bound", 3.0}};
  ExpectRoundTrip(RunEnvelope(rows), "an experiment with a failed row and a binary signal");

  json periodic = ReadExample("simulate_alpha_0.9.json");
  periodic["input"] = {{"type", "multisine"}, {"power", 1.0}, {"period", 100}};
  periodic["model_ora"] = {{"band", {0.1, 100.0}}, {"pairs", 2}, {"method", "refined"}};
  const json simulated = RunEnvelope(periodic);
  EXPECT_TRUE(simulated["result"].contains("input_signal"));
  ExpectRoundTrip(simulated, "a multisine input and a refined ORA");
}

TEST(JobResult, ADaemonsEnvelopesRoundTrip) {
  // What foidd stores for a job that failed before it ran, and the timing it adds to a merge.
  ExpectRoundTrip({{"job", "3f1c"},
                   {"kind", "experiment"},
                   {"status", "failed"},
                   {"error", {{"field", "worker"}, {"rule", "the worker died 3 times"}}},
                   {"timing", nullptr},
                   {"result", nullptr}},
                  "failed before it ran");
  ExpectRoundTrip({{"job", "3f1c"},
                   {"kind", "design"},
                   {"status", "cancelled"},
                   {"error", nullptr},
                   {"timing", nullptr},
                   {"result", nullptr}},
                  "cancelled");
  json merged = RunEnvelope(ReadExample("design_alpha_1.0.json"));
  merged["job"] = "3f1c";
  merged["timing"] = {{"seconds", 1.5}, {"queued_seconds", 0.01}, {"units", 1}};
  ExpectRoundTrip(merged, "a merged design");
}

TEST(JobResult, ReadingIsStrict) {
  json document = RunEnvelope(ReadExample("design_alpha_1.0.json"));
  auto rejected = [](const json& bad) -> std::string {
    try {
      JobResultFromJson(bad);
    } catch (const InvalidArgument& error) {
      return error.field() + ": " + error.rule();
    }
    return "accepted";
  };
  json unknown = document;
  unknown["result"]["spectrum"]["powr"] = 1.0;
  EXPECT_EQ(rejected(unknown).rfind("result.spectrum.powr: is not a known field here", 0), 0u)
      << rejected(unknown);
  json wrong_type = document;
  wrong_type["result"]["spectrum"]["c"][2] = "x";
  EXPECT_EQ(rejected(wrong_type), "result.spectrum.c[2]: must be a number (got string)");
  json bad_status = document;
  bad_status["status"] = "finished";
  EXPECT_EQ(rejected(bad_status), "status: must be one of done, failed, cancelled, not 'finished'");
  json missing = document;
  missing["result"]["solver"].erase("attempts");
  EXPECT_EQ(rejected(missing), "result.solver.attempts: is required");
  json ragged = document;
  ragged["result"]["fim"][1].erase(0);
  EXPECT_EQ(rejected(ragged).rfind("result.fim[1]: must have", 0), 0u) << rejected(ragged);
}

}  // namespace
}  // namespace foid
