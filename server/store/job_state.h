#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace foid::store {

/// The life of a job (and of each of its units). The numbers are stored in the database's
/// `state` columns: never renumber or reuse one, only append.
enum class JobState : int {
  kQueued = 0,
  kRunning = 1,
  kDone = 2,
  kFailed = 3,
  kCancelled = 4,
};

/// "queued", "running", "done", "failed", "cancelled" (the `status` of docs/design.md §4).
const char* ToString(JobState state);

/// The inverse of ToString; nullopt for any other text.
std::optional<JobState> JobStateFromString(std::string_view text);

/// The inverse of static_cast<int>(state), for values read back from the database; nullopt
/// outside 0..4.
std::optional<JobState> JobStateFromStoredValue(int value);

/// The state's stored number as SQL text, for a query that a partial index must be able to
/// match (SQLite uses `WHERE state = 0` only when the query says `state = 0` itself, not a
/// bound parameter): the number is written once, in the enum.
std::string JobStateSql(JobState state);

/// done, failed and cancelled are final: nothing moves a job out of them.
bool IsTerminal(JobState state);

}  // namespace foid::store
