#include "server/store/statement_cache.h"

#include <sqlite3.h>

#include <iterator>

namespace foid::store {

StatementCache::~StatementCache() {
  for (auto& [sql, statement] : idle_) sqlite3_finalize(statement);
}

sqlite3_stmt* StatementCache::Take(std::string_view sql) {
  // Newest first: a statement just returned is the likeliest to be asked for again. A linear
  // scan of at most kCapacity strings costs nothing next to one prepare.
  for (auto entry = idle_.rbegin(); entry != idle_.rend(); ++entry) {
    if (entry->first != sql) continue;
    sqlite3_stmt* statement = entry->second;
    idle_.erase(std::next(entry).base());
    return statement;
  }
  return nullptr;
}

void StatementCache::Give(std::string sql, sqlite3_stmt* statement) {
  if (idle_.size() == kCapacity) {
    sqlite3_finalize(idle_.front().second);
    idle_.erase(idle_.begin());
  }
  idle_.emplace_back(std::move(sql), statement);
}

}  // namespace foid::store
