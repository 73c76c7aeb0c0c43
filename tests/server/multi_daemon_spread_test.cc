// One experiment spread over three foidd on one DDS domain (loopback), through the real
// `foid`: the coordinator keeps the parent job and hands parts to its peers, each stored where
// it runs; the merged table equals `foid run`'s; a part holder killed with SIGKILL costs
// nothing but time; the parent's time limit covers its parts; without peers a spread job runs locally; a malformed part is refused
// naming its field (docs/service.md "Several daemons").

#include <gtest/gtest.h>

#include "proto/reply_status.h"
#include "tests/server/multi_daemon_helpers.h"

namespace foid::testing {
namespace {

using nlohmann::json;

TEST(SpreadExperiment, PartsRunOnPeersAndTheMergedTableEqualsFoidRun) {
  ThreeDaemons service;
  const std::uint32_t domain = service.domain();
  WaitForPeers(LoopbackClient(domain), 3);
  const std::string spec = WriteSpec(service.folder(), "spread.json", LongExperiment(5, 200));
  const json submitted = ClientJson({"submit", spec, "--spread", "--daemon", "d1"}, domain);
  EXPECT_EQ(submitted["units"], 100);  // 2 bounds × 200 runs / 4 runs per unit
  const json result = ClientJson({"wait", submitted["job"], "--max-wait", "120"}, domain);
  EXPECT_EQ(result["daemon"], "d1");
  EXPECT_EQ(result["status"], "done") << result.dump();
  // One part on each peer, stored there as a job of its own; the parent on d1.
  EXPECT_EQ(ExperimentsByDaemon(LoopbackClient(domain)),
            (std::map<std::string, int>{{"d1", 1}, {"d2", 1}, {"d3", 1}}));
  // `list` shows the parent alone; with --parts each part names it, in JSON and in the table.
  const std::string job = submitted["job"];
  EXPECT_EQ(ClientJson({"list"}, domain)["total"], 1);
  const json all = ClientJson({"list", "--parts"}, domain);
  EXPECT_EQ(all["total"], 3);
  for (const json& row : all["jobs"])
    EXPECT_EQ(row["part_of"], row["daemon"] == "d1" ? json(nullptr) : json("d1:" + job)) << row;
  const ProgramRun table = RunClient({"list", "--parts"}, domain);
  std::size_t named = 0;
  for (std::size_t at = 0; (at = table.out.find("part of d1:" + job, at)) != std::string::npos; ++at)
    ++named;
  EXPECT_EQ(named, 2u) << table.out;
  EXPECT_EQ(WithoutTimes(result), WithoutTimes(RunInProcess(spec)));
}

TEST(SpreadExperiment, AKilledPartHolderCostsOnlyTime) {
  ThreeDaemons service;
  const std::uint32_t domain = service.domain();
  DaemonProcess& d3 = service.daemons[2];
  // d3 busy for far longer than the test: its part waits there, acknowledged, behind this job.
  const std::string busy = WriteSpec(service.folder(), "busy.json", BusyExperiment());
  ClientJson({"submit", busy, "--daemon", "d3"}, domain);
  WaitForPeers(LoopbackClient(domain), 3);
  const std::string spec = WriteSpec(service.folder(), "spread.json", LongExperiment(6, 200));
  const std::string job = ClientJson({"submit", spec, "--spread", "--daemon", "d1"}, domain)["job"];
  StatusUntil(LoopbackClient(domain), job,
              [](const json& status) { return PartWaitsOn(status, "d3"); });
  d3.Kill();  // its part acknowledged and unfinished
  const json result = ClientJson({"wait", job, "--max-wait", "120"}, domain);
  EXPECT_EQ(result["status"], "done") << result.dump();
  EXPECT_EQ(WithoutTimes(result), WithoutTimes(RunInProcess(spec)));
  EXPECT_NE(service.daemons[0].Log().find("runs here: daemon d3 is not alive"), std::string::npos)
      << service.daemons[0].Log();

  // d3 returns with its copy of the part still queued: the coordinator cancels it, and the
  // parent's result stays as it is.
  d3.Start(service.arguments);
  const json cancelled = CancelledJobOn(LoopbackClient(domain), "d3");
  EXPECT_FALSE(cancelled.empty()) << "d3's stale copy of the part was not cancelled";
  EXPECT_EQ(WithoutTimes(ClientJson({"result", job}, domain)), WithoutTimes(result));
}

// The parent's time limit covers its parts: d3 is busy, so its part waits there, queued, past
// the parent's limit; the parent fails naming the limit and that part, and d3's copy is
// cancelled. (Its own units and d2's part take well under a second: only the part can be late.)
TEST(SpreadExperiment, TheParentsTimeLimitCoversItsParts) {
  ThreeDaemons service;
  const std::uint32_t domain = service.domain();
  // d3's part must still wait behind this job when the parent's 5 s run out.
  const std::string busy = WriteSpec(service.folder(), "busy.json", BusyExperiment());
  ClientJson({"submit", busy, "--daemon", "d3"}, domain);
  WaitForPeers(LoopbackClient(domain), 3);
  json limited = LongExperiment(8, 24);
  limited["limits"] = {{"time_s", 5}};
  const std::string spec = WriteSpec(service.folder(), "limited.json", limited);
  const std::string job = ClientJson({"submit", spec, "--spread", "--daemon", "d1"}, domain)["job"];
  const ProgramRun waited = RunClient({"wait", job, "--max-wait", "60", "--json"}, domain);
  const json result = json::parse(waited.out, nullptr, /*allow_exceptions=*/false);
  EXPECT_EQ(result["status"], "failed") << waited.out;
  EXPECT_EQ(result["error"]["field"], "limits.time_s") << waited.out;
  EXPECT_NE(result["error"]["rule"].get<std::string>().find("on daemon d3 had not finished"),
            std::string::npos)
      << waited.out;
  const json cancelled = CancelledJobOn(LoopbackClient(domain), "d3");
  EXPECT_EQ(cancelled["part_of"], "d1:" + job) << cancelled.dump();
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
