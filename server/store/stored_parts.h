#pragma once

#include <string>
#include <vector>

#include "server/store/job_records.h"
#include "server/store/part_state.h"
#include "server/store/sqlite_database.h"

namespace foid::store {

/// The parts of a JobStore's spread jobs (schema.cc, job_parts): which units a peer runs, so
/// that the coordinator's record of them survives its own restart (server/spread_coordinator.h).
/// A job's parts are stored by StoredJobs::Submit (NewJob::parts).
///
/// A view of its JobStore's connection (JobStore::parts()): cheap to copy, used from the
/// connection's thread while the JobStore lives. Caller mistakes throw InvalidArgument;
/// SQLite failures throw StoreError.
class StoredParts {
 public:
  explicit StoredParts(SqliteDatabase& database) : database_(&database) {}

  /// The parts that are placed on a peer and not yet done, oldest job first.
  std::vector<PartRecord> Placed();
  /// Parts taken back whose peer accepted a copy (peer_job set): to be cancelled there once
  /// the peer is alive again.
  std::vector<PartRecord> Stale();
  /// The job's parts, by index.
  std::vector<PartRecord> OfJob(const std::string& job_id);
  /// Records the peer's job id for a placed part.
  void SetPeerJob(const std::string& job_id, int index, const std::string& peer_job);
  /// The part's peer is lost or refused it: the part is taken back and its units that are not
  /// done go back to the local queue, in one transaction.
  void TakeBack(const std::string& job_id, int index);
  /// A placed part's outputs (one per unit, in order) become its units' results and the part
  /// is done, in one transaction (one commit, not one per unit). Units no longer running are
  /// left as they are. Returns true when the job has no unfinished unit left. A part that is
  /// not placed (taken back, cancelled) records nothing and returns false.
  bool Complete(const std::string& job_id, int index, const std::vector<std::string>& outputs);
  /// A placed part ends without taking back its units: done (its outputs were recorded with
  /// StoredUnits::Complete) or cancelled (with its parent); any other state throws
  /// InvalidArgument. A part no longer placed is left alone.
  void Close(const std::string& job_id, int index, PartState state);

 private:
  SqliteDatabase* database_;
};

}  // namespace foid::store
