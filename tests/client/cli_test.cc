// Drives the real `foid` binary: exit codes, --json twins, errors that name the field.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"
#include "tests/support/temp_directory.h"

namespace {

using Outcome = foid::test_support::CommandOutcome;

Outcome RunFoid(const std::string& arguments) {
  return foid::test_support::RunCommand(std::string(FOID_CLI) + " " + arguments + " 2>&1");
}

std::string Example(const std::string& name) { return std::string(FOID_EXAMPLES) + "/" + name; }

// A file in this test process's folder (removed when the process ends).
std::string TempFile(const std::string& name, const std::string& text = "") {
  static const foid::test_support::TempDirectory folder("foid-cli-test");
  const std::string path = folder.File(name);
  if (!text.empty()) std::ofstream(path) << text;
  return path;
}

TEST(FoidCli, ModelPrintsThePapersModelAsTextAndJson) {
  const Outcome text = RunFoid("model " + Example("paper_model_alpha_0.9.json"));
  EXPECT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("G(q) = (0.0156 + 0.03794 q^-1) / (1 - 0.9397 q^-1)"),
            std::string::npos)
      << text.output;
  const Outcome json = RunFoid("model --json " + Example("paper_model_alpha_1.0.json"));
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const nlohmann::json report = nlohmann::json::parse(json.output);
  EXPECT_NEAR(report["model"]["discrete"]["b"][0].get<double>(), 0.0487706, 1e-7);
  EXPECT_EQ(report["model"]["discrete"]["nk"], 1);
}

TEST(FoidCli, SimulateThenIdentifyThroughCsv) {
  const std::string csv = TempFile("data.csv");
  const Outcome simulated =
      RunFoid("run " + Example("simulate_alpha_0.9.json") + " --data-out " + csv);
  ASSERT_EQ(simulated.exit_code, 0) << simulated.output;
  EXPECT_NE(simulated.output.find("Simulated 500 samples"), std::string::npos) << simulated.output;
  const Outcome identified =
      RunFoid("run --json " + Example("identify_alpha_0.9.json") + " --data " + csv);
  ASSERT_EQ(identified.exit_code, 0) << identified.output;
  const nlohmann::json result = nlohmann::json::parse(identified.output);
  EXPECT_EQ(result["status"], "done");
  EXPECT_EQ(result["result"]["estimate"]["status"], "converged");
  EXPECT_GT(result["timing"]["seconds"].get<double>(), 0.0);
}

// The identify jobs beyond the paper print what they add in text and carry it in --json: how
// a structure-only fit started, and the direct fit of k, T, α with σ's and the ORA's bias.
// `foid advise` on the paper's experiment spec: a table with units, the warning on the
// one-pair model, the same advice in --json, and a bad field named with exit code 2.
TEST(FoidCli, AdviseFlagsThePapersOnePairModel) {
  const Outcome text = RunFoid("advise " + Example("paper_experiment_alpha_0.9.json"));
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("warning: model_ora: 1 pair on [0.1, 1e+02] rad/s: bias power"),
            std::string::npos) << text.output;
  EXPECT_NE(text.output.find("band (rad/s)"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("<- chosen"), std::string::npos) << text.output;
  const Outcome json = RunFoid("advise --json " + Example("paper_experiment_alpha_0.9.json"));
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const nlohmann::json advice = nlohmann::json::parse(json.output)["result"]["advice"];
  EXPECT_EQ(advice["units"]["bias_power"], "(output units)^2");
  EXPECT_FALSE(advice["warnings"].empty());
  EXPECT_TRUE(advice["choice"]["meets"].get<bool>());
  const std::string bad = TempFile("bad_advise.json",
                                   R"({"kind": "advise", "plant": {"alpha": 0.9}, "noise_variance": 0.1,
                                       "advise": {"max_pairs": 0}})");
  const Outcome refused = RunFoid("advise " + bad);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("advise.max_pairs"), std::string::npos) << refused.output;
}

TEST(FoidCli, StructureOnlyAndFractionalOrderFitsShowTheirFields) {
  const std::string csv = TempFile("structure.csv");
  ASSERT_EQ(RunFoid("run " + Example("simulate_alpha_0.9.json") + " --data-out " + csv).exit_code, 0);
  const Outcome structure = RunFoid("run " + Example("identify_structure_alpha_0.9.json") + " --data " + csv);
  ASSERT_EQ(structure.exit_code, 0) << structure.output;
  EXPECT_NE(structure.output.find("started from the data alone (arx+sriv)"), std::string::npos)
      << structure.output;
  EXPECT_NE(structure.output.find("SRIV start θ0"), std::string::npos) << structure.output;

  const std::string high_fidelity = TempFile("high_fidelity.csv");
  ASSERT_EQ(RunFoid("run " + Example("simulate_alpha_0.9_high_fidelity.json") + " --data-out " +
                    high_fidelity).exit_code, 0);
  const Outcome text = RunFoid("run " + Example("identify_order_alpha_0.9.json") + " --data " + high_fidelity);
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("order alpha     = 0.89"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("(ORA bias"), std::string::npos) << text.output;
  const Outcome json_run =
      RunFoid("run --json " + Example("identify_order_alpha_0.9.json") + " --data " + high_fidelity);
  ASSERT_EQ(json_run.exit_code, 0) << json_run.output;
  const nlohmann::json fractional =
      nlohmann::json::parse(json_run.output)["result"]["estimate"]["fractional"];
  EXPECT_EQ(fractional["estimated"], nlohmann::json({"gain", "time_constant", "alpha"}));
  EXPECT_FALSE(fractional["ora_bias"]["at_integer_order"].get<bool>());
  const Outcome paper = RunFoid("run " + Example("identify_order_alpha_0.9_paper_ora.json") +
                                " --data " + high_fidelity);
  EXPECT_NE(paper.output.find("warning: alpha settled at an integer order"), std::string::npos)
      << paper.output;
}

TEST(FoidCli, RobustDesignPrintsItsScenarioTableAndItsJsonTwin) {
  const Outcome text = RunFoid("run " + Example("design_robust_alpha_0.9.json"));
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("robust design over 3 scenarios of alpha"), std::string::npos)
      << text.output;
  EXPECT_NE(text.output.find("    0.85     | yes"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("price of robustness 1.3"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("nominal power 266.05"), std::string::npos) << text.output;
  const Outcome json_run = RunFoid("run --json " + Example("design_robust_alpha_0.9.json"));
  ASSERT_EQ(json_run.exit_code, 0) << json_run.output;
  const nlohmann::json robust = nlohmann::json::parse(json_run.output)["result"]["robust"];
  EXPECT_EQ(robust["scenarios"][0]["alpha"], 0.85);
  EXPECT_FALSE(robust["scenarios"][0]["nominal"]["satisfied"].get<bool>());
}

TEST(FoidCli, BadInputExitsWithTwoAndNamesTheField) {
  const std::string spec = TempFile(
      "bad.json", R"({"kind": "simulate", "plant": {"alpha": -0.5}, "sampling_time": 0.05})");
  const Outcome text = RunFoid("run " + spec);
  EXPECT_EQ(text.exit_code, 2);
  EXPECT_NE(text.output.find("plant.alpha: must be > 0"), std::string::npos) << text.output;
  const Outcome json = RunFoid("run --json " + spec);
  EXPECT_EQ(json.exit_code, 2);
  EXPECT_EQ(nlohmann::json::parse(json.output)["error"]["field"], "plant.alpha");

  const std::string broken = TempFile("broken.json", R"({"kind": "simulate", )");
  EXPECT_EQ(RunFoid("run " + broken).exit_code, 2);
  const std::string huge = TempFile("huge.json", R"({"kind": "simulate", "plant": {"alpha": 1e999}})");
  EXPECT_EQ(RunFoid("run " + huge).exit_code, 2);
  EXPECT_EQ(RunFoid("run /nonexistent/spec.json").exit_code, 2);
  EXPECT_EQ(RunFoid("frobnicate").exit_code, 2);
  EXPECT_EQ(RunFoid("run " + Example("identify_alpha_0.9.json") + " --data /nonexistent.csv").exit_code, 2);
}

TEST(FoidCli, VersionIsTheProjectVersion) {
  const Outcome version = RunFoid("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.output, std::string("foid ") + FOID_PROJECT_VERSION + "\n");
}

// No daemon runs on these domains, so each command ends with exit code 5, whose message
// names the domain it looked on: proof that the option was parsed (not refused with 2) and
// reached the connection, before the command's name as well as after it.
TEST(FoidCli, GlobalOptionsGoBeforeOrAfterTheCommand) {
  for (const std::string& arguments :
       {std::string("--domain 231 --timeout 0.2 health"), std::string("health --domain 231 --timeout 0.2"),
        std::string("--domain 231 status 0123456789abcdef --timeout 0.2"),
        std::string("--timeout 0.2 list --domain 231 --limit 3")}) {
    const Outcome plain = RunFoid(arguments);
    EXPECT_EQ(plain.exit_code, 5) << arguments << "\n" << plain.output;
    EXPECT_NE(plain.output.find("domain 231"), std::string::npos) << arguments << "\n" << plain.output;
    const Outcome json = RunFoid("--json " + arguments);
    EXPECT_EQ(json.exit_code, 5) << json.output;
    EXPECT_EQ(nlohmann::json::parse(json.output)["error"]["field"], "foidd") << json.output;
  }
  const Outcome model = RunFoid("--json model " + Example("paper_model_alpha_1.0.json"));
  ASSERT_EQ(model.exit_code, 0) << model.output;
  EXPECT_EQ(nlohmann::json::parse(model.output)["model"]["discrete"]["nk"], 1);
  EXPECT_EQ(RunFoid("health --domain 999").exit_code, 2);  // the range check still holds
}

TEST(FoidCli, HelpCommandPrintsThatCommandsHelp) {
  const Outcome help = RunFoid("help export");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_EQ(help.output, RunFoid("export --help").output);
  EXPECT_NE(help.output.find("--format"), std::string::npos) << help.output;
  EXPECT_EQ(RunFoid("help").output, RunFoid("--help").output);
  const Outcome unknown = RunFoid("help frobnicate");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("COMMAND: no command is called frobnicate"), std::string::npos)
      << unknown.output;
}

// The command line's own mistakes: a misspelled command gets the nearest, an unknown one the
// list; under --json every error, the parser's included, is {"error": {field, rule}} on stdout.
TEST(FoidCli, UnknownCommandsAndParseErrorsAreAnswered) {
  const Outcome misspelled = RunFoid("sumbit x.json");
  EXPECT_EQ(misspelled.exit_code, 2);
  EXPECT_EQ(misspelled.output,
            "foid: error: COMMAND: unknown command \"sumbit\"; did you mean \"submit\"? (see `foid --help`)\n");
  const Outcome unknown = RunFoid("--domain 3 frobnicate");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.output,
            "foid: error: COMMAND: unknown command \"frobnicate\"; the commands are model, run, "
            "advise, submit, status, wait, result, cancel, list, query, health, prune, backup, campaign, "
            "export, help, security, plot, report, realize (see `foid --help`)\n");
  EXPECT_EQ(RunFoid("help sumbit").output,
            "foid: error: COMMAND: no command is called sumbit; did you mean \"submit\"? (see `foid --help`)\n");
  const auto json_error = [](const std::string& arguments) {
    const Outcome outcome = RunFoid(arguments + " 2>/dev/null");
    EXPECT_EQ(outcome.exit_code, 2) << arguments;
    return nlohmann::json::parse(outcome.output)["error"];
  };
  EXPECT_EQ(json_error("--json sumbit x.json"),
            nlohmann::json({{"field", "COMMAND"},
                            {"rule", "unknown command \"sumbit\"; did you mean \"submit\"? (see `foid --help`)"}}));
  EXPECT_EQ(json_error("export r.json --format xml --out x --json"),
            nlohmann::json({{"field", "--format"}, {"rule", "xml not in {csv,json,mat}"}}));
  EXPECT_EQ(json_error("--json health --domain 999"),
            nlohmann::json({{"field", "--domain"}, {"rule", "Value 999 not in range 0 to 232"}}));
  EXPECT_EQ(json_error("plot r.json --out x.svg --json"),
            nlohmann::json({{"field", "--what"}, {"rule", "is required"}}));
  EXPECT_EQ(json_error("--json run"), nlohmann::json({{"field", "SPEC"}, {"rule", "is required"}}));
  EXPECT_EQ(json_error("--json"), nlohmann::json({{"field", "COMMAND"}, {"rule", "A subcommand is required"}}));
}

TEST(FoidCli, PathsOfTheWrongKindAreNamed) {
  const std::string folder = std::filesystem::path(TempFile("x")).parent_path().string();
  EXPECT_EQ(RunFoid("run " + folder).output,
            "foid: error: SPEC: \"" + folder + "\" is a directory, not a spec file\n");
  EXPECT_EQ(RunFoid("run " + Example("identify_alpha_0.9.json") + " --data " + folder).output,
            "foid: error: data.csv: \"" + folder + "\" is a directory, not a CSV file\n");
  // csv export writes a directory of tables: "t.csv" would become a directory of that name.
  const std::string result = TempFile("design_result.json");
  ASSERT_EQ(RunFoid("run --json " + Example("design_alpha_1.0.json") + " > " + result).exit_code, 0);
  const std::string table = TempFile("t.csv");
  const Outcome refused = RunFoid("export " + result + " --format csv --out " + table);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_EQ(refused.output, "foid: error: --out: \"" + table +
                                "\" names a CSV file, but --format csv writes a directory of tables "
                                "(input.csv, spectrum.csv, estimates.csv): give a directory, e.g. --out t/\n");
  EXPECT_FALSE(std::filesystem::exists(table));
  const std::string file = TempFile("a_file", "x");
  EXPECT_EQ(RunFoid("export " + result + " --format csv --out " + file).output,
            "foid: error: --out: \"" + file +
                "\" is a file, but --format csv writes a directory of tables (input.csv, "
                "spectrum.csv, estimates.csv): give a directory, e.g. --out a_file/\n");
}

// Measured data of one's own: a semicolon-separated file with other column names, chosen by
// --columns or by data.columns; its t column checked against sampling_time; an offset warned of.
TEST(FoidCli, ReadsMeasuredDataWithChosenColumnsAndChecksThem) {
  const std::string csv = TempFile("measured_source.csv");
  ASSERT_EQ(RunFoid("run " + Example("simulate_alpha_0.9.json") + " --data-out " + csv).exit_code, 0);
  std::ifstream source(csv);
  std::string line, semicolons, offset, gap;
  for (int row = 0; std::getline(source, line); ++row) {
    std::string cells = line;
    std::replace(cells.begin(), cells.end(), ',', ';');
    if (row == 0) cells = "Time;Input;Output";
    semicolons += cells + "\n";
    if (row != 10) gap += line + "\n";
    if (row == 0) {
      offset += line + "\n";
    } else {
      const std::size_t last = line.rfind(',');
      offset += line.substr(0, last + 1) + std::to_string(std::stod(line.substr(last + 1)) + 5.0) + "\n";
    }
  }
  const std::string measured = TempFile("measured.csv", semicolons);
  const std::string identify = Example("identify_alpha_0.9.json");
  const Outcome unnamed = RunFoid("run " + identify + " --data " + measured);
  EXPECT_EQ(unnamed.exit_code, 2);
  EXPECT_NE(unnamed.output.find("it names \"Time\", \"Input\", \"Output\", semicolon-separated"),
            std::string::npos) << unnamed.output;
  const Outcome chosen = RunFoid("run --json " + identify + " --data " + measured + " --columns u=input,y=output,t=time");
  ASSERT_EQ(chosen.exit_code, 0) << chosen.output;
  EXPECT_EQ(nlohmann::json::parse(chosen.output)["result"]["estimate"]["status"], "converged");
  const std::string spec = TempFile("identify_measured.json", R"({"kind": "identify", "plant": {"alpha": 0.9},
      "model": {"free": "numerator"}, "data": {"csv": "measured.csv", "columns": {"u": "INPUT", "y": "Output"}}})");
  EXPECT_EQ(RunFoid("run " + spec).exit_code, 0);
  EXPECT_EQ(RunFoid("run " + Example("design_alpha_1.0.json") + " --columns u=a").output,
            "foid: error: --columns: chooses the columns of a CSV file (--data or data.csv), and this spec has none\n");

  EXPECT_EQ(RunFoid("run " + identify + " --data " + TempFile("gap.csv", gap)).output,
            "foid: error: data.t: row 10 (sample 9, t = 0.5 s) comes 0.1 s after the row before it, "
            "2 sampling times of 0.05 s: 1 row is missing before it\n");
  const Outcome warned = RunFoid("run " + identify + " --data " + TempFile("offset.csv", offset));
  ASSERT_EQ(warned.exit_code, 0) << warned.output;
  EXPECT_NE(warned.output.find("  warning: data.y: an offset of 5."), std::string::npos) << warned.output;
  const std::string preprocessed = TempFile("identify_offset.json", R"({"kind": "identify", "plant": {"alpha": 0.9},
      "model": {"free": "numerator"}, "identification": {"preprocess": "remove-means"}, "data": {"csv": "offset.csv"}})");
  const Outcome removed = RunFoid("run " + preprocessed);
  ASSERT_EQ(removed.exit_code, 0) << removed.output;
  EXPECT_NE(removed.output.find("  data preprocessed: remove-means\n"), std::string::npos) << removed.output;
  EXPECT_EQ(removed.output.find("warning"), std::string::npos) << removed.output;
}

}  // namespace
