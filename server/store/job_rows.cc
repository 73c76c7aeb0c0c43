#include "server/store/job_rows.h"

#include <cmath>

#include "core/invalid_argument.h"
#include "server/store/document_codec.h"
#include "server/store/store_error.h"

namespace foid::store {

std::string JobColumns(bool with_documents) {
  std::string columns =
      "id, request_id, client_id, kind, state, message, progress, created_at, started_at, "
      "finished_at, attempts, alpha, objective, power_bound_min, power_bound_max, time_limit_s, "
      "units_total, units_done, error";
  if (with_documents) columns += ", spec";
  return columns;
}

JobState StoredState(const Statement& row, int column) {
  const int value = row.ColumnInt(column);
  const std::optional<JobState> state = JobStateFromStoredValue(value);
  if (!state) throw StoreError("stored state " + std::to_string(value) + " is not a JobState");
  return *state;
}

JobKind StoredKind(const Statement& row, int column) {
  const std::string name = row.ColumnText(column);
  const std::optional<JobKind> kind = JobKindFromName(name);
  if (!kind) throw StoreError("jobs.kind: stored value \"" + name + "\" is not a JobKind");
  return *kind;
}

std::string StoredSpec(const Statement& row, int column) {
  if (!row.ColumnIsBlob(column)) return row.ColumnText(column);
  std::string frame;
  row.AppendColumnBytes(column, frame);
  return PieceCodec().DecodeFrame(frame, kMaxStoredSpecBytes);
}

void BindSpec(Statement& statement, std::string_view name, std::string_view spec_json) {
  std::string frame;
  if (PieceCodec().Encode(spec_json, frame) == PieceEncoding::kZstd) {
    statement.BindBlob(name, frame);
  } else {
    statement.Bind(name, spec_json);
  }
}

JobRecord RecordFromRow(const Statement& row, bool with_documents) {
  JobRecord job;
  job.id = row.ColumnText(0);
  job.request_id = row.ColumnText(1);
  job.client_id = row.ColumnText(2);
  job.kind = StoredKind(row, 3);
  job.state = StoredState(row, 4);
  job.message = row.ColumnText(5);
  job.progress = row.ColumnDouble(6);
  job.created_at = row.ColumnDouble(7);
  job.started_at = row.ColumnOptionalDouble(8);
  job.finished_at = row.ColumnOptionalDouble(9);
  job.attempts = row.ColumnInt(10);
  job.alpha = row.ColumnOptionalDouble(11);
  job.objective = row.ColumnText(12);
  job.power_bound_min = row.ColumnOptionalDouble(13);
  job.power_bound_max = row.ColumnOptionalDouble(14);
  job.time_limit_s = row.ColumnDouble(15);
  job.units_total = row.ColumnInt(16);
  job.units_done = row.ColumnInt(17);
  job.error_json = row.ColumnText(18);
  // result_json lives in document_pieces: the store reads it separately.
  if (with_documents) job.spec_json = StoredSpec(row, 19);
  return job;
}

namespace {

void RequireFiniteIfSet(const std::optional<double>& value, const std::string& field) {
  if (value) RequireFinite(*value, field);
}

}  // namespace

std::pair<std::optional<double>, std::optional<double>> CheckNewJob(const NewJob& job) {
  Require(!job.request_id.empty(), "NewJob.request_id", "must not be empty");
  Require(!job.units.empty(), "NewJob.units", "must hold at least one unit payload (got 0)");
  RequireFiniteIfSet(job.alpha, "NewJob.alpha");
  RequireFiniteIfSet(job.power_bound_min, "NewJob.power_bound_min");
  RequireFiniteIfSet(job.power_bound_max, "NewJob.power_bound_max");
  Require(std::isfinite(job.time_limit_s) && job.time_limit_s >= 0, "NewJob.time_limit_s",
          "must be >= 0 (got " + FormatValue(job.time_limit_s) + ")");
  const std::optional<double> low = job.power_bound_min ? job.power_bound_min : job.power_bound_max;
  const std::optional<double> high =
      job.power_bound_max ? job.power_bound_max : job.power_bound_min;
  Require(!low || *low <= *high, "NewJob.power_bound_min",
          "must not exceed power_bound_max (got " + (low ? FormatValue(*low) : "") + " > " +
              (high ? FormatValue(*high) : "") + ")");
  return {low, high};
}

}  // namespace foid::store
