// Pruning finished jobs (docs/service.md "Retention and backup"): their rows, units, parts and
// documents in one transaction per batch, the freed pages handed back to the file system
// (auto_vacuum = INCREMENTAL, schema.h).
#include <string>

#include "core/invalid_argument.h"
#include "server/store/job_rows.h"
#include "server/store/stored_jobs.h"
#include "server/store/sqlite_statement.h"
#include "server/store/transaction.h"

namespace foid::store {
namespace {

// The jobs a filter selects, oldest finished first. Only terminal states: the bound list
// keeps a queued or running job out whatever the filter says.
constexpr std::string_view kPrunable = R"sql(
    SELECT id, kind, state, finished_at FROM jobs
    WHERE state IN (:done, :failed, :cancelled) AND finished_at < :finished_before
      AND (:state IS NULL OR state = :state) AND (:kind IS NULL OR kind = :kind)
    ORDER BY finished_at, seq LIMIT :limit)sql";

}  // namespace

std::vector<PrunedJob> StoredJobs::Prune(const PruneFilter& filter, bool dry_run) {
  if (filter.state) {
    Require(IsTerminal(*filter.state), "state",
            std::string("must be done, failed or cancelled (got ") + ToString(*filter.state) +
                ")");
  }
  Require(filter.limit >= 1, "limit", "must be at least 1");
  Transaction transaction(*database_);
  Statement select(*database_, kPrunable);
  select.Bind(":done", StoredValue(JobState::kDone))
      .Bind(":failed", StoredValue(JobState::kFailed))
      .Bind(":cancelled", StoredValue(JobState::kCancelled))
      .Bind(":finished_before", filter.finished_before)
      .Bind(":limit", static_cast<std::int64_t>(filter.limit));
  if (filter.state) select.Bind(":state", StoredValue(*filter.state));
  if (filter.kind) select.Bind(":kind", ToString(*filter.kind));
  std::vector<PrunedJob> jobs;
  while (select.Step()) {
    jobs.push_back({select.ColumnText(0), StoredKind(select, 1), StoredState(select, 2),
                    select.ColumnDouble(3)});
  }
  if (dry_run || jobs.empty()) return jobs;
  for (const std::string_view table : {"document_pieces", "job_units", "job_parts"}) {
    Statement remove(*database_, "DELETE FROM " + std::string(table) + " WHERE job_id = :id");
    for (const PrunedJob& job : jobs) {
      remove.Reset();
      remove.Bind(":id", job.id).Run();
    }
  }
  Statement remove(*database_, "DELETE FROM jobs WHERE id = :id");
  for (const PrunedJob& job : jobs) {
    remove.Reset();
    remove.Bind(":id", job.id).Run();
  }
  transaction.Commit();
  // Outside the transaction: hands every free page back, shrinking the file.
  database_->Execute("PRAGMA incremental_vacuum");
  return jobs;
}

}  // namespace foid::store
