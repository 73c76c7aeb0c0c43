#include "server/store/schema.h"

#include <array>
#include <string>

#include <gtest/gtest.h>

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
  EXPECT_EQ(CurrentSchemaVersion(), 1);
  EXPECT_EQ(SchemaVersion(database), CurrentSchemaVersion());
  EXPECT_EQ(PragmaInt(database, "application_id"), kApplicationId);
  EXPECT_EQ(SchemaObjects(database),
            (std::vector<std::string>{"index job_units_queued", "index jobs_by_alpha",
                                      "index jobs_by_created", "index jobs_by_kind",
                                      "index jobs_by_objective", "index jobs_by_state",
                                      "table job_units", "table jobs"}));
}

TEST(Schema, MigratesVersionZeroToOne) {
  TempDirectory directory;
  SqliteDatabase database = SqliteDatabase::Open(directory.File("jobs.sqlite"));
  ASSERT_EQ(SchemaVersion(database), 0);
  MigrateSchema(database);
  EXPECT_EQ(SchemaVersion(database), 1);
  EXPECT_EQ(SchemaObjects(database).size(), 8u);
  // A second run finds nothing to do.
  MigrateSchema(database);
  EXPECT_EQ(SchemaVersion(database), 1);
}

TEST(Schema, RefusesADatabaseFromANewerFoidd) {
  TempDirectory directory;
  const std::string path = directory.File("jobs.sqlite");
  JobStore::Open(path);
  SqliteDatabase::Open(path).Execute("PRAGMA user_version = 7");
  try {
    JobStore::Open(path);
    FAIL() << "opened a version 7 database";
  } catch (const StoreError& error) {
    EXPECT_STREQ(error.what(), "database schema version 7 is newer than this foidd (1)");
  }
  // Refusing changed nothing.
  SqliteDatabase database = SqliteDatabase::Open(path);
  EXPECT_EQ(SchemaVersion(database), 7);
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

}  // namespace
}  // namespace foid::store
