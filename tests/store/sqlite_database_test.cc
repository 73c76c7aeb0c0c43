#include "server/store/sqlite_database.h"

#include <gtest/gtest.h>

#include "server/store/sqlite_statement.h"
#include "server/store/store_error.h"
#include "tests/store/store_test_support.h"

namespace foid::store {
namespace {

using testing::TempDirectory;

std::string PragmaText(SqliteDatabase& database, const std::string& pragma) {
  Statement statement(database, "PRAGMA " + pragma);
  EXPECT_TRUE(statement.Step());
  return statement.ColumnText(0);
}

TEST(SqliteDatabase, OpenCreatesTheFileAndAppliesThePragmas) {
  TempDirectory directory;
  const std::string path = directory.File("jobs.sqlite");
  SqliteDatabase database = SqliteDatabase::Open(path);
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ(PragmaText(database, "journal_mode"), "wal");
  EXPECT_EQ(PragmaText(database, "synchronous"), "2");  // FULL
  EXPECT_EQ(PragmaText(database, "foreign_keys"), "1");
  EXPECT_EQ(PragmaText(database, "busy_timeout"), "5000");
}

TEST(SqliteDatabase, OpenFailureNamesThePath) {
  TempDirectory directory;
  const std::string path = directory.File("missing-dir/jobs.sqlite");
  try {
    SqliteDatabase::Open(path);
    FAIL() << "opened " << path;
  } catch (const StoreError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
}

TEST(SqliteDatabase, ErrorsNameTheOperationAndSqliteMessage) {
  TempDirectory directory;
  SqliteDatabase database = SqliteDatabase::Open(directory.File("jobs.sqlite"));
  try {
    Statement statement(database, "SELECT * FROM no_such_table");
    FAIL();
  } catch (const StoreError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("prepare `SELECT * FROM no_such_table`"), std::string::npos) << message;
    EXPECT_NE(message.find("no such table: no_such_table"), std::string::npos) << message;
    EXPECT_EQ(error.sqlite_code(), 1);  // SQLITE_ERROR
  }
  try {
    database.Execute("CREATE TABLE t (x); CREATE TABLE t (x);");
    FAIL();
  } catch (const StoreError& error) {
    EXPECT_NE(std::string(error.what()).find("table t already exists"), std::string::npos)
        << error.what();
  }
}

TEST(SqliteDatabase, ConstraintViolationsThrowFromStep) {
  TempDirectory directory;
  SqliteDatabase database = SqliteDatabase::Open(directory.File("jobs.sqlite"));
  database.Execute("CREATE TABLE t (x INTEGER NOT NULL UNIQUE)");
  Statement insert(database, "INSERT INTO t (x) VALUES (:x)");
  insert.Bind(":x", 1).Run();
  insert.Reset();
  try {
    insert.Run();
    FAIL();
  } catch (const StoreError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("step `INSERT INTO t (x) VALUES (:x)`: UNIQUE constraint failed: t.x"),
              std::string::npos)
        << error.what();
    EXPECT_EQ(error.sqlite_code(), 2067);  // SQLITE_CONSTRAINT_UNIQUE
  }
}

TEST(Statement, BindsAndReadsEveryType) {
  TempDirectory directory;
  SqliteDatabase database = SqliteDatabase::Open(directory.File("jobs.sqlite"));
  database.Execute(
      "CREATE TABLE t (text_value TEXT, real_value REAL, int_value INTEGER, maybe REAL, doc TEXT)");
  Statement insert(database, "INSERT INTO t VALUES (:text, :real, :int, :maybe, :doc)");
  const std::string with_nul("a\0b", 3);
  insert.Bind(":text", with_nul)
      .Bind(":real", 0.125)
      .Bind(":int", std::int64_t{1} << 40)
      .Bind(":maybe", std::optional<double>())
      .BindTextOrNull(":doc", "");
  insert.Run();
  Statement select(database, "SELECT text_value, real_value, int_value, maybe, doc FROM t");
  ASSERT_TRUE(select.Step());
  EXPECT_EQ(select.ColumnText(0), with_nul);
  EXPECT_EQ(select.ColumnDouble(1), 0.125);
  EXPECT_EQ(select.ColumnInt64(2), std::int64_t{1} << 40);
  EXPECT_TRUE(select.ColumnIsNull(3));
  EXPECT_EQ(select.ColumnOptionalDouble(3), std::nullopt);
  EXPECT_EQ(select.ColumnOptionalDouble(1), 0.125);
  EXPECT_TRUE(select.ColumnIsNull(4));
  EXPECT_EQ(select.ColumnText(4), "");
  EXPECT_FALSE(select.Step());
}

TEST(Statement, RefusesUnknownParametersAndSecondStatements) {
  TempDirectory directory;
  SqliteDatabase database = SqliteDatabase::Open(directory.File("jobs.sqlite"));
  Statement select(database, "SELECT :a");
  EXPECT_THROW(select.Bind(":b", 1), StoreError);
  EXPECT_THROW(Statement(database, "SELECT 1; SELECT 2"), StoreError);
  EXPECT_NO_THROW(Statement(database, "SELECT 1;  "));
}

}  // namespace
}  // namespace foid::store
