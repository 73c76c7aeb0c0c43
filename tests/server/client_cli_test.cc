// The service commands of `foid` as a user meets them: exit codes, --json twins, and the
// message when no daemon answers.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "tests/server/daemon_harness.h"
#include "tests/support/required_tool.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_directory.h"

namespace foid::testing {
namespace {

using nlohmann::json;

TEST(ClientCli, SaysClearlyWhenNoDaemonAnswers) {
  const std::uint32_t domain = UseLoopbackDomain();
  const ProgramRun run = RunClient({"health", "--timeout", "1", "--json"}, domain);
  EXPECT_EQ(run.exit_code, 5);
  const json error = json::parse(run.out)["error"];
  EXPECT_EQ(error["field"], "foidd");
  EXPECT_NE(error["rule"].get<std::string>().find("no foidd answered on DDS domain " +
                                                  std::to_string(domain)),
            std::string::npos)
      << error.dump();
}

// Without --domain the client is on CYCLONEDDS_URI's domain, and the message names it by number.
TEST(ClientCli, NamesTheDefaultDomainByItsNumber) {
  const std::uint32_t domain = UseLoopbackDomain();
  const foid::test_support::TempDirectory folder("foid-default-domain");
  const std::string config = folder.File("domain.xml");
  std::ofstream(config) << "<CycloneDDS><Domain id=\"" << domain << "\"><General><Interfaces>"
                        << "<NetworkInterface name=\"lo\"/></Interfaces><AllowMulticast>false"
                        << "</AllowMulticast></General></Domain></CycloneDDS>\n";
  const foid::test_support::CommandOutcome run = foid::test_support::RunCommand(
      "CYCLONEDDS_URI=file://" + config + " " FOID_CLI " health --timeout 0.5 --json");
  EXPECT_EQ(run.exit_code, 5);
  EXPECT_EQ(json::parse(run.output)["error"]["rule"].get<std::string>().rfind(
                "no foidd answered on DDS domain " + std::to_string(domain) +
                    " (the default: CYCLONEDDS_URI=file://" + config + ") without DDS Security within 0.5 s",
                0),
            0u)
      << run.output;
}

// The line `foid submit` tells the user to copy carries the options that found the daemon, and
// it works as printed.
TEST(ClientCli, SubmitsHintIsACommandThatWorks) {
  DaemonProcess daemon;
  daemon.Start();
  const std::string domain = std::to_string(daemon.domain());
  const foid::test_support::CommandOutcome submitted = foid::test_support::RunCommand(
      FOID_CLI " submit " FOID_EXAMPLES "/design_alpha_1.0.json --timeout 7 --domain " + domain + " 2>&1");
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  const std::string job = submitted.output.substr(0, submitted.output.find('\n'));
  const std::string hint = "`foid wait " + job + " --domain " + domain + " --timeout 7` follows it\n";
  ASSERT_NE(submitted.output.find(hint), std::string::npos) << submitted.output;
  const std::string copied = hint.substr(1, hint.find('`', 1) - 1);
  const foid::test_support::CommandOutcome waited =
      foid::test_support::RunCommand(FOID_CLI + copied.substr(std::string("foid").size()));
  EXPECT_EQ(waited.exit_code, 0) << waited.output;
  EXPECT_NE(waited.output.find("Job design: done"), std::string::npos) << waited.output;
}

TEST(ClientCli, ExitCodesTellWhatHappened) {
  DaemonProcess daemon;
  daemon.Start();
  EXPECT_EQ(RunClient({"result", "0123456789abcdef"}, daemon.domain()).exit_code, 4);
  EXPECT_EQ(RunClient({"status", "0123456789abcdef", "--json"}, daemon.domain()).exit_code, 4);
  json spec = ReadExample("design_alpha_1.0.json");
  spec["plant"]["alpha"] = 0;
  EXPECT_EQ(RunClient({"submit", WriteSpec(daemon.folder(), "bad.json", spec)}, daemon.domain()).exit_code, 2);
  EXPECT_EQ(RunClient({"submit", "/nonexistent.json"}, daemon.domain()).exit_code, 2);
  EXPECT_EQ(RunClient({"query", "--where", "colour=red"}, daemon.domain()).exit_code, 2);

  // An experiment too long to finish while we look at it.
  spec = ReadExample("paper_experiment_alpha_0.9.json");
  spec["experiment"]["runs"] = 3000;
  const ProgramRun submitted =
      RunClient({"submit", WriteSpec(daemon.folder(), "long.json", spec)}, daemon.domain());
  ASSERT_EQ(submitted.exit_code, 0);
  const std::string job = submitted.out.substr(0, submitted.out.find('\n'));
  EXPECT_EQ(job.size(), 16u) << submitted.out;
  EXPECT_EQ(RunClient({"result", job}, daemon.domain()).exit_code, 6);
  EXPECT_EQ(RunClient({"wait", job, "--max-wait", "0.5"}, daemon.domain()).exit_code, 6);
  // Its --json twin: the error document on stdout, naming the option that ran out.
  const ProgramRun gave_up = RunClient({"wait", job, "--max-wait", "0.5", "--json"}, daemon.domain());
  EXPECT_EQ(gave_up.exit_code, 6);
  const json gave_up_error = json::parse(gave_up.out, nullptr, false);
  EXPECT_EQ(gave_up_error["error"]["field"], "--max-wait") << gave_up.out;
  EXPECT_EQ(gave_up_error["error"]["rule"].get<std::string>().rfind("job " + job + " is still ", 0), 0u)
      << gave_up.out;
  EXPECT_EQ(RunClient({"cancel", job}, daemon.domain()).exit_code, 0);
  EXPECT_EQ(RunClient({"wait", job}, daemon.domain()).exit_code, 1);
}

// `foid plot` and `foid report` take a job id as well as a file: the result comes from foidd
// (paged like `foid result`), and a job that does not exist is exit code 4.
TEST(ClientCli, PlotAndReportFetchAJobById) {
  if (!test_support::HaveProgram("gnuplot")) {
    return test_support::SkipOrFailWithoutTool("gnuplot", "not installed (Debian: gnuplot-nox)");
  }
  DaemonProcess daemon;
  daemon.Start();
  const ProgramRun submitted = RunClient(
      {"submit", WriteSpec(daemon.folder(), "design.json", ReadExample("design_alpha_1.0.json"))}, daemon.domain());
  ASSERT_EQ(submitted.exit_code, 0) << submitted.out;
  const std::string job = submitted.out.substr(0, submitted.out.find('\n'));
  ASSERT_EQ(RunClient({"wait", job}, daemon.domain()).exit_code, 0);
  const std::string figure = (daemon.folder() / "spectrum.svg").string();
  const ProgramRun plotted =
      RunClient({"plot", job, "--what", "spectrum", "--out", figure, "--json"}, daemon.domain());
  ASSERT_EQ(plotted.exit_code, 0) << plotted.out;
  EXPECT_EQ(json::parse(plotted.out)["out"], figure);
  std::ifstream svg(figure);
  const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<text>Φu(ω), δ = 1</text>"), std::string::npos);  // the design's bound
  const std::string page = (daemon.folder() / "report.html").string();
  EXPECT_EQ(RunClient({"report", job, "--out", page}, daemon.domain()).exit_code, 0);
  EXPECT_TRUE(std::filesystem::exists(page));
  EXPECT_EQ(RunClient({"plot", "0123456789abcdef", "--what", "bode", "--out", figure}, daemon.domain()).exit_code, 4);
}

// The numbers printed in `text` (standing alone, not inside a word), each with half the step of its last printed digit (the most
// that printing it rounded it by): "0.0312" → (0.0312, 5e-5), "1.5e-03" → (1.5e-3, 5e-5).
std::vector<std::pair<double, double>> PrintedNumbers(const std::string& text) {
  static const std::regex number(R"([-+]?[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?)");
  std::vector<std::pair<double, double>> numbers;
  const auto in_text = [&](std::ptrdiff_t at) {
    return at >= 0 && at < static_cast<std::ptrdiff_t>(text.size());
  };
  const auto alphanumeric = [&](std::ptrdiff_t at) {
    return in_text(at) && std::isalnum(static_cast<unsigned char>(text[at]));
  };
  // Before a number: a letter, digit or point; after it: a letter or digit, or a point that
  // goes on with a digit ("0.10.2"); a full stop ending a sentence is fine.
  const auto word_character = [&](std::ptrdiff_t at, bool before) {
    if (alphanumeric(at)) return true;
    if (!in_text(at) || text[at] != '.') return false;
    return before || alphanumeric(at + 1);
  };
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number);
       it != std::sregex_iterator(); ++it) {
    // Digits inside a word are no number: a job id such as 3e88f0… would read as 3·10^88.
    if (word_character(it->position() - 1, true) ||
        word_character(it->position() + it->length(), false))
      continue;
    const std::string token = it->str();
    const std::size_t exponent_at = token.find_first_of("eE");
    const std::string mantissa = token.substr(0, exponent_at);
    const std::size_t point = mantissa.find('.');
    const int decimals = point == std::string::npos ? 0 : static_cast<int>(mantissa.size() - point - 1);
    const int exponent = exponent_at == std::string::npos ? 0 : static_cast<int>(std::strtol(token.c_str() + exponent_at + 1, nullptr, 10));
    numbers.emplace_back(std::strtod(token.c_str(), nullptr), 0.5 * std::pow(10.0, exponent - decimals));
  }
  return numbers;
}

// The text output carries the JSON twin's value at each of `numbers` (to the text's rounding)
// and each of `strings` verbatim.
void ExpectTextCarries(const std::string& command, const std::string& text, const json& twin,
                       const std::vector<std::string>& numbers,
                       const std::vector<std::string>& strings) {
  const auto printed = PrintedNumbers(text);
  for (const std::string& pointer : numbers) {
    const json& value = twin.at(json::json_pointer(pointer));
    ASSERT_TRUE(value.is_number()) << command << " " << pointer << ": " << value.dump();
    const double expected = value.get<double>();
    const bool found = std::any_of(printed.begin(), printed.end(), [&](const auto& number) {
      return std::abs(number.first - expected) <= number.second * (1 + 1e-9);
    });
    EXPECT_TRUE(found) << command << ": the text lacks " << pointer << " = " << expected << "\n"
                       << text;
  }
  for (const std::string& pointer : strings) {
    const json& value = twin.at(json::json_pointer(pointer));
    ASSERT_TRUE(value.is_string()) << command << " " << pointer << ": " << value.dump();
    EXPECT_NE(text.find(value.get<std::string>()), std::string::npos)
        << command << ": the text lacks " << pointer << " = " << value << "\n" << text;
  }
}

struct TwinCheck {
  std::vector<std::string> command;
  std::vector<std::string> numbers;  // JSON pointers into the --json output
  std::vector<std::string> strings;
};

TEST(ClientCli, EveryCommandHasAJsonTwin) {
  DaemonProcess daemon;
  daemon.Start();
  const std::string spec = std::string(FOID_EXAMPLES) + "/design_alpha_1.0.json";
  const ProgramRun submitted = RunClient({"submit", spec, "--json"}, daemon.domain());
  const std::string job = json::parse(submitted.out)["job"].get<std::string>();
  EXPECT_EQ(RunClient({"wait", job}, daemon.domain()).exit_code, 0);
  const std::vector<std::string> row_numbers = {"/total", "/jobs/0/alpha",
                                                "/jobs/0/power_bound/min"};
  const std::vector<std::string> row_strings = {"/jobs/0/job", "/jobs/0/kind", "/jobs/0/state",
                                                "/jobs/0/objective", "/jobs/0/created_at"};
  const std::vector<TwinCheck> checks = {
      {{"status", job},
       {"/units/done", "/units/total", "/attempts", "/alpha", "/power_bound/min"},
       {"/job", "/kind", "/state", "/objective", "/created_at", "/finished_at"}},
      {{"result", job},
       {"/result/spectrum/power", "/result/spectrum/max", "/result/objective/value",
        "/result/application/power_needed", "/result/signal/sample_power",
        "/result/signal/max_instantaneous_power", "/result/spectrum/c/0", "/result/spectrum/c/1"},
       {"/result/objective/name"}},
      {{"list"}, row_numbers, row_strings},
      {{"query", "--where", "alpha=1"}, row_numbers, row_strings},
      {{"cancel", job}, {}, {"/state"}},
      {{"health"},
       {"/workers/total", "/workers/busy", "/jobs/queued", "/jobs/running", "/jobs/done",
        "/jobs/failed", "/jobs/cancelled", "/daemon/pid"},
       {"/daemon/version", "/daemon/id", "/daemon/database", "/daemon/started_at"}},
  };
  for (const TwinCheck& check : checks) {
    const std::string& name = check.command[0];
    const ProgramRun text = RunClient(check.command, daemon.domain());
    std::vector<std::string> json_command = check.command;
    json_command.push_back("--json");
    const ProgramRun as_json = RunClient(json_command, daemon.domain());
    EXPECT_EQ(text.exit_code, 0) << name;
    ASSERT_EQ(as_json.exit_code, 0) << name;
    ASSERT_TRUE(json::accept(as_json.out)) << name << ": " << as_json.out;
    ExpectTextCarries(name, text.out, json::parse(as_json.out), check.numbers, check.strings);
  }
  const json health = json::parse(RunClient({"health", "--json"}, daemon.domain()).out);
  EXPECT_EQ(health["workers"]["total"], 2);
  EXPECT_EQ(health["jobs"]["done"], 1);
}

// `foid export JOB` fetches the result from foidd (through result pages when large) and writes
// what `foid export RESULT.json` writes from the same job run in-process. The global --domain
// goes before the command here (RunClient puts it after).
TEST(ClientCli, ExportFetchesAJobsResultFromTheDaemon) {
  DaemonProcess daemon;
  daemon.Start();
  json spec = ReadExample("paper_experiment_alpha_1.1.json");
  spec["experiment"]["runs"] = 2;
  const std::string spec_path = WriteSpec(daemon.folder(), "experiment.json", spec);
  const ProgramRun submitted = RunClient({"submit", spec_path, "--wait", "--json"}, daemon.domain());
  ASSERT_EQ(submitted.exit_code, 0) << submitted.out;
  const std::string job = json::parse(submitted.out)["job"].get<std::string>();
  const std::string from_daemon = (daemon.folder() / "daemon-models.json").string();
  const ProgramRun exported = RunProgram({FOID_CLI, "--domain", std::to_string(daemon.domain()), "export",
                                          job, "--format", "json", "--out", from_daemon});
  ASSERT_EQ(exported.exit_code, 0) << exported.out;

  const std::string result_path = (daemon.folder() / "in-process.json").string();
  const ProgramRun run = RunProgram({"/bin/sh", "-c", std::string(FOID_CLI) + " run --json " + spec_path + " > " + result_path});
  ASSERT_EQ(run.exit_code, 0);
  const std::string from_file = (daemon.folder() / "file-models.json").string();
  ASSERT_EQ(RunClient({"export", result_path, "--format", "json", "--out", from_file}, daemon.domain()).exit_code, 0);
  const json daemon_models = json::parse(std::ifstream(from_daemon));
  EXPECT_EQ(daemon_models, json::parse(std::ifstream(from_file)));
  EXPECT_EQ(daemon_models["discrete"]["dt"], 0.05);

  EXPECT_EQ(RunClient({"export", "0123456789abcdef", "--format", "mat", "--out", "x.mat"}, daemon.domain()).exit_code, 4);
}

}  // namespace
}  // namespace foid::testing
