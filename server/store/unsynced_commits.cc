#include "server/store/unsynced_commits.h"

#include <cstdlib>

namespace foid::store {

UnsyncedCommits::UnsyncedCommits(SqliteDatabase& database) : database_(database) {
  database_.Execute("PRAGMA synchronous = NORMAL");
}

UnsyncedCommits::~UnsyncedCommits() {
  try {
    database_.Execute("PRAGMA synchronous = FULL");
  } catch (...) {
    // Outside a transaction this pragma fails only when SQLite cannot allocate memory. A
    // connection left at NORMAL would go on acknowledging writes that a power cut can take
    // back, without anyone knowing: stop instead.
    std::abort();
  }
}

}  // namespace foid::store
