// `foid export` through the real binary, read back by readers foid does not share:
// tests/client/export_check.py loads the .mat with scipy.io.loadmat, the models JSON with
// Python's json and scipy.signal, the CSV tables with Python's csv, and compares them with
// the result document and with foid's own frequency responses computed here from the spec.
#include <complex>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/job/job_runner.h"
#include "core/job/job_spec.h"
#include "tests/support/required_tool.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_directory.h"

namespace {

using nlohmann::json;
using foid::test_support::CommandOutcome;
using foid::test_support::RunCommand;

json ReadJson(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return json::parse(text.str());
}

CommandOutcome RunFoid(const std::string& arguments) {
  return RunCommand(std::string(FOID_CLI) + " " + arguments + " 2>&1");
}

bool PythonHasScipy() {
  return RunCommand(std::string(FOID_PYTHON3) + " -c 'import numpy, scipy.io, scipy.signal' 2>&1")
             .exit_code == 0;
}

// FOID_PYTHON3 is Debian's /usr/bin/python3 where there is one (tests/CMakeLists.txt), not the
// first python3 on PATH, which may be a pyenv or venv one without scipy.
void SkipOrFailWithoutScipy() {
  foid::test_support::SkipOrFailWithoutTool(FOID_PYTHON3,
                                            "lacks numpy or scipy (Debian: python3-scipy)");
}

// G(jω) of the ORA model and G(e^{jωTs}) of the OE model, from the spec through core/ (not
// through the result or the export), at frequencies across the ORA band up to near Nyquist.
json ExpectedResponses(const json& spec_document) {
  const foid::JobSpec spec = foid::ParseModelSpec(spec_document);
  const foid::PlantModel model =
      foid::BuildPlantModel(spec.plant, spec.model_ora, spec.sampling_period_s);
  json expected = {{"omega_rad_s", json::array()}, {"continuous", json::array()}, {"discrete", json::array()}};
  for (double omega : {0.05, 0.3, 1.0, 3.0, 10.0, 40.0}) {
    const std::complex<double> continuous = model.continuous.state_space.FrequencyResponse(omega);
    const std::complex<double> discrete = model.oe.FrequencyResponse(omega);
    expected["omega_rad_s"].push_back(omega);
    expected["continuous"].push_back({continuous.real(), continuous.imag()});
    expected["discrete"].push_back({discrete.real(), discrete.imag()});
  }
  return expected;
}

// Runs the spec in-process with `foid run --json`, exports the result in all three formats and
// has the Python reader check them.
void ExportAndCheck(const std::string& name, const json& spec, const std::string& run_arguments = "") {
  const foid::test_support::TempDirectory folder("foid-export-test");
  const std::string spec_path = folder.File(name + ".json");
  std::ofstream(spec_path) << spec.dump();
  const std::string result_path = folder.File(name + "-result.json");
  const CommandOutcome run =
      RunCommand(std::string(FOID_CLI) + " run --json " + spec_path + run_arguments + " > " + result_path);
  ASSERT_EQ(run.exit_code, 0) << name;
  for (const std::string format : {"mat", "json", "csv"}) {
    const std::string out = folder.File(format == "csv" ? "tables" : "export." + format);
    const CommandOutcome exported =
        RunFoid("export " + result_path + " --format " + format + " --out " + out + " --json");
    ASSERT_EQ(exported.exit_code, 0) << name << " " << format << ": " << exported.output;
    EXPECT_EQ(json::parse(exported.output)["format"], format);
  }
  const std::string expected_path = folder.File("expected.json");
  std::ofstream(expected_path) << ExpectedResponses(spec).dump();
  const CommandOutcome check = RunCommand(
      std::string(FOID_PYTHON3) + " " + FOID_EXPORT_CHECK + " " + result_path + " " + expected_path +
      " " + folder.File("export.mat") + " " + folder.File("export.json") + " " +
      folder.File("tables") + " 2>&1");
  EXPECT_EQ(check.exit_code, 0) << name << ": " << check.output;
  EXPECT_NE(check.output.find("export_check: ok"), std::string::npos) << check.output;
}

class PapersCase : public testing::TestWithParam<std::string> {};

// The paper's three experiments (α = 0.9, 1.0, 1.1) with 3 Monte-Carlo runs per power bound
// instead of 100: every exported table and model is the same shape, and 3 runs keep it quick.
TEST_P(PapersCase, ExportRoundTripsThroughScipy) {
  if (!PythonHasScipy()) return SkipOrFailWithoutScipy();
  json spec = ReadJson(std::string(FOID_EXAMPLES) + "/paper_experiment_alpha_" + GetParam() + ".json");
  spec["experiment"]["runs"] = 3;
  ExportAndCheck("alpha_" + GetParam(), spec);
}

INSTANTIATE_TEST_SUITE_P(Export, PapersCase, testing::Values("0.9", "1.0", "1.1"),
                         [](const testing::TestParamInfo<std::string>& info) {
                           std::string name = "alpha_" + info.param;
                           name[name.find('.')] = '_';
                           return name;
                         });

// A simulate job exports its simulated u and y; a design job its realized input and spectrum.
TEST(Export, SimulateAndDesignJobsRoundTrip) {
  if (!PythonHasScipy()) return SkipOrFailWithoutScipy();
  ExportAndCheck("simulate", ReadJson(std::string(FOID_EXAMPLES) + "/simulate_alpha_0.9.json"));
  ExportAndCheck("design", ReadJson(std::string(FOID_EXAMPLES) + "/design_alpha_1.0.json"));
}

// An identify job's result has no u or y: it exports its models and its estimate θ̂ with
// the standard deviations, covariance, loss and fit (export_check.py compares each with
// result.estimate), and the fractional fit of k, T, α when the job made one.
TEST(Export, IdentifyJobExportsItsEstimate) {
  if (!PythonHasScipy()) return SkipOrFailWithoutScipy();
  const foid::test_support::TempDirectory folder("foid-export-test");
  const std::string data = folder.File("data.csv");
  ASSERT_EQ(RunFoid("run " + std::string(FOID_EXAMPLES) + "/simulate_alpha_0.9.json --data-out " + data).exit_code, 0);
  json spec = ReadJson(std::string(FOID_EXAMPLES) + "/identify_alpha_0.9.json");
  ExportAndCheck("identify", spec, " --data " + data);
  spec["identification"] = {{"estimate", {"gain", "time_constant", "alpha"}}};
  ExportAndCheck("identify_fractional", spec, " --data " + data);
}

// The estimate's numbers in the exported files are θ̂, not θ0: they differ from the nominal
// model's (θ̂ moves with the noise), so a writer that copied θ0 would fail here.
TEST(Export, IdentifiedModelIsTheEstimateNotTheNominal) {
  const foid::test_support::TempDirectory folder("foid-export-test");
  const std::string data = folder.File("data.csv");
  ASSERT_EQ(RunFoid("run " + std::string(FOID_EXAMPLES) + "/simulate_alpha_0.9.json --data-out " + data).exit_code, 0);
  const std::string result_path = folder.File("result.json");
  ASSERT_EQ(RunCommand(std::string(FOID_CLI) + " run --json " + FOID_EXAMPLES + "/identify_alpha_0.9.json --data " +
                       data + " > " + result_path).exit_code, 0);
  const json result = ReadJson(result_path);
  ASSERT_EQ(RunFoid("export " + result_path + " --format json --out " + folder.File("m.json")).exit_code, 0);
  const json models = ReadJson(folder.File("m.json"));
  const json& estimate = result["result"]["estimate"];
  EXPECT_EQ(models["estimate"]["num"], estimate["b"]);
  EXPECT_EQ(models["estimate"]["theta"], estimate["theta"]);
  EXPECT_NE(models["estimate"]["num"], models["discrete"]["num"]);
  EXPECT_EQ(models["estimate"]["parameters"], json({"b0", "b1", "f1"}));
  EXPECT_EQ(models["estimate"]["standard_deviation"][2], nullptr);  // f1 is fixed
  ASSERT_EQ(RunFoid("export " + result_path + " --format csv --out " + folder.File("tables")).exit_code, 0);
  std::ifstream table(folder.File("tables") + "/identified.csv");
  std::string header, b0;
  std::getline(table, header);
  std::getline(table, b0);
  EXPECT_EQ(header, "parameter,theta0,estimate,standard_deviation");
  char expected[160];
  std::snprintf(expected, sizeof expected, "b0,%.17g,%.17g,%.17g", result["result"]["model"]["theta0"][0].get<double>(),
                estimate["theta"][0].get<double>(), estimate["standard_deviation"][0].get<double>());
  EXPECT_EQ(b0, expected);
}

// libmatio and the ~35 libraries it brings are opened at the first MAT export
// (client/export/matio_library.h), not by every foid command at its start; the round trips
// above show that the export still finds it.
TEST(Export, FoidDoesNotLoadLibmatioAtStart) {
  const CommandOutcome linked = RunCommand(std::string("ldd ") + FOID_CLI + " 2>&1");
  ASSERT_EQ(linked.exit_code, 0) << linked.output;
  EXPECT_NE(linked.output.find("libc.so"), std::string::npos) << linked.output;
  EXPECT_EQ(linked.output.find("libmatio"), std::string::npos) << linked.output;
}

TEST(Export, BadSourceOrFormatNamesTheField) {
  const foid::test_support::TempDirectory folder("foid-export-test");
  const CommandOutcome missing = RunFoid("export /nonexistent/result.json --format mat --out x.mat");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("RESULT: no such file: /nonexistent/result.json"), std::string::npos)
      << missing.output;
  const std::string spec = folder.File("spec.json");
  std::ofstream(spec) << R"({"kind": "simulate"})";
  const CommandOutcome not_result =
      RunFoid("export " + spec + " --format json --out " + folder.File("m.json") + " --json");
  EXPECT_EQ(not_result.exit_code, 2);
  // A spec is not a result: the strict reader names the first field a result must have.
  EXPECT_EQ(json::parse(not_result.output)["error"]["field"], "status") << not_result.output;
  const std::string wrong_type = folder.File("wrong.json");
  std::ofstream(wrong_type) << R"({"kind": 3, "result": {}})";
  const CommandOutcome typed = RunFoid("export " + wrong_type + " --format json --out " + folder.File("w.json"));
  EXPECT_EQ(typed.exit_code, 2) << typed.output;
  EXPECT_NE(typed.output.find("kind: must be a string (got number)"), std::string::npos) << typed.output;
  const CommandOutcome format = RunFoid("export " + spec + " --format xls --out x");
  EXPECT_EQ(format.exit_code, 2);
  EXPECT_NE(format.output.find("--format"), std::string::npos) << format.output;
}

}  // namespace
