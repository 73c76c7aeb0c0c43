#include "server/store/stored_parts.h"

#include <cstdint>

#include "core/invalid_argument.h"
#include "server/store/document_pieces.h"
#include "server/store/job_rows.h"
#include "server/store/part_rows.h"
#include "server/store/sqlite_statement.h"
#include "server/store/store_error.h"
#include "server/store/transaction.h"

namespace foid::store {
namespace {

constexpr std::string_view kPartColumns =
    "p.job_id, p.part_index, p.first_unit, p.unit_count, p.daemon, p.peer_job, p.state";

PartRecord ReadPart(const Statement& row) {
  return {row.ColumnText(0), row.ColumnInt(1), row.ColumnInt(2), row.ColumnInt(3),
          row.ColumnText(4), row.ColumnText(5), StoredPartState(row, 6)};
}

std::vector<PartRecord> ReadParts(Statement& select) {
  std::vector<PartRecord> parts;
  while (select.Step()) parts.push_back(ReadPart(select));
  return parts;
}

}  // namespace

std::vector<PartRecord> StoredParts::Placed() {
  Statement select(*database_, "SELECT " + std::string(kPartColumns) +
                                   " FROM job_parts p JOIN jobs j ON j.id = p.job_id"
                                   " WHERE p.state = " + PartStateSql(PartState::kPlaced) +
                                   " ORDER BY j.seq, p.part_index");
  return ReadParts(select);
}

std::vector<PartRecord> StoredParts::Stale() {
  Statement select(*database_,
                   "SELECT " + std::string(kPartColumns) +
                       " FROM job_parts p WHERE p.state = :taken_back AND p.peer_job != ''"
                       " ORDER BY p.job_id, p.part_index");
  select.Bind(":taken_back", StoredValue(PartState::kTakenBack));
  return ReadParts(select);
}

std::vector<PartRecord> StoredParts::OfJob(const std::string& job_id) {
  Statement select(*database_,
                   "SELECT " + std::string(kPartColumns) +
                       " FROM job_parts p WHERE p.job_id = :job_id ORDER BY p.part_index");
  select.Bind(":job_id", job_id);
  return ReadParts(select);
}

void StoredParts::SetPeerJob(const std::string& job_id, int index, const std::string& peer_job) {
  Statement update(*database_, "UPDATE job_parts SET peer_job = :peer_job"
                               " WHERE job_id = :job_id AND part_index = :part_index");
  // (An empty peer_job on a taken-back part: its peer's copy was cancelled, or never known.)
  update.Bind(":peer_job", peer_job).Bind(":job_id", job_id).Bind(":part_index", index).Run();
}

void StoredParts::TakeBack(const std::string& job_id, int index) {
  Transaction transaction(*database_);
  Statement part(*database_, "UPDATE job_parts SET state = :taken_back WHERE job_id = :job_id"
                             " AND part_index = :part_index AND state = :placed"
                             " RETURNING first_unit, unit_count");
  part.Bind(":taken_back", StoredValue(PartState::kTakenBack))
      .Bind(":placed", StoredValue(PartState::kPlaced))
      .Bind(":job_id", job_id)
      .Bind(":part_index", index);
  if (!part.Step()) return;  // not placed (any more): nothing to take back
  const int first = part.ColumnInt(0), count = part.ColumnInt(1);
  part.Step();  // runs the statement to its end
  Statement units(*database_, R"sql(
      UPDATE job_units SET state = :queued
      WHERE job_id = :job_id AND state = :running
        AND unit_index >= :first AND unit_index < :end)sql");
  units.Bind(":queued", StoredValue(JobState::kQueued))
      .Bind(":running", StoredValue(JobState::kRunning))
      .Bind(":job_id", job_id)
      .Bind(":first", first)
      .Bind(":end", first + count)
      .Run();
  transaction.Commit();
}

bool StoredParts::Complete(const std::string& job_id, int index,
                           const std::vector<std::string>& outputs) {
  Transaction transaction(*database_);
  Statement part(*database_, "UPDATE job_parts SET state = :done WHERE job_id = :job_id"
                             " AND part_index = :part_index AND state = :placed"
                             " RETURNING first_unit, unit_count");
  part.Bind(":done", StoredValue(PartState::kDone))
      .Bind(":placed", StoredValue(PartState::kPlaced))
      .Bind(":job_id", job_id)
      .Bind(":part_index", index);
  if (!part.Step()) return false;
  const int first = part.ColumnInt(0), count = part.ColumnInt(1);
  part.Step();  // runs the statement to its end
  Require(outputs.size() == static_cast<std::size_t>(count), "outputs",
          "must hold one output per unit of the part");
  Statement complete(*database_, R"sql(
      UPDATE job_units SET state = :done
      WHERE job_id = :job_id AND unit_index = :unit_index AND state = :running)sql");
  int completed = 0;
  for (int i = 0; i < count; ++i) {
    complete.Reset();
    complete.Bind(":done", StoredValue(JobState::kDone))
        .Bind(":running", StoredValue(JobState::kRunning))
        .Bind(":job_id", job_id)
        .Bind(":unit_index", first + i)
        .Run();
    if (database_->Changes() == 0) continue;
    WriteDocument(*database_, job_id, first + i, outputs[std::size_t(i)]);
    ++completed;
  }
  Statement counts(*database_, R"sql(
      UPDATE jobs SET units_done = units_done + :completed,
                      progress = CAST(units_done + :completed AS REAL) / units_total
      WHERE id = :job_id
      RETURNING units_done = units_total)sql");
  counts.Bind(":completed", completed).Bind(":job_id", job_id);
  const bool row = counts.Step();
  const bool last = row && counts.ColumnInt(0) != 0;
  if (row) counts.Step();  // runs the statement to its end
  transaction.Commit();
  return last;
}

void StoredParts::Close(const std::string& job_id, int index, PartState state) {
  Require(state == PartState::kDone || state == PartState::kCancelled, "state",
          std::string("must be done or cancelled (got ") + ToString(state) + ")");
  Statement update(*database_, "UPDATE job_parts SET state = :state WHERE job_id = :job_id"
                               " AND part_index = :part_index AND state = :placed");
  update.Bind(":state", StoredValue(state))
      .Bind(":placed", StoredValue(PartState::kPlaced))
      .Bind(":job_id", job_id)
      .Bind(":part_index", index)
      .Run();
}

}  // namespace foid::store
