#pragma once

#include <string>
#include <vector>

#include "server/store/sqlite_database.h"

namespace foid::store {

/// The campaigns on a rig (schema.cc, campaign_steps): each is the ordered list of the
/// campaign jobs that computed it, one per step (step 0 designs round 1 from `campaign start`'s
/// spec, step k identifies from the data of rounds 1 … k and designs round k + 1). The jobs are
/// ordinary jobs (list, query, result); the campaign's id is its step-0 job's id. Rows are not
/// tied to the jobs by a foreign key: a pruned job leaves its step row naming a job that is
/// gone, which the daemon reports instead of continuing from an earlier step.
///
/// A view of its JobStore's connection (JobStore::campaigns()): cheap to copy, used from the
/// connection's thread while the JobStore lives. SQLite failures throw StoreError.
class StoredCampaigns {
 public:
  explicit StoredCampaigns(SqliteDatabase& database) : database_(&database) {}

  /// Records `job_id` as step `step` of `campaign_id`, one transaction. Returns false and writes
  /// nothing when that step is already recorded (a resent request: the caller compares the
  /// job that holds it, Steps()[step]).
  bool AddStep(const std::string& campaign_id, int step, const std::string& job_id);

  /// The job ids of the campaign's steps, step 0 first; empty for an unknown campaign.
  std::vector<std::string> Steps(const std::string& campaign_id);

 private:
  SqliteDatabase* database_;
};

}  // namespace foid::store
