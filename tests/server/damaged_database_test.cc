// The real foidd's database after a power cut and after damage. A copy of a live database
// (the file and its WAL, taken while foidd runs) with its WAL cut at random offsets stands for
// a power cut mid-write: each such copy must open, pass quick_check and hold a prefix of the
// acknowledged jobs, each whole (SQLite keeps exactly the transactions whose commit frame is
// wholly in the WAL). A copy with a page overwritten must stop foidd at start with the advice
// and exit code 5, nothing written.

#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "server/store/database_check.h"
#include "server/store/job_rows.h"
#include "server/store/job_store.h"
#include "server/store/sqlite_database.h"
#include "server/store/sqlite_statement.h"
#include "server/store/transaction.h"
#include "tests/server/daemon_harness.h"
#include "tests/store/store_test_support.h"

namespace foid::testing {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr int kSubmits = 12;
constexpr int kCutsPerCopy = 8;

std::string Submit(const DaemonProcess& daemon, const std::string& spec,
                   const std::string& request_id) {
  const ProgramRun submitted =
      RunClient({"submit", spec, "--json", "--request-id", request_id}, daemon.domain());
  EXPECT_EQ(submitted.exit_code, 0) << submitted.out;
  return json::parse(submitted.out)["job"].get<std::string>();
}

// The database and its WAL as they are on disk while foidd runs. The write lock, held for the
// copy, keeps a commit from landing half-way through it; a checkpoint cannot reset the WAL
// without that lock either.
void CopyLiveDatabase(const std::string& database, const fs::path& into) {
  store::SqliteDatabase connection = store::SqliteDatabase::Open(database);
  store::Transaction hold(connection);
  fs::create_directories(into);
  fs::copy_file(database, into / "foid.sqlite");
  fs::copy_file(database + "-wal", into / "foid.sqlite-wal");
}

struct StoredJob {
  std::string request_id;
  std::string spec_json;
  int units_total = 0;
  int units_stored = 0;
  bool finished = false;  // done, failed or cancelled: its units are removed with it
};

// Every job in submission order, with the number of its unit rows.
std::vector<StoredJob> StoredJobs(const std::string& database) {
  store::SqliteDatabase connection = store::SqliteDatabase::OpenReadOnly(database);
  store::Statement select(connection,
                          "SELECT request_id, spec, units_total, (SELECT count(*) FROM job_units "
                          "WHERE job_id = jobs.id), state FROM jobs ORDER BY seq");
  std::vector<StoredJob> jobs;
  while (select.Step())
    jobs.push_back({select.ColumnText(0), store::StoredSpec(select, 1), select.ColumnInt(2),
                    select.ColumnInt(3), store::IsTerminal(store::StoredState(select, 4))});
  return jobs;
}

// A copy of the pair with its WAL cut to `wal_bytes`, opened as foidd opens it: the start-up
// check, then the store (which migrates a copy cut before its schema was committed).
std::vector<StoredJob> OpenCut(const fs::path& live, const fs::path& cut, std::uintmax_t wal_bytes) {
  fs::create_directories(cut);
  fs::copy_file(live / "foid.sqlite", cut / "foid.sqlite", fs::copy_options::overwrite_existing);
  fs::copy_file(live / "foid.sqlite-wal", cut / "foid.sqlite-wal",
                fs::copy_options::overwrite_existing);
  fs::resize_file(cut / "foid.sqlite-wal", wal_bytes);
  const std::string database = (cut / "foid.sqlite").string();
  store::CheckDatabaseAtStart(database);
  store::JobStore::Open(database);
  return StoredJobs(database);
}

TEST(DamagedDatabase, ACopyWithItsWalCutAnywhereHoldsAPrefixOfTheAcknowledgedJobs) {
  DaemonProcess daemon;
  daemon.Start();
  const json spec_document = ReadExample("simulate_alpha_0.9.json");
  const std::string spec = WriteSpec(daemon.folder(), "simulate.json", spec_document);
  std::vector<std::string> acknowledged;
  for (int submit = 0; submit < kSubmits; ++submit) {
    acknowledged.push_back("acknowledged-" + std::to_string(submit));
    Submit(daemon, spec, acknowledged.back());
  }
  const fs::path live = daemon.folder() / "live-copy";
  CopyLiveDatabase(daemon.database(), live);

  // Every acknowledged job is in the WAL, not yet checkpointed into the file: cutting the WAL
  // is then a test of what the cut keeps.
  const std::uintmax_t wal_bytes = fs::file_size(live / "foid.sqlite-wal");
  const std::vector<StoredJob> without_wal = OpenCut(live, daemon.folder() / "cut-at-0", 0);
  ASSERT_TRUE(without_wal.empty()) << without_wal.size() << " jobs were checkpointed already";
  const std::vector<StoredJob> whole = OpenCut(live, daemon.folder() / "uncut", wal_bytes);
  ASSERT_EQ(whole.size(), acknowledged.size());

  std::mt19937_64 random(30);
  std::uniform_int_distribution<std::uintmax_t> offset(1, wal_bytes - 1);
  std::vector<std::uintmax_t> cuts;
  for (int cut = 0; cut < kCutsPerCopy; ++cut) cuts.push_back(offset(random));
  std::sort(cuts.begin(), cuts.end());
  std::size_t kept_before = 0;
  for (const std::uintmax_t cut : cuts) {
    SCOPED_TRACE("WAL cut at " + std::to_string(cut) + " of " + std::to_string(wal_bytes));
    const std::vector<StoredJob> jobs =
        OpenCut(live, daemon.folder() / ("cut-at-" + std::to_string(cut)), cut);
    ASSERT_LE(jobs.size(), acknowledged.size());
    EXPECT_GE(jobs.size(), kept_before);  // a longer WAL keeps no fewer jobs
    kept_before = jobs.size();
    std::cout << "[ measured ] a WAL cut at byte " << cut << " of " << wal_bytes << " keeps "
              << jobs.size() << " of " << acknowledged.size() << " jobs\n";
    for (std::size_t index = 0; index < jobs.size(); ++index) {
      EXPECT_EQ(jobs[index].request_id, acknowledged[index]);
      EXPECT_EQ(json::parse(jobs[index].spec_json), spec_document);
      EXPECT_EQ(jobs[index].units_stored, jobs[index].finished ? 0 : jobs[index].units_total);
    }
  }
  EXPECT_EQ(daemon.Stop(), 0);
}

// foidd with `database`, its stderr with its stdout.
ProgramRun RunFoidd(const DaemonProcess& daemon, const std::string& database) {
  return RunProgram({"/bin/sh", "-c", "exec \"$0\" \"$@\" 2>&1", FOIDD, "--db", database,
                     "--domain", std::to_string(daemon.domain()), "--worker-executable",
                     FOID_WORKER});
}

TEST(DamagedDatabase, ADamagedPageStopsFoiddWithTheAdviceAndExitCodeFiveWritingNothing) {
  DaemonProcess daemon;
  daemon.Start();
  const std::string spec =
      WriteSpec(daemon.folder(), "simulate.json", ReadExample("simulate_alpha_0.9.json"));
  for (int submit = 0; submit < 3; ++submit) Submit(daemon, spec, "job-" + std::to_string(submit));
  ASSERT_EQ(daemon.Stop(), 0);  // its last connection checkpoints the WAL into the file
  const std::string damaged = (daemon.folder() / "damaged.sqlite").string();
  fs::copy_file(daemon.database(), damaged);
  store::testing::DamagePage(damaged, store::testing::RootPageOf(damaged, "jobs"));
  const std::string before = store::testing::ReadBytes(damaged);

  const ProgramRun run = RunFoidd(daemon, damaged);
  EXPECT_EQ(run.exit_code, 5) << run.out;
  EXPECT_NE(run.out.find("foidd: cannot start: the job database " + damaged + " is damaged ("),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("restore the last good copy"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find(".recover"), std::string::npos) << run.out;
  EXPECT_EQ(store::testing::ReadBytes(damaged), before);
  EXPECT_FALSE(fs::exists(damaged + "-wal") && fs::file_size(damaged + "-wal") > 0);

  // The undamaged file still starts (exit 0 after SIGTERM: the check passes a good store).
  daemon.Start();
  EXPECT_EQ(daemon.Stop(), 0);
}

}  // namespace
}  // namespace foid::testing
