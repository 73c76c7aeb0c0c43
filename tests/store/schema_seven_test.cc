// The 6 → 7 step on a file written by the version 6 schema: the unit rows of finished jobs go,
// those of unfinished jobs stay and run on; every job, its result and the state counts are
// served as before; the indices are the version 7 set, and the queries by state use the new one.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "server/store/document_pieces.h"
#include "server/store/job_filter.h"
#include "server/store/job_store.h"
#include "server/store/schema.h"
#include "server/store/sqlite_statement.h"
#include "tests/store/store_test_support.h"

namespace foid::store {
namespace {

using testing::TempDirectory;

constexpr char kDone[] = "00000000000000aa", kCancelled[] = "00000000000000bb",
               kRunning[] = "00000000000000cc", kQueued[] = "00000000000000dd";
constexpr char kDoneResult[] = R"({"kind":"simulate","result":{"y":[0.5,0.25]},"status":"done"})";

// A version 6 file as foidd left it: a done job (its unit done, its output already dropped by
// Finish, its result compressed), a cancelled one (its unit cancelled), a running one (unit 0
// done with its output, unit 1 running) and a queued one.
void WriteVersionSixFile(const std::string& path) {
  SqliteDatabase database = SqliteDatabase::Open(path);
  ApplyMigrations(database, Migrations().first(6));
  Statement job(database, R"sql(
      INSERT INTO jobs (id, seq, request_id, client_id, kind, state, created_at, finished_at,
                        units_total, units_done, progress, spec, error)
      VALUES (:id, :seq, :request, 'c', 'simulate', :state, :created, :finished, :total, :done,
              :progress, '{}', :error))sql");
  const auto add_job = [&](const char* id, int seq, int state, int total, int done,
                           const std::string& error) {
    job.Reset();
    job.Bind(":id", id).Bind(":seq", seq).Bind(":request", "r" + std::to_string(seq))
        .Bind(":state", state).Bind(":created", 100.0 * seq).Bind(":total", total)
        .Bind(":done", done).Bind(":progress", static_cast<double>(done) / total)
        .BindTextOrNull(":error", error)
        .Bind(":finished", state >= 2 ? std::optional<double>(100.0 * seq + 1) : std::nullopt)
        .Run();
  };
  add_job(kDone, 1, 2, 1, 1, "");
  add_job(kCancelled, 2, 4, 1, 0, R"({"field":"job","rule":"cancelled by request"})");
  add_job(kRunning, 3, 1, 2, 1, "");
  add_job(kQueued, 4, 0, 1, 0, "");
  Statement unit(database, R"sql(
      INSERT INTO job_units (job_id, unit_index, job_seq, state, attempts, payload)
      VALUES (:job, :index, :seq, :state, :attempts, :payload))sql");
  const auto add_unit = [&](const char* job_id, int index, int seq, int state) {
    unit.Reset();
    unit.Bind(":job", job_id).Bind(":index", index).Bind(":seq", seq).Bind(":state", state)
        .Bind(":attempts", state == 0 ? 0 : 1)
        .Bind(":payload", R"({"unit":)" + std::to_string(index) + "}").Run();
  };
  add_unit(kDone, 0, 1, 2);
  add_unit(kCancelled, 0, 2, 4);
  add_unit(kRunning, 0, 3, 2);
  add_unit(kRunning, 1, 3, 1);
  add_unit(kQueued, 0, 4, 0);
  WriteDocument(database, kDone, kJobResultDocument, kDoneResult);
  WriteDocument(database, kRunning, 0, R"({"output":0})");
}

int Rows(SqliteDatabase& database, const std::string& sql) {
  Statement count(database, sql);
  count.Step();
  return count.ColumnInt(0);
}

TEST(SchemaVersionSeven, DropsTheUnitsOfFinishedJobsAndServesEveryJobAsBefore) {
  TempDirectory directory;
  const std::string path = directory.File("v6.sqlite");
  WriteVersionSixFile(path);

  JobStore store = JobStore::Open(path);
  const std::optional<JobRecord> done = store.jobs().Find(kDone);
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->result_json, kDoneResult);
  EXPECT_EQ(done->state, JobState::kDone);
  EXPECT_EQ(done->units_done, 1);
  EXPECT_EQ(done->finished_at, 101.0);
  EXPECT_EQ(store.documents().ResultBytes(kDone),
            static_cast<std::int64_t>(sizeof kDoneResult - 1));
  EXPECT_EQ(store.jobs().Find(kCancelled)->error_json,
            R"({"field":"job","rule":"cancelled by request"})");
  EXPECT_TRUE(store.units().OfJob(kDone).empty());
  EXPECT_TRUE(store.units().OfJob(kCancelled).empty());
  const std::vector<UnitRecord> running = store.units().OfJob(kRunning);
  ASSERT_EQ(running.size(), 2u);
  EXPECT_EQ(running[0].result_json, R"({"output":0})");
  EXPECT_EQ(running[1].state, JobState::kRunning);
  EXPECT_EQ(store.units().OfJob(kQueued).size(), 1u);

  // Lists, counts and the queries by state, through the new index.
  std::vector<std::string> newest_first;
  for (const JobRecord& job : store.jobs().Query({})) newest_first.push_back(job.id);
  EXPECT_EQ(newest_first, (std::vector<std::string>{kQueued, kRunning, kCancelled, kDone}));
  EXPECT_EQ(store.jobs().Query({.state = JobState::kQueued}).at(0).id, kQueued);
  EXPECT_EQ(store.jobs().Count({.state = JobState::kRunning}), 1);
  EXPECT_EQ(store.jobs().Count({.state = JobState::kDone}), 1);
  const StateCounts counts = store.jobs().Counts();
  EXPECT_EQ(counts.queued + counts.running + counts.done + counts.cancelled, 4);
  EXPECT_EQ(counts.failed, 0);

  // The unfinished jobs run on: the running one's last unit, then the queued one's.
  ASSERT_TRUE(store.units().Complete(kRunning, 1, R"({"output":1})"));
  ASSERT_TRUE(store.jobs().Finish(kRunning, JobState::kDone, R"({"merged":2})", ""));
  EXPECT_EQ(store.jobs().Find(kRunning)->result_json, R"({"merged":2})");
  EXPECT_TRUE(store.units().OfJob(kRunning).empty());
  EXPECT_EQ(store.units().ClaimNext()->job_id, kQueued);
  EXPECT_EQ(store.jobs().RequeueInterrupted(), 1);  // the queued job, running now
  EXPECT_TRUE(store.jobs().AwaitingFinish().empty());

  SqliteDatabase database = SqliteDatabase::Open(path);
  EXPECT_EQ(SchemaVersion(database), CurrentSchemaVersion());  // 7, and on to the steps after it
  EXPECT_EQ(Rows(database, "SELECT count(*) FROM job_units"), 1);
  EXPECT_EQ(Rows(database, "SELECT count(*) FROM sqlite_schema WHERE type = 'index' AND name IN"
                           " ('jobs_by_state', 'jobs_by_objective', 'jobs_by_alpha')"),
            0);
  EXPECT_EQ(testing::QueryPlan(database, "SELECT count(*) FROM jobs WHERE state = 0"),
            "SEARCH jobs USING COVERING INDEX jobs_not_done (state=?)\n");
  Statement integrity(database, "PRAGMA integrity_check");
  ASSERT_TRUE(integrity.Step());
  EXPECT_EQ(integrity.ColumnText(0), "ok");
}

// The pages of the removed unit rows go back to the file system at the migration.
TEST(SchemaVersionSeven, HandsThePagesOfTheRemovedUnitsBack) {
  TempDirectory directory;
  const std::string path = directory.File("v6.sqlite");
  WriteVersionSixFile(path);
  {
    SqliteDatabase database = SqliteDatabase::Open(path);
    database.Execute("PRAGMA auto_vacuum = INCREMENTAL; VACUUM");  // as a version 6 foidd left it
    // 500 more units of the done job, 1 KB of payload each: about 125 pages.
    database.Execute(R"sql(
        WITH RECURSIVE k (i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM k WHERE i < 500)
        INSERT INTO job_units (job_id, unit_index, job_seq, state, payload)
          SELECT '00000000000000aa', i, 1, 2, printf('%.1000c', 'x') FROM k)sql");
  }  // the last connection closed: the WAL is checkpointed into the file
  const std::uintmax_t bytes_before = std::filesystem::file_size(path);
  JobStore::Open(path);
  SqliteDatabase database = SqliteDatabase::Open(path);
  EXPECT_EQ(Rows(database, "PRAGMA freelist_count"), 0);
  EXPECT_EQ(Rows(database, "SELECT count(*) FROM job_units"), 3);  // the unfinished jobs' units
  EXPECT_LT(std::filesystem::file_size(path) + 400 * 1024, bytes_before);
}

}  // namespace
}  // namespace foid::store
