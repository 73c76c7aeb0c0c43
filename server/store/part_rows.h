#pragma once

#include <string>
#include <vector>

#include "server/store/job_records.h"
#include "server/store/part_state.h"
#include "server/store/sqlite_database.h"
#include "server/store/sqlite_statement.h"

// How the parts of spread jobs map to rows of `job_parts` (schema.cc): internal to the store,
// shared by StoredParts and the job writes that take a job's parts with them.
namespace foid::store {

/// The number job_parts.state stores for `state` (PartState's fixed values).
int StoredValue(PartState state);

/// A job_parts.state column's value; StoreError naming the column if it is no PartState.
PartState StoredPartState(const Statement& row, int column);

/// A condition on a job_units row: no placed part covers it. A running unit that a placed part
/// covers runs on a peer, not in a worker of this daemon: a restart or shutdown leaves it
/// running, so that the coordinator waits for the peer's result.
const std::string& NotOnAPeerSql();

/// Inside a submit's transaction: `parts`' rows for the job, marking the units they cover in
/// `remote` (one flag per unit). InvalidArgument on NewJob.parts for a part outside the
/// job, an empty one, one without a daemon, or parts that overlap.
void InsertParts(SqliteDatabase& database, const std::string& job_id,
                 const std::vector<NewPart>& parts, std::vector<bool>& remote);

}  // namespace foid::store
