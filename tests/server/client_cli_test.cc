// The service commands of `foid` as a user meets them: exit codes, --json twins, and the
// message when no daemon answers.

#include <gtest/gtest.h>

#include "tests/server/daemon_harness.h"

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
  EXPECT_EQ(RunClient({"cancel", job}, daemon.domain()).exit_code, 0);
  EXPECT_EQ(RunClient({"wait", job}, daemon.domain()).exit_code, 1);
}

TEST(ClientCli, EveryCommandHasAJsonTwin) {
  DaemonProcess daemon;
  daemon.Start();
  const std::string spec = std::string(FOID_EXAMPLES) + "/design_alpha_1.0.json";
  const ProgramRun submitted = RunClient({"submit", spec, "--json"}, daemon.domain());
  const std::string job = json::parse(submitted.out)["job"].get<std::string>();
  EXPECT_EQ(RunClient({"wait", job}, daemon.domain()).exit_code, 0);
  for (const std::vector<std::string>& command :
       {std::vector<std::string>{"status", job}, {"result", job}, {"list"}, {"query", "--where", "alpha=1"},
        {"cancel", job}, {"health"}}) {
    std::vector<std::string> text_command = command;
    const ProgramRun text = RunClient(text_command, daemon.domain());
    std::vector<std::string> json_command = command;
    json_command.push_back("--json");
    const ProgramRun as_json = RunClient(json_command, daemon.domain());
    EXPECT_EQ(text.exit_code, 0) << command[0];
    EXPECT_EQ(as_json.exit_code, 0) << command[0];
    EXPECT_FALSE(text.out.empty()) << command[0];
    EXPECT_TRUE(json::accept(as_json.out)) << command[0] << ": " << as_json.out;
  }
  const json health = json::parse(RunClient({"health", "--json"}, daemon.domain()).out);
  EXPECT_EQ(health["workers"]["total"], 2);
  EXPECT_EQ(health["jobs"]["done"], 1);
}

}  // namespace
}  // namespace foid::testing
