#include "server/store/statement_cache.h"

#include <gtest/gtest.h>

#include <string>

#include "server/store/sqlite_database.h"
#include "server/store/sqlite_statement.h"
#include "server/store/store_error.h"
#include "tests/store/store_test_support.h"

namespace foid::store {
namespace {

using testing::TempDirectory;

int CountRows(SqliteDatabase& database) {
  Statement count(database, "SELECT count(*) FROM t");
  EXPECT_TRUE(count.Step());
  return count.ColumnInt(0);
}

TEST(StatementCache, AStatementOfTheSameSqlIsReused) {
  TempDirectory directory;
  SqliteDatabase database = SqliteDatabase::Open(directory.File("cache.sqlite"));
  EXPECT_EQ(database.statements().idle(), 0u);
  {
    Statement select(database, "SELECT :x + 1");
    select.Bind(":x", 41);
    ASSERT_TRUE(select.Step());
    EXPECT_EQ(select.ColumnInt(0), 42);
  }
  EXPECT_EQ(database.statements().idle(), 1u);
  {
    Statement again(database, "SELECT :x + 1");
    EXPECT_EQ(database.statements().idle(), 0u);  // taken, not prepared anew
    again.Bind(":x", 1);
    ASSERT_TRUE(again.Step());
    EXPECT_EQ(again.ColumnInt(0), 2);
    Statement other(database, "SELECT :x + 2");  // another text is prepared anew
    EXPECT_EQ(database.statements().idle(), 0u);
  }
  EXPECT_EQ(database.statements().idle(), 2u);
}

TEST(StatementCache, ABindingDoesNotCarryOverToTheNextUse) {
  TempDirectory directory;
  SqliteDatabase database = SqliteDatabase::Open(directory.File("cache.sqlite"));
  {
    Statement select(database, "SELECT :x");
    select.Bind(":x", 5);
    ASSERT_TRUE(select.Step());
    EXPECT_EQ(select.ColumnInt(0), 5);
  }
  Statement unbound(database, "SELECT :x");
  ASSERT_TRUE(unbound.Step());
  EXPECT_TRUE(unbound.ColumnIsNull(0));
}

// A statement left in the middle of its rows holds a read transaction, i.e. a WAL snapshot:
// cached like that, the connection would keep reading old data and block checkpoints.
TEST(StatementCache, AStatementLeftMidwayHoldsNoSnapshotOnceReturned) {
  TempDirectory directory;
  const std::string path = directory.File("cache.sqlite");
  SqliteDatabase reader = SqliteDatabase::Open(path);
  reader.Execute("CREATE TABLE t (x); INSERT INTO t VALUES (1), (2), (3);");
  {
    Statement rows(reader, "SELECT x FROM t ORDER BY x");
    ASSERT_TRUE(rows.Step());
    EXPECT_EQ(rows.ColumnInt(0), 1);
  }
  SqliteDatabase writer = SqliteDatabase::Open(path);
  writer.Execute("INSERT INTO t VALUES (4)");
  Statement checkpoint(writer, "PRAGMA wal_checkpoint(TRUNCATE)");
  ASSERT_TRUE(checkpoint.Step());
  EXPECT_EQ(checkpoint.ColumnInt(0), 0) << "the checkpoint was blocked by a reader";
  EXPECT_EQ(CountRows(reader), 4);
  // The cached statement itself starts from the first row again.
  Statement rows(reader, "SELECT x FROM t ORDER BY x");
  ASSERT_TRUE(rows.Step());
  EXPECT_EQ(rows.ColumnInt(0), 1);
}

TEST(StatementCache, AtMostItsCapacityWaitsAndTheNewestStay) {
  TempDirectory directory;
  SqliteDatabase database = SqliteDatabase::Open(directory.File("cache.sqlite"));
  const int texts = static_cast<int>(StatementCache::kCapacity) + 36;
  for (int k = 0; k < texts; ++k) Statement(database, "SELECT " + std::to_string(k));
  EXPECT_EQ(database.statements().idle(), StatementCache::kCapacity);
  Statement newest(database, "SELECT " + std::to_string(texts - 1));
  EXPECT_EQ(database.statements().idle(), StatementCache::kCapacity - 1);
  Statement evicted(database, "SELECT 0");
  EXPECT_EQ(database.statements().idle(), StatementCache::kCapacity - 1);
}

TEST(StatementCache, ARefusedStatementIsNotKept) {
  TempDirectory directory;
  SqliteDatabase database = SqliteDatabase::Open(directory.File("cache.sqlite"));
  EXPECT_THROW(Statement(database, "SELECT 1; SELECT 2"), StoreError);
  EXPECT_THROW(Statement(database, "SELECT * FROM no_such_table"), StoreError);
  EXPECT_EQ(database.statements().idle(), 0u);
}

TEST(StatementCache, ACachedStatementSeesASchemaChange) {
  TempDirectory directory;
  SqliteDatabase database = SqliteDatabase::Open(directory.File("cache.sqlite"));
  database.Execute("CREATE TABLE t (x); INSERT INTO t VALUES (1);");
  {
    Statement all(database, "SELECT * FROM t");
    ASSERT_TRUE(all.Step());
  }
  database.Execute("ALTER TABLE t ADD COLUMN y DEFAULT 7");
  Statement all(database, "SELECT * FROM t");
  ASSERT_TRUE(all.Step());
  EXPECT_EQ(all.ColumnInt(0), 1);
  EXPECT_EQ(all.ColumnInt(1), 7);  // SQLite re-prepared it for the new column
}

}  // namespace
}  // namespace foid::store
