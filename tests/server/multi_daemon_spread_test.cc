// One experiment spread over three foidd on one DDS domain (loopback), through the real
// `foid`: the coordinator keeps the parent job and hands parts to its peers, each stored where
// it runs; the merged table equals `foid run`'s; a part holder killed with SIGKILL costs
// nothing but time; without peers a spread job runs locally; a malformed part is refused
// naming its field (README "Several daemons").

#include <thread>

#include <gtest/gtest.h>

#include "proto/reply_status.h"
#include "tests/server/multi_daemon_helpers.h"

namespace foid::testing {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// Until `ready` holds for the job's status (60 s at most); the last status seen.
json StatusUntil(const std::string& job, std::uint32_t domain,
                 const std::function<bool(const json&)>& ready) {
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  json status;
  while (Clock::now() < deadline) {
    status = ClientJson({"status", job}, domain);
    if (ready(status)) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ADD_FAILURE() << "status never became ready: " << status.dump();
  return status;
}

// Every daemon's jobs of one kind, by daemon.
std::map<std::string, int> ExperimentsByDaemon(std::uint32_t domain) {
  std::map<std::string, int> counts;
  const json page = ClientJson({"list", "--kind", "experiment", "--limit", "50"}, domain);
  for (const json& row : page["jobs"]) ++counts[row["daemon"].get<std::string>()];
  return counts;
}

json RunInProcess(const std::string& spec_path) {
  const ProgramRun run = RunProgram({FOID_CLI, "run", spec_path, "--json"});
  EXPECT_EQ(run.exit_code, 0) << run.out;
  return json::parse(run.out, nullptr, /*allow_exceptions=*/false);
}

// The coordinator learns its peers from their announcements (refreshed every 250 ms): wait
// until every daemon's health lists the other two as peers it would spread to (daemon.peers).
void WaitForThreeDaemons(std::uint32_t domain) {
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  const auto all_see_two_peers = [](const json& health) {
    if (!health.contains("daemons") || health["daemons"].size() < 3) return false;
    for (const json& daemon : health["daemons"])
      if (daemon["daemon"]["peers"].size() < 2) return false;
    return true;
  };
  while (Clock::now() < deadline && !all_see_two_peers(ClientJson({"health"}, domain)))
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(all_see_two_peers(ClientJson({"health"}, domain)))
      << "the daemons never saw each other as peers";
}

TEST(SpreadExperiment, PartsRunOnPeersAndTheMergedTableEqualsFoidRun) {
  ThreeDaemons service;
  const std::uint32_t domain = service.domain();
  WaitForThreeDaemons(domain);
  const std::string spec = WriteSpec(service.folder(), "spread.json", LongExperiment(5, 200));
  const json submitted = ClientJson({"submit", spec, "--spread", "--daemon", "d1"}, domain);
  EXPECT_EQ(submitted["units"], 100);  // 2 bounds × 200 runs / 4 runs per unit
  const json result = ClientJson({"wait", submitted["job"], "--max-wait", "120"}, domain);
  EXPECT_EQ(result["daemon"], "d1");
  EXPECT_EQ(result["status"], "done") << result.dump();
  // One part on each peer, stored there as a job of its own; the parent on d1.
  EXPECT_EQ(ExperimentsByDaemon(domain),
            (std::map<std::string, int>{{"d1", 1}, {"d2", 1}, {"d3", 1}}));
  EXPECT_EQ(WithoutTimes(result), WithoutTimes(RunInProcess(spec)));
}

TEST(SpreadExperiment, AKilledPartHolderCostsOnlyTime) {
  ThreeDaemons service;
  const std::uint32_t domain = service.domain();
  DaemonProcess& d3 = service.daemons[2];
  // d3 busy for far longer than the test: its part waits there, acknowledged, behind this job.
  const std::string busy = WriteSpec(service.folder(), "busy.json", LongExperiment(1, 3000));
  ClientJson({"submit", busy, "--daemon", "d3"}, domain);
  WaitForThreeDaemons(domain);
  const std::string spec = WriteSpec(service.folder(), "spread.json", LongExperiment(6, 200));
  const std::string job = ClientJson({"submit", spec, "--spread", "--daemon", "d1"}, domain)["job"];
  StatusUntil(job, domain, [](const json& status) {
    const std::string message = status["message"].get<std::string>();
    return message.find("on d3: queued") != std::string::npos ||
           message.find("on d3: running") != std::string::npos;
  });
  d3.Kill();  // its part acknowledged and unfinished
  const json result = ClientJson({"wait", job, "--max-wait", "120"}, domain);
  EXPECT_EQ(result["status"], "done") << result.dump();
  EXPECT_EQ(WithoutTimes(result), WithoutTimes(RunInProcess(spec)));
  EXPECT_NE(service.daemons[0].Log().find("runs here: daemon d3 is not alive"), std::string::npos)
      << service.daemons[0].Log();

  // d3 returns with its copy of the part still queued: the coordinator cancels it, and the
  // parent's result stays as it is.
  d3.Start(service.arguments);
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  json cancelled;
  while (Clock::now() < deadline && cancelled.empty()) {
    const json page = ClientJson({"list", "--status", "cancelled"}, domain);
    for (const json& row : page["jobs"])
      if (row["daemon"] == "d3") cancelled = row;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  EXPECT_FALSE(cancelled.empty()) << "d3's stale copy of the part was not cancelled";
  EXPECT_EQ(WithoutTimes(ClientJson({"result", job}, domain)), WithoutTimes(result));
}

TEST(SpreadExperiment, WithoutPeersItRunsHereAndMalformedPartsAreRefused) {
  DaemonProcess daemon;
  daemon.Start({"--runs-per-unit", "4"});
  const std::uint32_t domain = daemon.domain();
  const std::string spec = WriteSpec(daemon.folder(), "spread.json", LongExperiment(7, 12));
  const std::string job = ClientJson({"submit", spec, "--spread"}, domain)["job"];
  const json result = ClientJson({"wait", job, "--max-wait", "120"}, domain);
  EXPECT_EQ(WithoutTimes(result), WithoutTimes(RunInProcess(spec)));
  EXPECT_EQ(ClientJson({"list"}, domain)["total"], 1);

  // What a hostile coordinator might send: each refused before any work, naming the field.
  const json unit = {{"bound_index", 0}, {"first_run", 0}, {"run_count", 4}};
  const auto part = [&](json units) {
    json body = LongExperiment(7, 12);
    body["placement"]["part"] = {{"job", "0123456789abcdef"}, {"coordinator", "x"},
                                 {"index", 0}, {"units", std::move(units)}};
    return body;
  };
  json beyond = part({{{"bound_index", 0}, {"first_run", 10}, {"run_count", 4}}});
  json twice = part({unit, unit});
  json foreign_row = part({{{"bound_index", 9}, {"first_run", 0}, {"run_count", 1}}});
  json huge = part(json::array());
  for (int i = 0; i < 100001; ++i) huge["placement"]["part"]["units"].push_back(unit);
  json both = part({unit});
  both["placement"]["spread"] = true;
  const std::vector<std::pair<json, std::string>> cases = {
      {beyond, "placement.part.units[0].run_count"},
      {twice, "placement.part.units[1]"},
      {foreign_row, "placement.part.units[0].bound_index"},
      {huge, "placement.part.units"},
      {both, "placement.part"}};
  for (const auto& [body, field] : cases) {
    const DaemonProcess::Reply reply = daemon.Call("submit", body.dump());
    EXPECT_EQ(reply.status, static_cast<int>(transport::ReplyStatus::kInvalidRequest)) << field;
    EXPECT_EQ(reply.error.substr(0, field.size() + 1), field + ":") << reply.error;
  }
  EXPECT_EQ(ClientJson({"list"}, domain)["total"], 1);
}

}  // namespace
}  // namespace foid::testing
