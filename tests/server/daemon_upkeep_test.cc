// foid prune and foid backup through the real client and daemon (docs/service.md "Retention and
// backup"): a backup taken while foidd runs starts a foidd that serves the same results, and
// prune removes finished jobs only, after a dry run that removes nothing.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/daemon_harness.h"

namespace foid::testing {
namespace {

using nlohmann::json;

// A finished 20-sample simulation (exact recursion): its id.
std::string FinishedJob(const DaemonProcess& daemon, int seed) {
  json spec = ReadExample("simulate_alpha_0.9.json");
  spec["samples"] = 20;
  spec["simulation"] = {{"method", "exact"}};
  spec["noise_seed"] = seed;
  const ProgramRun run = RunClient(
      {"submit", WriteSpec(daemon.folder(), "small.json", spec), "--wait", "--json"},
      daemon.domain());
  EXPECT_EQ(run.exit_code, 0) << run.out;
  return json::parse(run.out)["job"].get<std::string>();
}

json Result(DaemonProcess& daemon, const std::string& job) {
  const DaemonProcess::Reply reply = daemon.Call("result", json{{"job", job}}.dump());
  EXPECT_EQ(reply.status, 0) << reply.error;
  return reply.body;
}

TEST(DaemonUpkeep, ABackupStartsADaemonThatServesTheSameResults) {
  DaemonProcess daemon;
  daemon.Start();
  const std::string first = FinishedJob(daemon, 1), second = FinishedJob(daemon, 2);
  const json first_result = Result(daemon, first), second_result = Result(daemon, second);
  const std::string copy = (daemon.folder() / "backup.sqlite").string();

  const ProgramRun backup = RunClient({"backup", copy, "--json"}, daemon.domain());
  ASSERT_EQ(backup.exit_code, 0) << backup.out;
  EXPECT_EQ(json::parse(backup.out)["file"], copy);
  const ProgramRun again = RunClient({"backup", copy, "--json"}, daemon.domain());
  EXPECT_EQ(again.exit_code, 2) << again.out;  // invalid input: the file exists
  EXPECT_EQ(json::parse(again.out)["error"]["field"], "file");
  const ProgramRun relative = RunClient({"backup", "backup.sqlite", "--json"}, daemon.domain());
  EXPECT_EQ(json::parse(relative.out)["error"]["field"], "file") << relative.out;
  ASSERT_EQ(daemon.Stop(), 0);

  DaemonProcess restored;
  restored.UseDatabase(copy);
  restored.Start();
  EXPECT_EQ(Result(restored, first), first_result);
  EXPECT_EQ(Result(restored, second), second_result);
}

TEST(DaemonUpkeep, PruneListsFirstAndThenRemovesOnlyFinishedJobs) {
  DaemonProcess daemon;
  daemon.Start();
  const std::string job = FinishedJob(daemon, 3);

  const ProgramRun dry = RunClient({"prune", "--older-than", "0", "--json"}, daemon.domain());
  ASSERT_EQ(dry.exit_code, 0) << dry.out;
  const json listed = json::parse(dry.out);
  EXPECT_TRUE(listed["dry_run"].get<bool>());
  ASSERT_EQ(listed["jobs"].size(), 1u);
  EXPECT_EQ(listed["jobs"][0]["job"], job);
  EXPECT_EQ(daemon.Call("status", json{{"job", job}}.dump()).status, 0);  // still there

  const ProgramRun kept =
      RunClient({"prune", "--older-than", "1", "--yes", "--json"}, daemon.domain());
  EXPECT_TRUE(json::parse(kept.out)["jobs"].empty()) << kept.out;  // finished just now

  const ProgramRun removed =
      RunClient({"prune", "--older-than", "0", "--yes", "--json"}, daemon.domain());
  ASSERT_EQ(removed.exit_code, 0) << removed.out;
  EXPECT_EQ(json::parse(removed.out)["jobs"][0]["job"], job);
  const ProgramRun status = RunClient({"status", job, "--json"}, daemon.domain());
  EXPECT_EQ(status.exit_code, 4) << status.out;  // no such job

  // The request itself refuses what the client's command line would not send.
  const DaemonProcess::Reply running =
      daemon.Call("prune", R"({"older_than_days":0,"status":"running"})");
  EXPECT_NE(running.status, 0);
  EXPECT_EQ(running.body["error"]["field"], "status");
}

}  // namespace
}  // namespace foid::testing
