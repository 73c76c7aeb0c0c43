// Faults injected through real paths, against the real foidd: a store that another
// connection holds locked past SQLite's busy timeout, a row that a trigger refuses to let
// change, a stored spec overwritten with text that is not JSON, a worker program that exits at
// once. In each the daemon keeps serving, no unit is left running without a worker, and every
// job ends with its result or with a reason.

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "server/store/sqlite_database.h"
#include "server/store/transaction.h"
#include "tests/server/daemon_harness.h"
#include "tests/support/wait_until.h"

namespace foid::testing {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// CVODE runs of `samples` samples (≈ 15 µs a sample here), 2 power bounds.
json SmallExperiment(int runs, int samples) {
  json spec = ReadExample("paper_experiment_alpha_0.9.json");
  spec["simulation"]["method"] = "cvode";
  spec["samples"] = samples;
  spec["experiment"] = {{"runs", runs}, {"seed", 5}, {"power_bounds", {10, 1000}}};
  return spec;
}

json RunInProcess(const std::string& spec_path) {
  const ProgramRun run = RunProgram({FOID_CLI, "run", spec_path, "--json"});
  EXPECT_EQ(run.exit_code, 0);
  return json::parse(run.out);
}

std::string Submit(const DaemonProcess& daemon, const std::string& path) {
  const ProgramRun submitted = RunClient({"submit", path, "--json"}, daemon.domain());
  EXPECT_EQ(submitted.exit_code, 0) << submitted.out;
  return json::parse(submitted.out)["job"].get<std::string>();
}

json Status(DaemonProcess& daemon, const std::string& job) {
  return daemon.Call("status", json{{"job", job}}.dump()).body;
}

// Polls until the job's state is `state` (a generous deadline against hangs, not a timing).
bool WaitForState(DaemonProcess& daemon, const std::string& job, const std::string& state,
                  std::chrono::seconds deadline = std::chrono::seconds(120)) {
  return test_support::WaitUntil(Clock::now() + deadline,
                                 [&] { return Status(daemon, job)["state"] == state; });
}

TEST(DaemonFaults, UnitsThatEndWhileTheStoreIsLockedAreRecordedOnceItIsFree) {
  DaemonProcess daemon;
  // 8 units of 10 runs of 2000 samples (≈ 0.3 s a unit here, and as much longer as a machine is
  // slower): both workers are inside a unit nearly all the time, so units are running when the
  // lock is taken, and they end while it is held. Units of one short run would leave both
  // workers idle between claims often enough to fail on a loaded machine.
  daemon.Start({"--runs-per-unit", "10"});
  const std::string path =
      WriteSpec(daemon.folder(), "experiment.json", SmallExperiment(40, 2000));
  const std::string job = Submit(daemon, path);
  ASSERT_TRUE(WaitForState(daemon, job, "running"));
  {
    // A write lock held for longer than twice foidd's 5 s busy timeout (a pass of its
    // scheduler first claims units for idle workers, then records outcomes, and each waits
    // that long): the units that end meanwhile cannot be recorded, and nothing new can be
    // claimed.
    store::SqliteDatabase database = store::SqliteDatabase::Open(daemon.database());
    store::Transaction lock(database);
    std::this_thread::sleep_for(std::chrono::seconds(11));  // the fault itself, not a wait for one
  }
  const ProgramRun waited =
      RunClient({"wait", job, "--json", "--max-wait", "120"}, daemon.domain());
  ASSERT_EQ(waited.exit_code, 0) << waited.out << daemon.Log();
  EXPECT_EQ(WithoutTimes(json::parse(waited.out)), WithoutTimes(RunInProcess(path)));
  EXPECT_NE(daemon.Log().find("(retried)"), std::string::npos) << daemon.Log();
  const json health = daemon.Call("health", "{}").body;
  EXPECT_EQ(health["jobs"]["running"], 0);
  EXPECT_EQ(health["workers"]["busy"], 0);
}

TEST(DaemonFaults, AJobWhoseRowCannotBeWrittenDoesNotStopTheStart) {
  DaemonProcess daemon;
  daemon.Start();
  const std::string path =
      WriteSpec(daemon.folder(), "simulate.json", ReadExample("simulate_alpha_0.9.json"));
  const std::string stuck = Submit(daemon, path);
  const std::string fine = Submit(daemon, path);
  ASSERT_TRUE(WaitForState(daemon, stuck, "done"));
  ASSERT_TRUE(WaitForState(daemon, fine, "done"));
  ASSERT_EQ(daemon.Stop(), 0);
  {
    // As if foidd had died after the last unit of each and before its result: both must be
    // finished at the next start, and one of them cannot be (a trigger refuses its update).
    // Finish removed the unit (a simulation has one) and its output; a done unit row is made
    // again, and the result's pieces stand in for its output (its job and timing are replaced
    // when the result is assembled again).
    store::SqliteDatabase database = store::SqliteDatabase::Open(daemon.database());
    database.Execute("UPDATE jobs SET state = 1, finished_at = NULL; "
                     "INSERT INTO job_units (job_id, unit_index, job_seq, state, payload) "
                     "SELECT id, 0, seq, 2, '{}' FROM jobs; "
                     "UPDATE document_pieces SET document = 0 WHERE document = -1; "
                     "CREATE TRIGGER refuse BEFORE UPDATE ON jobs WHEN OLD.id = '" + stuck +
                     "' BEGIN SELECT RAISE(ABORT, 'refused by the test'); END;");
  }
  daemon.Start();  // throws if foidd exits at start-up
  ASSERT_TRUE(WaitForState(daemon, fine, "done"));
  EXPECT_EQ(Status(daemon, stuck)["state"], "running");
  EXPECT_NE(daemon.Log().find("could not finish job " + stuck), std::string::npos) << daemon.Log();
  // Once the row may change again, the running daemon finishes it.
  store::SqliteDatabase::Open(daemon.database()).Execute("DROP TRIGGER refuse");
  ASSERT_TRUE(WaitForState(daemon, stuck, "done"));
  const ProgramRun result = RunClient({"result", stuck, "--json"}, daemon.domain());
  ASSERT_EQ(result.exit_code, 0);
  EXPECT_EQ(WithoutTimes(json::parse(result.out)), WithoutTimes(RunInProcess(path)));
}

TEST(DaemonFaults, ACorruptStoredSpecFailsOnlyItsJob) {
  DaemonProcess daemon;
  daemon.Start();
  const std::string path =
      WriteSpec(daemon.folder(), "simulate.json", ReadExample("simulate_alpha_0.9.json"));
  const std::string first = Submit(daemon, path);
  const std::string second = Submit(daemon, path);
  // Both done before the stop: a first job still running when foidd stops is interrupted, and
  // what the restart then does with it is another test's (DaemonKill); here only its stored
  // spec differs between the two runs.
  ASSERT_TRUE(WaitForState(daemon, first, "done"));
  ASSERT_TRUE(WaitForState(daemon, second, "done"));
  ASSERT_EQ(daemon.Stop(), 0);
  // Back to queued, its unit row made again (a finished job keeps none); the task that joins
  // the broken spec and the unit is not JSON, whatever the unit's payload.
  store::SqliteDatabase::Open(daemon.database())
      .Execute("UPDATE jobs SET state = 0, finished_at = NULL, units_done = 0, spec = "
               "'{\"kind\": \"simulate\", broken' WHERE id = '" + first + "'; "
               "INSERT INTO job_units (job_id, unit_index, job_seq, state, payload) "
               "SELECT id, 0, seq, 0, '{}' FROM jobs WHERE id = '" + first + "';");
  daemon.Start();
  ASSERT_TRUE(WaitForState(daemon, first, "failed")) << daemon.Log();
  const json status = Status(daemon, first);
  EXPECT_EQ(status["error"]["field"], "task") << status.dump();
  EXPECT_EQ(status["error"]["rule"], "must be valid JSON") << status.dump();
  // The daemon serves on, and runs the next job.
  const std::string third = Submit(daemon, path);
  ASSERT_TRUE(WaitForState(daemon, third, "done"));
}

TEST(DaemonFaults, AWorkerThatExitsAtOnceFailsTheJobAndTheDaemonServesOn) {
  DaemonProcess daemon;
  const std::string worker = (daemon.folder() / "exiting-worker").string();
  std::ofstream(worker) << "#!/bin/sh\nexit 1\n";
  ASSERT_EQ(chmod(worker.c_str(), 0755), 0);
  daemon.Start({"--worker-executable", worker});  // the last --worker-executable wins
  const std::string path =
      WriteSpec(daemon.folder(), "simulate.json", ReadExample("simulate_alpha_0.9.json"));
  const std::string job = Submit(daemon, path);
  ASSERT_TRUE(WaitForState(daemon, job, "failed")) << daemon.Log();
  const json status = Status(daemon, job);
  EXPECT_EQ(status["error"]["field"], "worker");
  EXPECT_NE(status["error"]["rule"].get<std::string>().find("worker exited with status 1"),
            std::string::npos)
      << status.dump();
  const json health = daemon.Call("health", "{}").body;
  EXPECT_EQ(health["jobs"]["failed"], 1);
  EXPECT_EQ(health["jobs"]["running"], 0);
  EXPECT_EQ(daemon.Stop(), 0);
}

TEST(DaemonFaults, AFileThatIsNotAFoidDatabaseStopsTheStartWithExitCodeThree) {
  DaemonProcess daemon;
  std::ofstream(daemon.database()) << "not a database, just text that is long enough to look like a header";
  const ProgramRun run = RunProgram({FOIDD, "--db", daemon.database(), "--domain",
                                     std::to_string(daemon.domain()), "--worker-executable",
                                     FOID_WORKER});
  EXPECT_EQ(run.exit_code, 3);
}

// `--db` naming a directory: foidd cannot start (exit 3) and leaves no DIR.lock behind.
TEST(DaemonFaults, ADirectoryAsTheDatabaseStopsTheStartAndLeavesNoLockFile) {
  DaemonProcess daemon;
  const std::string folder = daemon.database() + ".d";
  std::filesystem::create_directory(folder);
  const ProgramRun run = RunProgram({FOIDD, "--db", folder, "--domain", std::to_string(daemon.domain()),
                                     "--worker-executable", FOID_WORKER});
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_FALSE(std::filesystem::exists(folder + ".lock"));
}

}  // namespace
}  // namespace foid::testing
