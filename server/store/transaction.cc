#include "server/store/transaction.h"

namespace foid::store {

Transaction::Transaction(SqliteDatabase& database) : database_(database) {
  database_.Execute("BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
  // Some errors (SQLITE_FULL, SQLITE_IOERR, ...) roll the transaction back by themselves; a
  // second ROLLBACK would fail, so only roll back what is still open.
  if (committed_ || database_.InAutocommit()) return;
  try {
    database_.Execute("ROLLBACK");
  } catch (...) {
    // Nothing to report to in a destructor; the connection stays usable and SQLite discards
    // the uncommitted pages when the connection closes.
  }
}

void Transaction::Commit() {
  database_.Execute("COMMIT");
  committed_ = true;
}

}  // namespace foid::store
