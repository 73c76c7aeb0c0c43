#pragma once

#include <optional>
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

/// done, failed and cancelled are final: nothing moves a job out of them.
bool IsTerminal(JobState state);

}  // namespace foid::store
