// Three foidd on one DDS domain (loopback, each its own database and --daemon-id), reached
// through the real `foid`: jobs go to the least loaded daemon or the one named, list, query
// and health merge every daemon's replies, a result names the daemon that ran it; a daemon
// killed with SIGKILL leaves the service answering, loses nothing it acknowledged, and a
// request resubmitted elsewhere meanwhile is not run twice (docs/service.md "Several daemons").

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "proto/daemon_presence.h"
#include "tests/server/multi_daemon_helpers.h"
#include "tests/support/wait_until.h"

namespace foid::testing {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

json Simulation(int seed) {
  json spec = ReadExample("simulate_alpha_0.9.json");
  spec["noise_seed"] = seed;
  return spec;
}

// Waits until the announcements a fresh reader sees satisfy `ready` (10 s at most).
bool AnnouncementsBecome(std::uint32_t domain,
                         const std::function<bool(const std::vector<transport::DaemonEntry>&)>& ready) {
  transport::Participant participant(domain);
  transport::DaemonDirectory directory(participant);
  std::vector<transport::DaemonEntry> entries;
  if (test_support::WaitUntil(Clock::now() + std::chrono::seconds(10), [&] {
        entries = directory.Entries();
        return ready(entries);
      })) {
    return true;
  }
  for (const transport::DaemonEntry& entry : entries)
    std::printf("[ daemons  ] %s alive %d queued %d running %d\n", entry.announcement.id.c_str(),
                entry.alive, entry.announcement.queue_length, entry.announcement.running);
  return false;
}

int LoadOf(const std::vector<transport::DaemonEntry>& entries, const std::string& id) {
  for (const transport::DaemonEntry& entry : entries)
    if (entry.announcement.id == id && entry.alive)
      return entry.announcement.queue_length + entry.announcement.running;
  return -1;
}

TEST(MultiDaemon, ThreeDaemonsLookLikeOneService) {
  ThreeDaemons service;
  const std::uint32_t domain = service.domain();
  const json health = ClientJson({"health"}, domain);
  ASSERT_EQ(health["daemons"].size(), 3u) << health.dump();
  EXPECT_EQ(health["service"]["workers"]["total"], 6);
  std::set<std::string> ids;
  for (const json& daemon : health["daemons"]) ids.insert(daemon["daemon"]["id"].get<std::string>());
  EXPECT_EQ(ids, (std::set<std::string>{"d1", "d2", "d3"}));
  // Once their discovery settled (--peer-discovery), each daemon's announcement lists all three,
  // and a reader holding the three is done without waiting out a settle window (ten minutes).
  ASSERT_TRUE(AnnouncementsBecome(domain, [](const auto& entries) {
    const std::vector<std::string> all{"d1", "d2", "d3"};
    return entries.size() == 3 && std::all_of(entries.begin(), entries.end(), [&](const auto& e) {
             return e.alive && e.announcement.peers == all;
           });
  }));
  {
    transport::Participant reader(domain);
    transport::DaemonDirectory directory(reader);
    EXPECT_EQ(directory.WaitForDaemons(std::chrono::seconds(30), std::chrono::minutes(10)),
              transport::DaemonsFound::kComplete);
  }

  // d1 and d2 busy: the least loaded is d3, once their announcements say so.
  const std::string long_spec = WriteSpec(service.folder(), "long.json", BusyExperiment());
  const std::string long1 = ClientJson({"submit", long_spec, "--daemon", "d1"}, domain)["job"];
  const std::string long2 = ClientJson({"submit", long_spec, "--daemon", "d2"}, domain)["job"];
  ASSERT_TRUE(AnnouncementsBecome(domain, [](const auto& entries) {
    return LoadOf(entries, "d1") > 0 && LoadOf(entries, "d2") > 0 && LoadOf(entries, "d3") == 0;
  }));
  const std::string least_loaded =
      ClientJson({"submit", WriteSpec(service.folder(), "s0.json", Simulation(10))}, domain)["job"];
  EXPECT_EQ(ClientJson({"status", least_loaded}, domain)["daemon"], "d3");
  // cancel reaches the daemon holding the job, wherever it is (and frees d1 and d2).
  for (const std::string& job : {long1, long2}) {
    EXPECT_TRUE(ClientJson({"cancel", job}, domain)["cancelled"].get<bool>());
  }

  // One short job on each daemon: each result names where it ran and equals `foid run`'s.
  std::map<std::string, std::string> short_jobs;  // job → daemon
  for (int i = 1; i <= 3; ++i) {
    const std::string path = WriteSpec(service.folder(), "s" + std::to_string(i) + ".json", Simulation(i));
    const std::string daemon = "d" + std::to_string(i);
    short_jobs[ClientJson({"submit", path, "--daemon", daemon}, domain)["job"]] = daemon;
  }
  for (const auto& [job, daemon] : short_jobs) {
    const json result = ClientJson({"wait", job, "--max-wait", "60"}, domain);
    EXPECT_EQ(result["daemon"], daemon) << result.dump();
    EXPECT_EQ(result["job"], job);
  }
  const std::string path1 = (service.folder() / "s1.json").string();
  const ProgramRun run = RunProgram({FOID_CLI, "run", path1, "--json"});
  ASSERT_EQ(run.exit_code, 0);
  for (const auto& [job, daemon] : short_jobs) {
    if (daemon == "d1") {
      EXPECT_EQ(WithoutTimes(ClientJson({"result", job}, domain)), WithoutTimes(json::parse(run.out)));
    }
  }

  // list and query: every daemon's jobs in one page, newest first, each naming its daemon.
  const json all = ClientJson({"list", "--limit", "50"}, domain);
  EXPECT_EQ(all["total"], 6) << all.dump();
  ASSERT_EQ(all["jobs"].size(), 6u);
  std::multiset<std::string> daemons_of_rows;
  for (std::size_t i = 0; i < all["jobs"].size(); ++i) {
    daemons_of_rows.insert(all["jobs"][i]["daemon"].get<std::string>());
    if (i > 0) {
      EXPECT_GE(all["jobs"][i - 1]["created_at"], all["jobs"][i]["created_at"]);
    }
  }
  EXPECT_EQ(daemons_of_rows, (std::multiset<std::string>{"d1", "d1", "d2", "d2", "d3", "d3"}));
  const json page = ClientJson({"list", "--limit", "2", "--offset", "1"}, domain);
  ASSERT_EQ(page["jobs"].size(), 2u);
  EXPECT_EQ(page["jobs"][0]["job"], all["jobs"][1]["job"]);
  EXPECT_EQ(page["jobs"][1]["job"], all["jobs"][2]["job"]);
  EXPECT_EQ(page["total"], 6);
  const json experiments = ClientJson({"query", "--kind", "experiment"}, domain);
  EXPECT_EQ(experiments["total"], 2) << experiments.dump();

  const ProgramRun text = RunClient({"health"}, domain);
  EXPECT_NE(text.out.find("service    3 daemons"), std::string::npos) << text.out;

  // A clean stop withdraws d3: a reader that knew it sees it disposed at once, not after a lease.
  transport::Participant observer(domain);
  transport::DaemonDirectory directory(observer);
  ASSERT_NE(directory.WaitForDaemons(std::chrono::seconds(10)), transport::DaemonsFound::kNone);
  ASSERT_EQ(service.daemons[2].Stop(), 0);
  // 5 s, the shutdown's own time included: far less than a lease would take to lapse.
  EXPECT_TRUE(test_support::WaitUntil(Clock::now() + std::chrono::seconds(5), [&] {
    const std::vector<transport::DaemonEntry> entries = directory.Entries();
    return std::any_of(entries.begin(), entries.end(), [](const transport::DaemonEntry& entry) {
      return entry.announcement.id == "d3" && !entry.alive && entry.withdrawn;
    });
  }));
}

TEST(MultiDaemon, AKilledDaemonLosesNothingAndAResubmittedRequestRunsOnce) {
  ThreeDaemons service;
  const std::uint32_t domain = service.domain();
  DaemonProcess& d2 = service.daemons[1];
  const std::string spec_a = WriteSpec(service.folder(), "a.json", LongExperiment(2));
  const std::string spec_b = WriteSpec(service.folder(), "b.json", LongExperiment(3));
  const std::string request = "00000000-0000-4000-8000-000000000012";
  // A and B wait behind a job that outlasts the test, so the kill finds them unfinished on any
  // machine; it is cancelled once d2 is back.
  const std::string busy_spec = WriteSpec(service.folder(), "busy.json", BusyExperiment());
  const std::string busy = ClientJson({"submit", busy_spec, "--daemon", "d2"}, domain)["job"];
  const json acknowledged_a =
      ClientJson({"submit", spec_a, "--daemon", "d2", "--request-id", request}, domain);
  const std::string job_b = ClientJson({"submit", spec_b, "--daemon", "d2"}, domain)["job"];
  // A reader that knew d2 alive before the kill sees DDS liveliness drop it.
  transport::Participant observer(domain);
  transport::DaemonDirectory directory(observer);
  ASSERT_NE(directory.WaitForDaemons(std::chrono::seconds(10)), transport::DaemonsFound::kNone);
  ASSERT_TRUE(test_support::WaitUntil(Clock::now() + std::chrono::seconds(10),  // its announcement
                                      [&] { return LoadOf(directory.Entries(), "d2") > 0; }));
  const auto killed_at = Clock::now();
  d2.Kill();  // mid-run: A and B acknowledged, neither finished
  ASSERT_TRUE(test_support::WaitUntil(killed_at + std::chrono::seconds(20), [&] {
    bool lapsed = false;
    for (const transport::DaemonEntry& entry : directory.Entries())
      if (entry.announcement.id == "d2" && !entry.alive) {
        EXPECT_FALSE(entry.withdrawn);  // NOT_ALIVE_NO_WRITERS: it did not withdraw
        lapsed = true;
      }
    return lapsed;
  }));
  std::printf("[ lease    ] d2 not alive %.1f s after SIGKILL\n",
              std::chrono::duration<double>(Clock::now() - killed_at).count());

  // The others keep answering: the merged list holds d1's and d3's jobs (none).
  const json during = ClientJson({"list"}, domain);
  EXPECT_EQ(during["total"], 0) << during.dump();
  EXPECT_EQ(ClientJson({"health"}, domain)["daemons"].size(), 2u);

  // The client resubmits request A elsewhere; d2 returns and finds d1 holding it.
  const json resubmitted =
      ClientJson({"submit", spec_a, "--daemon", "d1", "--request-id", request}, domain);
  EXPECT_FALSE(resubmitted["duplicate"].get<bool>());
  d2.Start(service.arguments);

  const json superseded = ClientJson({"status", acknowledged_a["job"]}, domain);
  EXPECT_EQ(superseded["daemon"], "d2");
  EXPECT_EQ(superseded["state"], "cancelled") << superseded.dump();
  EXPECT_NE(superseded["message"].get<std::string>().find(resubmitted["job"].get<std::string>()),
            std::string::npos) << superseded.dump();
  const std::string busy_state = ClientJson({"status", busy}, domain)["state"];
  EXPECT_TRUE(busy_state == "queued" || busy_state == "running") << busy_state;  // re-queued
  EXPECT_EQ(ClientJson({"cancel", busy}, domain)["state"], "cancelled");
  // Nothing acknowledged is lost: B finishes on d2, A once, on d1, with `foid run`'s numbers.
  const json result_b = ClientJson({"wait", job_b, "--max-wait", "120"}, domain);
  EXPECT_EQ(result_b["daemon"], "d2");
  const json result_a = ClientJson({"wait", resubmitted["job"], "--max-wait", "120"}, domain);
  EXPECT_EQ(result_a["daemon"], "d1");
  const ProgramRun run = RunProgram({FOID_CLI, "run", spec_b, "--json"});
  ASSERT_EQ(run.exit_code, 0);
  EXPECT_EQ(WithoutTimes(result_b), WithoutTimes(json::parse(run.out)));
  const json done = ClientJson({"list", "--status", "done"}, domain);
  EXPECT_EQ(done["total"], 2) << done.dump();
}

}  // namespace
}  // namespace foid::testing
