// The real foidd with its database on a small tmpfs that a ballast file fills to the last byte
// (a real ENOSPC from the kernel): submits are refused with the cause, reads go on, a job whose
// units end meanwhile keeps their results in memory, and once the ballast is removed foidd
// carries on by itself, with nothing lost. The recovery times are printed, not asserted.

#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/server/daemon_harness.h"
#include "tests/support/small_disk.h"
#include "tests/support/wait_until.h"

namespace foid::testing {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// Room for the store, its WAL and a few jobs; the ballast takes the rest.
constexpr long long kDiskBytes = 16 << 20;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

class DaemonDiskFull : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!disk_.mounted()) {
      if (test_support::RunningOnCi()) FAIL() << disk_.refusal();
      GTEST_SKIP() << disk_.refusal();
    }
    daemon_.UseDatabase(disk_.File("foid.sqlite"));
  }

  ProgramRun Submit(const std::string& spec_path, const std::string& request_id) {
    return RunClient({"submit", spec_path, "--json", "--request-id", request_id},
                     daemon_.domain());
  }
  json Status(const std::string& job) {
    return daemon_.Call("status", json{{"job", job}}.dump()).body;
  }
  // Until `done` holds (a generous deadline against hangs, not a timing).
  static bool WaitFor(const std::function<bool()>& done) {
    return test_support::WaitUntil(Clock::now() + std::chrono::seconds(120), done);
  }
  bool WaitForState(const std::string& job, const std::string& state) {
    return WaitFor([&] { return Status(job)["state"] == state; });
  }
  void FillDisk() { ASSERT_GT(test_support::FillToTheEdge(ballast_), 0); }
  void FreeDisk() { std::filesystem::remove(ballast_); }

  test_support::TempDirectory disk_folder_{"foidd-disk-full"};
  test_support::SmallDisk disk_{disk_folder_.path() / "disk", kDiskBytes};
  std::string ballast_ = disk_.File("ballast");
  // After the disk: foidd is stopped before the disk goes.
  DaemonProcess daemon_;
};

// A simulate spec whose stored form cannot fit in what the store already holds: SQLite writes
// a small job into free pages of the file and space its WAL already has, so a small submit
// can still be stored on a disk with no byte left (seen: such a submit accepted). Its input,
// `samples` pseudo-random values of 17 significant digits, compresses to about 7 bytes each.
json SpecTooBigForTheSlack(int samples) {
  json spec = ReadExample("simulate_alpha_0.9.json");
  std::mt19937_64 generator(7);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<double> u(static_cast<std::size_t>(samples));
  for (double& sample : u) sample = value(generator);
  spec["samples"] = samples;
  spec["input"] = {{"samples", u}};
  return spec;
}

constexpr int kBigSpecSamples = 120'000;

long long FileBytes(const std::string& path) {
  std::error_code error;
  const auto bytes = std::filesystem::file_size(path, error);
  return error ? 0 : static_cast<long long>(bytes);
}

TEST_F(DaemonDiskFull, SubmitsAreRefusedNamingTheCauseReadsGoOnAndSubmitsSucceedOnceFreed) {
  daemon_.Start();
  const std::string spec =
      WriteSpec(daemon_.folder(), "simulate.json", ReadExample("simulate_alpha_0.9.json"));
  const std::string big_spec =
      WriteSpec(daemon_.folder(), "big_simulate.json", SpecTooBigForTheSlack(kBigSpecSamples));
  const ProgramRun first = Submit(spec, "before-the-full-disk");
  ASSERT_EQ(first.exit_code, 0) << first.out;
  const std::string job = json::parse(first.out)["job"];
  ASSERT_TRUE(WaitForState(job, "done")) << daemon_.Log();
  const ProgramRun result = RunClient({"result", job, "--json"}, daemon_.domain());
  ASSERT_EQ(result.exit_code, 0);
  FillDisk();
  // The premise: the big spec's frame (≈ 7 bytes a sample) exceeds the file and its WAL
  // together, so no free page or WAL slack can take it.
  const long long slack_bound =
      FileBytes(daemon_.database()) + FileBytes(daemon_.database() + "-wal");
  ASSERT_GT(7LL * kBigSpecSamples, slack_bound) << "make the big spec bigger";
  const ProgramRun refused = Submit(big_spec, "during-the-full-disk");
  ASSERT_EQ(refused.exit_code, 3) << refused.out;  // docs/client.md: an I/O failure
  const std::string rule = json::parse(refused.out)["error"]["rule"];
  EXPECT_EQ(rule.rfind("the job database's disk is full (" + daemon_.database() + "): ", 0), 0u)
      << rule;
  // Reads: health, status, result and a query are answered as before.
  const DaemonProcess::Reply health = daemon_.Call("health", "{}");
  ASSERT_EQ(health.status, 0);
  EXPECT_EQ(health.body["jobs"]["done"], 1);
  EXPECT_EQ(Status(job)["state"], "done");
  const ProgramRun result_again = RunClient({"result", job, "--json"}, daemon_.domain());
  ASSERT_EQ(result_again.exit_code, 0);
  EXPECT_EQ(json::parse(result_again.out), json::parse(result.out));
  EXPECT_EQ(daemon_.Call("list", "{}").body["total"], 1);  // nothing of the refused submit
  const ProgramRun queried =
      RunClient({"query", "--where", "kind=simulate", "--json"}, daemon_.domain());
  ASSERT_EQ(queried.exit_code, 0) << queried.out;
  EXPECT_EQ(json::parse(queried.out)["total"], 1) << queried.out;

  FreeDisk();
  const Clock::time_point freed = Clock::now();
  const ProgramRun accepted = Submit(big_spec, "during-the-full-disk");  // the client's retry
  const double submit_seconds = SecondsSince(freed);
  ASSERT_EQ(accepted.exit_code, 0) << accepted.out << daemon_.Log();
  EXPECT_FALSE(json::parse(accepted.out)["duplicate"].get<bool>());
  const std::string later = json::parse(accepted.out)["job"];
  ASSERT_TRUE(WaitForState(later, "done")) << daemon_.Log();
  std::cout << "[ measured ] the retried submit was accepted " << submit_seconds
            << " s after the ballast was removed (one `foid submit` run, DDS discovery "
               "included)\n";
  const ProgramRun later_result = RunClient({"result", later, "--json"}, daemon_.domain());
  ASSERT_EQ(later_result.exit_code, 0);
  const ProgramRun in_process = RunClient({"run", big_spec, "--json"}, daemon_.domain());
  ASSERT_EQ(in_process.exit_code, 0);
  EXPECT_EQ(WithoutTimes(json::parse(later_result.out)), WithoutTimes(json::parse(in_process.out)));
  EXPECT_EQ(daemon_.Stop(), 0);
}

// CVODE runs of `samples` samples, 2 power bounds: with --runs-per-unit 10 and 10 runs, one
// unit per bound, each a few seconds long (≈ 15 µs a sample here, longer on a slower machine).
json TwoUnitExperiment() {
  json spec = ReadExample("paper_experiment_alpha_0.9.json");
  spec["simulation"]["method"] = "cvode";
  spec["samples"] = 20000;
  spec["experiment"] = {{"runs", 10}, {"seed", 5}, {"power_bounds", {10, 1000}}};
  return spec;
}

TEST_F(DaemonDiskFull, UnitsThatEndWhileTheDiskIsFullAreStoredOnceSpaceIsFreed) {
  daemon_.Start({"--runs-per-unit", "10"});
  const std::string spec = WriteSpec(daemon_.folder(), "experiment.json", TwoUnitExperiment());
  const ProgramRun submitted = Submit(spec, "the-experiment");
  ASSERT_EQ(submitted.exit_code, 0) << submitted.out;
  const std::string job = json::parse(submitted.out)["job"];
  ASSERT_EQ(json::parse(submitted.out)["units"], 2);
  // Both units claimed (their claims are committed before their workers start): the next
  // writes of this job are the units' ends.
  ASSERT_TRUE(WaitFor([&] { return daemon_.Call("health", "{}").body["workers"]["busy"] == 2; }))
      << daemon_.Log();
  FillDisk();
  const std::string kept = "results of units that end are kept in memory";
  ASSERT_TRUE(WaitFor([&] { return daemon_.Log().find(kept) != std::string::npos; }))
      << "no unit ended while the disk was full (did the job end before the ballast was in "
         "place?)\n"
      << daemon_.Log();
  // Both units end on the full disk; the job stays running, its units' results in memory.
  ASSERT_TRUE(WaitFor([&] { return daemon_.Call("health", "{}").body["workers"]["busy"] == 0; }));
  json status = Status(job);
  EXPECT_EQ(status["state"], "running") << status.dump();
  EXPECT_EQ(daemon_.Call("health", "{}").body["jobs"]["running"], 1);

  FreeDisk();
  const Clock::time_point freed = Clock::now();
  ASSERT_TRUE(WaitForState(job, "done")) << daemon_.Log();
  const double recovery_seconds = SecondsSince(freed);
  std::cout << "[ measured ] the job was done " << recovery_seconds
            << " s after the ballast was removed (status polled every 20 ms)\n";
  // Logged at the end of the pass that stored the job, which may be after its status says so.
  const std::string again = "the job database takes writes again, after";
  EXPECT_TRUE(WaitFor([&] { return daemon_.Log().find(again) != std::string::npos; }))
      << daemon_.Log();
  const std::string log = daemon_.Log();
  // One line for the spell, however many retries it took.
  EXPECT_EQ(log.find(kept), log.rfind(kept)) << log;

  const ProgramRun result = RunClient({"result", job, "--json"}, daemon_.domain());
  ASSERT_EQ(result.exit_code, 0) << result.out;
  const ProgramRun in_process = RunProgram({FOID_CLI, "run", spec, "--json"});
  ASSERT_EQ(in_process.exit_code, 0);
  EXPECT_EQ(WithoutTimes(json::parse(result.out)), WithoutTimes(json::parse(in_process.out)));
  const json health = daemon_.Call("health", "{}").body;
  EXPECT_EQ(health["jobs"]["running"], 0);
  EXPECT_EQ(health["jobs"]["done"], 1);
  EXPECT_EQ(daemon_.Stop(), 0);
}

}  // namespace
}  // namespace foid::testing
