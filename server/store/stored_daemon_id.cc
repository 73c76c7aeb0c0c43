#include "server/store/stored_daemon_id.h"

#include "server/store/sqlite_statement.h"
#include "server/store/store_error.h"
#include "server/store/transaction.h"

namespace foid::store {

std::string StoredDaemonId::Adopt(const std::string& proposed) {
  Transaction transaction(*database_);
  {
    Statement insert(*database_, R"sql(
        INSERT INTO daemon_identity (singleton, id) VALUES (0, :id)
        ON CONFLICT (singleton) DO NOTHING)sql");
    insert.Bind(":id", proposed);
    insert.Run();
  }
  Statement select(*database_, "SELECT id FROM daemon_identity WHERE singleton = 0");
  if (!select.Step()) throw StoreError("daemon_identity: the stored id is missing");
  std::string id = select.ColumnText(0);
  transaction.Commit();
  return id;
}

}  // namespace foid::store
