#include "server/store/schema.h"

#include <array>
#include <string>

#include <gtest/gtest.h>

#include "server/store/document_pieces.h"
#include "server/store/job_store.h"
#include "server/store/sqlite_statement.h"
#include "server/store/store_error.h"
#include "tests/store/store_test_support.h"

namespace foid::store {
namespace {

using testing::TempDirectory;

std::vector<std::string> SchemaObjects(SqliteDatabase& database) {
  Statement select(
      database,
      "SELECT type || ' ' || name FROM sqlite_schema WHERE name NOT LIKE 'sqlite_%' ORDER BY 1");
  std::vector<std::string> names;
  while (select.Step()) names.push_back(select.ColumnText(0));
  return names;
}

int PragmaInt(SqliteDatabase& database, const std::string& pragma) {
  Statement select(database, "PRAGMA " + pragma);
  select.Step();
  return select.ColumnInt(0);
}

TEST(Schema, FreshDatabaseIsAtTheCurrentVersion) {
  TempDirectory directory;
  const std::string path = directory.File("jobs.sqlite");
  JobStore::Open(path);
  SqliteDatabase database = SqliteDatabase::Open(path);
  EXPECT_EQ(CurrentSchemaVersion(), 8);
  EXPECT_EQ(SchemaVersion(database), CurrentSchemaVersion());
  EXPECT_EQ(PragmaInt(database, "application_id"), kApplicationId);
  EXPECT_EQ(SchemaObjects(database),
            (std::vector<std::string>{"index job_parts_placed", "index job_units_queued",
                                      "index jobs_by_created", "index jobs_by_kind",
                                      "index jobs_not_done", "table campaign_steps",
                                      "table daemon_identity",
                                      "table document_pieces", "table job_parts",
                                      "table job_state_counts", "table job_units",
                                      "table jobs", "trigger jobs_count_delete",
                                      "trigger jobs_count_insert", "trigger jobs_count_update"}));
}

TEST(Schema, MigratesVersionZeroToTheCurrentVersion) {
  TempDirectory directory;
  SqliteDatabase database = SqliteDatabase::Open(directory.File("jobs.sqlite"));
  ASSERT_EQ(SchemaVersion(database), 0);
  MigrateSchema(database);
  EXPECT_EQ(SchemaVersion(database), 8);
  EXPECT_EQ(SchemaObjects(database).size(), 15u);
  // A second run finds nothing to do.
  MigrateSchema(database);
  EXPECT_EQ(SchemaVersion(database), 8);
}

TEST(Schema, RefusesADatabaseFromANewerFoidd) {
  TempDirectory directory;
  const std::string path = directory.File("jobs.sqlite");
  JobStore::Open(path);
  SqliteDatabase::Open(path).Execute("PRAGMA user_version = 9");
  try {
    JobStore::Open(path);
    FAIL() << "opened a version 9 database";
  } catch (const StoreError& error) {
    EXPECT_STREQ(error.what(), "database schema version 9 is newer than this foidd (8)");
  }
  // Refusing changed nothing.
  SqliteDatabase database = SqliteDatabase::Open(path);
  EXPECT_EQ(SchemaVersion(database), 9);
}

TEST(Schema, RefusesAnotherProgramsDatabase) {
  TempDirectory directory;
  const std::string with_tables = directory.File("other.sqlite");
  SqliteDatabase::Open(with_tables).Execute("CREATE TABLE jobs (id TEXT)");
  EXPECT_THROW(JobStore::Open(with_tables), StoreError);
  const std::string with_id = directory.File("other-id.sqlite");
  SqliteDatabase::Open(with_id).Execute("PRAGMA application_id = 42");
  try {
    JobStore::Open(with_id);
    FAIL();
  } catch (const StoreError& error) {
    EXPECT_NE(std::string(error.what()).find("is not a foid job database (application_id 42"),
              std::string::npos)
        << error.what();
  }
}

// A made-up three-version history exercises the step-by-step machinery that the real,
// single-step history cannot.
constexpr std::array<std::string_view, 3> kHistory = {
    "PRAGMA application_id = 1718577508; CREATE TABLE a (x);",
    "CREATE TABLE b (y); INSERT INTO b VALUES (1);",
    "CREATE TABLE c (z); INSERT INTO no_such_table VALUES (1);",  // fails half-way
};

TEST(Schema, AppliesOnlyTheMissingSteps) {
  TempDirectory directory;
  SqliteDatabase database = SqliteDatabase::Open(directory.File("jobs.sqlite"));
  ApplyMigrations(database, std::span(kHistory).first(1));
  EXPECT_EQ(SchemaVersion(database), 1);
  ApplyMigrations(database, std::span(kHistory).first(2));  // only 1 → 2 runs (a exists already)
  EXPECT_EQ(SchemaVersion(database), 2);
  EXPECT_EQ(SchemaObjects(database), (std::vector<std::string>{"table a", "table b"}));
}

TEST(Schema, AFailedStepLeavesThePreviousVersion) {
  TempDirectory directory;
  SqliteDatabase database = SqliteDatabase::Open(directory.File("jobs.sqlite"));
  try {
    ApplyMigrations(database, kHistory);
    FAIL() << "the broken step succeeded";
  } catch (const StoreError& error) {
    EXPECT_NE(std::string(error.what()).find("no such table: no_such_table"), std::string::npos)
        << error.what();
  }
  // Steps 0 → 1 and 1 → 2 committed; step 2 → 3 (table c) was rolled back as a whole.
  EXPECT_EQ(SchemaVersion(database), 2);
  EXPECT_EQ(SchemaObjects(database), (std::vector<std::string>{"table a", "table b"}));
  EXPECT_TRUE(database.InAutocommit());
}

TEST(Schema, OlderCodeRefusesAMigratedFile) {
  TempDirectory directory;
  SqliteDatabase database = SqliteDatabase::Open(directory.File("jobs.sqlite"));
  ApplyMigrations(database, std::span(kHistory).first(2));
  try {
    ApplyMigrations(database, std::span(kHistory).first(1));
    FAIL();
  } catch (const StoreError& error) {
    EXPECT_STREQ(error.what(), "database schema version 2 is newer than this foidd (1)");
  }
}

// The 1 → 2 step of the real history: results and unit outputs move from their columns into
// document_pieces, byte for byte, on a file written by the version 1 schema.
// A document longer than two pieces whose piece boundaries fall inside multibyte UTF-8
// characters ("δ" is 2 bytes, "≥" 3): the cut is by bytes and must be undone exactly.
std::string LongDocument() {
  std::string text = R"({"result":")";
  while (text.size() < 2 * kStoredPieceBytes + 1000) text += "δ≥0.125,";
  return text + R"("})";
}

// Writes a version 1 file: one done job with a result and two units with outputs, one queued
// job without either.
void WriteVersionOneFile(const std::string& path, const std::string& long_result) {
  SqliteDatabase database = SqliteDatabase::Open(path);
  ApplyMigrations(database, Migrations().first(1));
  ASSERT_EQ(SchemaVersion(database), 1);
  Statement job(database, R"sql(
      INSERT INTO jobs (id, seq, request_id, client_id, kind, state, created_at, units_total,
                        units_done, spec, result)
      VALUES (:id, :seq, :request, 'c', 'experiment', :state, 1.0, 2, :done, '{}', :result))sql");
  job.Bind(":id", "00000000000000aa").Bind(":seq", 1).Bind(":request", "r1").Bind(":state", 2)
      .Bind(":done", 2).Bind(":result", long_result).Run();
  job.Reset();
  job.Bind(":id", "00000000000000bb").Bind(":seq", 2).Bind(":request", "r2").Bind(":state", 0)
      .Bind(":done", 0).BindTextOrNull(":result", "").Run();
  Statement unit(database, R"sql(
      INSERT INTO job_units (job_id, unit_index, job_seq, state, payload, result)
      VALUES (:job, :index, :seq, :state, '{}', :result))sql");
  for (int index = 0; index < 2; ++index) {
    unit.Reset();
    unit.Bind(":job", "00000000000000aa").Bind(":index", index).Bind(":seq", 1).Bind(":state", 2)
        .Bind(":result", index == 0 ? long_result : std::string(R"({"unit":1})")).Run();
  }
  for (int index = 0; index < 2; ++index) {
    unit.Reset();
    unit.Bind(":job", "00000000000000bb").Bind(":index", index).Bind(":seq", 2).Bind(":state", 0)
        .BindTextOrNull(":result", "").Run();
  }
}

TEST(SchemaVersionTwo, MovesResultsIntoPiecesByteForByte) {
  TempDirectory directory;
  const std::string path = directory.File("v1.sqlite");
  const std::string long_result = LongDocument();
  WriteVersionOneFile(path, long_result);

  JobStore store = JobStore::Open(path);  // migrates 1 → 2 (and 2 → 3)
  const std::optional<JobRecord> done = store.jobs().Find("00000000000000aa");
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->result_json, long_result);
  EXPECT_EQ(store.documents().ResultBytes("00000000000000aa"), static_cast<std::int64_t>(long_result.size()));
  // The done job's unit outputs moved too, the 5 → 6 step then dropped them (nothing reads a
  // finished job's outputs), and the 6 → 7 step its unit rows.
  EXPECT_TRUE(store.units().OfJob("00000000000000aa").empty());
  EXPECT_EQ(store.jobs().Find("00000000000000bb")->result_json, "");
  EXPECT_EQ(store.units().OfJob("00000000000000bb")[0].result_json, "");

  SqliteDatabase database = SqliteDatabase::Open(path);
  EXPECT_EQ(SchemaVersion(database), 8);  // and on to 3 (job_parts), 4 (daemon_identity), 5-8
  // 2 MiB + 1000 bytes and more: three pieces, the first two exactly one piece long.
  Statement pieces(database, R"sql(
      SELECT count(*), min(length(bytes)), max(length(bytes)) FROM document_pieces
      WHERE job_id = '00000000000000aa' AND document = -1)sql");
  ASSERT_TRUE(pieces.Step());
  EXPECT_EQ(pieces.ColumnInt(0), 3);
  EXPECT_EQ(pieces.ColumnInt64(2), static_cast<std::int64_t>(kStoredPieceBytes));
  // The old columns are gone.
  Statement columns(database, R"sql(
      SELECT count(*) FROM pragma_table_info('jobs') WHERE name = 'result')sql");
  ASSERT_TRUE(columns.Step());
  EXPECT_EQ(columns.ColumnInt(0), 0);
  Statement integrity(database, "PRAGMA integrity_check");
  ASSERT_TRUE(integrity.Step());
  EXPECT_EQ(integrity.ColumnText(0), "ok");
}

TEST(SchemaVersionTwo, AMigratedJobStillRunsToItsEnd) {
  TempDirectory directory;
  const std::string path = directory.File("v1.sqlite");
  WriteVersionOneFile(path, R"({"r":0})");
  JobStore store = JobStore::Open(path);
  // The queued job's units are claimed and completed through the version 2 code paths.
  for (int index = 0; index < 2; ++index) {
    const std::optional<UnitRecord> unit = store.units().ClaimNext();
    ASSERT_TRUE(unit.has_value());
    EXPECT_EQ(unit->job_id, "00000000000000bb");
    EXPECT_EQ(store.units().Complete(unit->job_id, unit->index, R"({"u":)" + std::to_string(index) + "}"),
              index == 1);
  }
  ASSERT_TRUE(store.jobs().Finish("00000000000000bb", JobState::kDone, R"({"all":2})", ""));
  EXPECT_EQ(store.jobs().Find("00000000000000bb")->result_json, R"({"all":2})");
  EXPECT_TRUE(store.units().OfJob("00000000000000bb").empty());  // Finish removes the units
}

// The 4 → 5 step counts the jobs a file already holds (one done, one queued here), and the
// triggers carry the counts on through the migrated job's run.
TEST(SchemaVersionFive, CountsTheJobsAlreadyStored) {
  TempDirectory directory;
  const std::string path = directory.File("v1.sqlite");
  WriteVersionOneFile(path, R"({"r":0})");
  JobStore store = JobStore::Open(path);
  StateCounts counts = store.jobs().Counts();
  EXPECT_EQ(counts.queued, 1);
  EXPECT_EQ(counts.running, 0);
  EXPECT_EQ(counts.done, 1);
  EXPECT_EQ(counts.failed + counts.cancelled, 0);
  ASSERT_TRUE(store.units().ClaimNext().has_value());
  counts = store.jobs().Counts();
  EXPECT_EQ(counts.queued, 0);
  EXPECT_EQ(counts.running, 1);
  store.jobs().Cancel("00000000000000bb");
  counts = store.jobs().Counts();
  EXPECT_EQ(counts.running, 0);
  EXPECT_EQ(counts.cancelled, 1);
  EXPECT_EQ(counts.done, 1);
}

}  // namespace
}  // namespace foid::store
