// foidd killed with SIGKILL at random moments while 4 clients submit jobs, and restarted each
// time: every acknowledged job ends done exactly once, with the numbers `foid run` gives, and
// the SQLite file passes PRAGMA integrity_check. CI runs 20 jobs and 3 kills; the full
// setting is FOID_KILL_JOBS=200 FOID_KILL_COUNT=20 (docs/limits-and-faults.md "A daemon killed").

#include <cstdlib>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "server/store/sqlite_database.h"
#include "server/store/sqlite_statement.h"
#include "tests/server/daemon_harness.h"

namespace foid::testing {
namespace {

using nlohmann::json;

int EnvironmentInt(const char* name, int fallback) {
  const char* text = std::getenv(name);
  return text != nullptr && *text != '\0' ? std::atoi(text) : fallback;
}

// A few distinct specs, so that each needs one `foid run`: simulations, and experiments of
// several units (so that kills land between units of a job).
json SpecNumber(int index) {
  if (index % 2 == 0) {
    json spec = ReadExample("simulate_alpha_0.9.json");
    spec["noise_seed"] = 100 + index;
    return spec;
  }
  json spec = ReadExample("paper_experiment_alpha_0.9.json");
  spec["simulation"]["method"] = "exact";
  spec["experiment"] = {{"runs", 6}, {"seed", index}, {"power_bounds", {10, 1000}}};
  return spec;
}

constexpr int kDistinctSpecs = 6;
constexpr int kClients = 4;

TEST(DaemonKill, EveryAcknowledgedJobEndsDoneOnceThroughRandomKills) {
  const int job_count = EnvironmentInt("FOID_KILL_JOBS", 20);
  const int kill_count = EnvironmentInt("FOID_KILL_COUNT", 3);
  DaemonProcess daemon;
  const std::vector<std::string> daemon_arguments = {"--runs-per-unit", "2"};
  daemon.Start(daemon_arguments);
  std::vector<std::string> spec_paths;
  for (int index = 0; index < kDistinctSpecs; ++index)
    spec_paths.push_back(WriteSpec(daemon.folder(), "spec" + std::to_string(index) + ".json",
                                   SpecNumber(index)));

  // Each client submits its share with a fixed request id per job and resends it (same id)
  // until the daemon acknowledges: the id makes a resend after a kill idempotent.
  std::mutex mutex;
  std::map<std::string, std::pair<std::string, int>> acknowledged;  // request id → (job, spec)
  int resends = 0;
  std::vector<std::thread> clients;
  for (int client = 0; client < kClients; ++client) {
    clients.emplace_back([&, client] {
      for (int job = client; job < job_count; job += kClients) {
        const std::string request_id = "00000000-0000-4000-8000-" + std::to_string(100000000000 + job);
        const int spec = job % kDistinctSpecs;
        for (int attempt = 0; attempt < 200; ++attempt) {
          const ProgramRun run = RunClient({"submit", spec_paths[spec], "--request-id", request_id,
                                            "--json", "--timeout", "3"},
                                           daemon.domain());
          if (run.exit_code == 0) {
            std::lock_guard lock(mutex);
            acknowledged[request_id] = {json::parse(run.out)["job"].get<std::string>(), spec};
            break;
          }
          std::lock_guard lock(mutex);
          ++resends;
        }
      }
    });
  }
  std::mt19937 random(20261215);
  std::uniform_int_distribution<int> pause_ms(300, 2500);
  for (int kill = 0; kill < kill_count; ++kill) {
    // The kills' random moments are what this test varies: a sleep, not a wait for something.
    std::this_thread::sleep_for(std::chrono::milliseconds(pause_ms(random)));
    daemon.Kill();
    daemon.Start(daemon_arguments);
  }
  for (std::thread& client : clients) client.join();
  ASSERT_EQ(acknowledged.size(), static_cast<std::size_t>(job_count));

  std::vector<json> expected;
  for (const std::string& path : spec_paths) {
    const ProgramRun run = RunProgram({FOID_CLI, "run", path, "--json"});
    ASSERT_EQ(run.exit_code, 0);
    expected.push_back(WithoutTimes(json::parse(run.out)));
  }
  std::set<std::string> jobs;
  int restarted_jobs = 0;
  for (const auto& [request_id, job] : acknowledged) {
    jobs.insert(job.first);
    if (daemon.Call("status", json{{"job", job.first}}.dump()).body.value("attempts", 0) > 1)
      ++restarted_jobs;
    const ProgramRun waited =
        RunClient({"wait", job.first, "--json", "--max-wait", "300"}, daemon.domain());
    ASSERT_EQ(waited.exit_code, 0) << job.first << daemon.Log();
    EXPECT_EQ(WithoutTimes(json::parse(waited.out)), expected[job.second]) << job.first;
  }
  EXPECT_EQ(jobs.size(), acknowledged.size());  // one job per request id
  std::printf("[ kills    ] %d jobs, %d kills: %d submits resent, %d jobs re-run after a kill\n",
              job_count, kill_count, resends, restarted_jobs);
  // Exactly once: the store holds no job but these, each done.
  const json health = daemon.Call("health", "{}").body;
  EXPECT_EQ(health["jobs"]["done"], job_count) << health.dump();
  EXPECT_EQ(health["jobs"]["queued"], 0);
  EXPECT_EQ(health["jobs"]["running"], 0);
  ASSERT_EQ(daemon.Stop(), 0);
  store::SqliteDatabase database = store::SqliteDatabase::Open(daemon.database());
  store::Statement integrity(database, "PRAGMA integrity_check");
  ASSERT_TRUE(integrity.Step());
  EXPECT_EQ(integrity.ColumnText(0), "ok");
}

}  // namespace
}  // namespace foid::testing
