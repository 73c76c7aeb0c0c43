// JobStore's parts of spread jobs (schema.cc, job_parts): which units a peer runs, so that the
// coordinator's record of them survives its own restart.
#include <cstdint>

#include "server/store/document_pieces.h"
#include "server/store/job_rows.h"
#include "server/store/job_store.h"
#include "server/store/sqlite_statement.h"
#include "server/store/transaction.h"

namespace foid::store {
namespace {

constexpr int kPlaced = 0, kTakenBack = 3;

constexpr std::string_view kPartColumns =
    "p.job_id, p.part_index, p.first_unit, p.unit_count, p.daemon, p.peer_job, p.state";

PartRecord ReadPart(const Statement& row) {
  return {row.ColumnText(0), row.ColumnInt(1), row.ColumnInt(2), row.ColumnInt(3),
          row.ColumnText(4), row.ColumnText(5), row.ColumnInt(6)};
}

std::vector<PartRecord> ReadParts(Statement& select) {
  std::vector<PartRecord> parts;
  while (select.Step()) parts.push_back(ReadPart(select));
  return parts;
}

}  // namespace

void JobStore::InsertParts(const std::string& job_id, const NewJob& job,
                           std::vector<bool>& remote) {
  Statement insert(database_, R"sql(
      INSERT INTO job_parts (job_id, part_index, first_unit, unit_count, daemon)
      VALUES (:job_id, :part_index, :first_unit, :unit_count, :daemon))sql");
  for (std::size_t index = 0; index < job.parts.size(); ++index) {
    const NewPart& part = job.parts[index];
    const bool fits = part.first_unit >= 0 && part.unit_count >= 1 &&
                      std::size_t(part.first_unit) + std::size_t(part.unit_count) <= remote.size();
    RequireJobArgument(fits && !part.daemon.empty(), "NewJob.parts",
                       "must be non-empty unit ranges within the job, each with a daemon");
    for (int unit = part.first_unit; unit < part.first_unit + part.unit_count; ++unit) {
      RequireJobArgument(!remote[std::size_t(unit)], "NewJob.parts", "must not overlap");
      remote[std::size_t(unit)] = true;
    }
    insert.Reset();
    insert.Bind(":job_id", job_id)
        .Bind(":part_index", static_cast<std::int64_t>(index))
        .Bind(":first_unit", part.first_unit)
        .Bind(":unit_count", part.unit_count)
        .Bind(":daemon", part.daemon);
    insert.Run();
  }
}

std::vector<PartRecord> JobStore::PlacedParts() {
  Statement select(database_, "SELECT " + std::string(kPartColumns) +
                                  " FROM job_parts p JOIN jobs j ON j.id = p.job_id"
                                  " WHERE p.state = 0 ORDER BY j.seq, p.part_index");
  return ReadParts(select);
}

std::vector<PartRecord> JobStore::StaleParts() {
  Statement select(database_, "SELECT " + std::string(kPartColumns) +
                                  " FROM job_parts p WHERE p.state = 3 AND p.peer_job != ''"
                                  " ORDER BY p.job_id, p.part_index");
  return ReadParts(select);
}

std::vector<PartRecord> JobStore::Parts(const std::string& job_id) {
  Statement select(database_, "SELECT " + std::string(kPartColumns) +
                                  " FROM job_parts p WHERE p.job_id = :job_id ORDER BY p.part_index");
  select.Bind(":job_id", job_id);
  return ReadParts(select);
}

void JobStore::SetPartPeerJob(const std::string& job_id, int index, const std::string& peer_job) {
  Statement update(database_, "UPDATE job_parts SET peer_job = :peer_job"
                              " WHERE job_id = :job_id AND part_index = :part_index");
  // (An empty peer_job on a taken-back part: its peer's copy was cancelled, or never known.)
  update.Bind(":peer_job", peer_job).Bind(":job_id", job_id).Bind(":part_index", index).Run();
}

void JobStore::TakeBackPart(const std::string& job_id, int index) {
  Transaction transaction(database_);
  Statement part(database_, "UPDATE job_parts SET state = :taken_back WHERE job_id = :job_id"
                            " AND part_index = :part_index AND state = :placed"
                            " RETURNING first_unit, unit_count");
  part.Bind(":taken_back", kTakenBack).Bind(":placed", kPlaced).Bind(":job_id", job_id)
      .Bind(":part_index", index);
  if (!part.Step()) return;  // not placed (any more): nothing to take back
  const int first = part.ColumnInt(0), count = part.ColumnInt(1);
  part.Step();  // runs the statement to its end
  Statement units(database_, R"sql(
      UPDATE job_units SET state = :queued
      WHERE job_id = :job_id AND state = :running
        AND unit_index >= :first AND unit_index < :end)sql");
  units.Bind(":queued", static_cast<int>(JobState::kQueued))
      .Bind(":running", static_cast<int>(JobState::kRunning))
      .Bind(":job_id", job_id)
      .Bind(":first", first)
      .Bind(":end", first + count)
      .Run();
  transaction.Commit();
}

bool JobStore::CompletePart(const std::string& job_id, int index,
                            const std::vector<std::string>& outputs) {
  Transaction transaction(database_);
  Statement part(database_, "UPDATE job_parts SET state = 2 WHERE job_id = :job_id"
                            " AND part_index = :part_index AND state = :placed"
                            " RETURNING first_unit, unit_count");
  part.Bind(":placed", kPlaced).Bind(":job_id", job_id).Bind(":part_index", index);
  if (!part.Step()) return false;
  const int first = part.ColumnInt(0), count = part.ColumnInt(1);
  part.Step();  // runs the statement to its end
  RequireJobArgument(outputs.size() == static_cast<std::size_t>(count), "outputs",
                     "must hold one output per unit of the part");
  Statement complete(database_, R"sql(
      UPDATE job_units SET state = :done
      WHERE job_id = :job_id AND unit_index = :unit_index AND state = :running)sql");
  int completed = 0;
  for (int i = 0; i < count; ++i) {
    complete.Reset();
    complete.Bind(":done", static_cast<int>(JobState::kDone))
        .Bind(":running", static_cast<int>(JobState::kRunning))
        .Bind(":job_id", job_id)
        .Bind(":unit_index", first + i)
        .Run();
    if (database_.Changes() == 0) continue;
    WriteDocument(database_, job_id, first + i, outputs[std::size_t(i)]);
    ++completed;
  }
  Statement counts(database_, R"sql(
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

void JobStore::ClosePart(const std::string& job_id, int index, int state) {
  RequireJobArgument(state == 2 || state == 4, "state", "must be 2 (done) or 4 (cancelled)");
  Statement update(database_, "UPDATE job_parts SET state = :state WHERE job_id = :job_id"
                              " AND part_index = :part_index AND state = :placed");
  update.Bind(":state", state).Bind(":placed", kPlaced).Bind(":job_id", job_id)
      .Bind(":part_index", index).Run();
}

}  // namespace foid::store
