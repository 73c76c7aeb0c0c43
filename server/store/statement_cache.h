#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

struct sqlite3_stmt;

namespace foid::store {

/// Idle prepared statements of one connection, by their SQL text, for reuse.
///
/// Why: preparing is most of what a small query costs. foidd's `status` spent ~190 000 of its
/// ~260 000 instructions in sqlite3_prepare_v2 of its one SELECT (callgrind; bench/results.md,
/// *Service*); a reused statement needs only sqlite3_reset and new bindings.
/// SQLite re-prepares a cached statement by itself when the schema changed (prepare_v2).
///
/// Statements come back reset and unbound (Statement's destructor): an idle statement holds no
/// read transaction (which would pin a WAL snapshot and block checkpoints) and carries no
/// binding into its next use. At most kCapacity wait; beyond that the least recently returned
/// is finalized, so SQL built from a query's filters cannot grow the cache without bound.
/// Not thread-safe, like the connection it belongs to.
class StatementCache {
 public:
  static constexpr std::size_t kCapacity = 64;

  StatementCache() = default;
  StatementCache(const StatementCache&) = delete;
  StatementCache& operator=(const StatementCache&) = delete;
  ~StatementCache();  // finalizes every idle statement

  /// An idle statement prepared from exactly `sql`, now owned by the caller; nullptr if none.
  sqlite3_stmt* Take(std::string_view sql);
  /// Keeps a statement prepared from `sql` that the caller has reset and unbound, for the
  /// next Take of that SQL.
  void Give(std::string sql, sqlite3_stmt* statement);

  std::size_t idle() const { return idle_.size(); }

 private:
  std::vector<std::pair<std::string, sqlite3_stmt*>> idle_;  // oldest first
};

}  // namespace foid::store
