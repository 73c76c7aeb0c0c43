#include "server/store/transaction.h"

#include <sqlite3.h>

#include <stdexcept>

#include <gtest/gtest.h>

#include "server/store/sqlite_statement.h"
#include "server/store/store_error.h"
#include "tests/store/store_test_support.h"

namespace foid::store {
namespace {

using testing::TempDirectory;

int Rows(SqliteDatabase& database) {
  Statement count(database, "SELECT count(*) FROM t");
  count.Step();
  return count.ColumnInt(0);
}

void Insert(SqliteDatabase& database, int value) {
  Statement insert(database, "INSERT INTO t (x) VALUES (:x)");
  insert.Bind(":x", value).Run();
}

class TransactionTest : public ::testing::Test {
 protected:
  TransactionTest() : database_(SqliteDatabase::Open(directory_.File("jobs.sqlite"))) {
    database_.Execute("CREATE TABLE t (x INTEGER)");
  }
  TempDirectory directory_;
  SqliteDatabase database_;
};

TEST_F(TransactionTest, CommitKeepsTheChanges) {
  {
    Transaction transaction(database_);
    Insert(database_, 1);
    transaction.Commit();
  }
  EXPECT_EQ(Rows(database_), 1);
  EXPECT_TRUE(database_.InAutocommit());
}

TEST_F(TransactionTest, RollsBackUnlessCommitted) {
  {
    Transaction transaction(database_);
    Insert(database_, 1);
    EXPECT_FALSE(database_.InAutocommit());
  }
  EXPECT_EQ(Rows(database_), 0);
  EXPECT_TRUE(database_.InAutocommit());
}

TEST_F(TransactionTest, RollsBackWhenAnExceptionLeavesTheScope) {
  try {
    Transaction transaction(database_);
    Insert(database_, 1);
    throw std::runtime_error("worker failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(Rows(database_), 0);
}

// BEGIN IMMEDIATE takes the write lock at once: another connection cannot start writing.
TEST_F(TransactionTest, TakesTheWriteLockImmediately) {
  sqlite3* other = nullptr;
  ASSERT_EQ(sqlite3_open(directory_.File("jobs.sqlite").c_str(), &other), SQLITE_OK);
  {
    Transaction transaction(database_);
    EXPECT_EQ(sqlite3_exec(other, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr), SQLITE_BUSY);
    // Readers are not blocked in WAL mode.
    EXPECT_EQ(sqlite3_exec(other, "SELECT count(*) FROM t", nullptr, nullptr, nullptr), SQLITE_OK);
  }
  EXPECT_EQ(sqlite3_exec(other, "BEGIN IMMEDIATE; ROLLBACK", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(other);
}

TEST_F(TransactionTest, DoNotNest) {
  Transaction outer(database_);
  EXPECT_THROW(Transaction inner(database_), StoreError);
}

}  // namespace
}  // namespace foid::store
