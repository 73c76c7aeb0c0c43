#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "server/store/job_records.h"
#include "server/store/job_state.h"
#include "server/store/sqlite_statement.h"

// How jobs map to rows of the `jobs` table (schema.cc): internal to the store.
namespace foid::store {

/// The number a `state` column stores for `state` (JobState's fixed values).
inline int StoredValue(JobState state) { return static_cast<int>(state); }

/// The columns RecordFromRow reads, in its order; spec and result last, only when asked for.
std::string JobColumns(bool with_documents);

/// The job in the current row of a statement that selected JobColumns(with_documents).
JobRecord RecordFromRow(const Statement& row, bool with_documents);

/// The largest spec text a stored frame may expand to: SQLite's own limit on a value.
inline constexpr std::size_t kMaxStoredSpecBytes = 1'000'000'000;

/// jobs.spec of the current row: TEXT as submitted, or (schema v6) a BLOB holding one zstd
/// frame of it (document_codec.h). StoreError for a damaged frame.
std::string StoredSpec(const Statement& row, int column);

/// Binds the spec as jobs.spec stores it: a zstd frame when that is smaller, else the text.
void BindSpec(Statement& statement, std::string_view name, std::string_view spec_json);

/// A `state` column's value; StoreError if it is no JobState.
JobState StoredState(const Statement& row, int column);

/// A jobs.kind column's value (a kind's name, ToString(JobKind)); StoreError naming the
/// column if it names no JobKind.
JobKind StoredKind(const Statement& row, int column);

/// Checks `job` before it is stored (InvalidArgument naming the NewJob field and the rule)
/// and returns its power range, a single bound widened to [δ, δ].
std::pair<std::optional<double>, std::optional<double>> CheckNewJob(const NewJob& job);

}  // namespace foid::store
