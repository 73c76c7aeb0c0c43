#pragma once

#include "server/store/sqlite_database.h"

namespace foid::store {

/// A write transaction (RAII): BEGIN IMMEDIATE on construction, ROLLBACK on destruction unless
/// Commit() succeeded. IMMEDIATE takes the database's write lock up front (waiting up to the
/// busy timeout), so a transaction that reads and then writes never fails half-way with
/// SQLITE_BUSY when another connection wrote in between. Transactions do not nest.
class Transaction {
 public:
  explicit Transaction(SqliteDatabase& database);
  ~Transaction();

  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  /// COMMIT; with synchronous=FULL the changes are on disk when it returns. Throws StoreError
  /// (and the destructor then rolls back) if the commit fails.
  void Commit();

 private:
  SqliteDatabase& database_;
  bool committed_ = false;
};

}  // namespace foid::store
