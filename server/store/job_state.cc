#include "server/store/job_state.h"
#include "core/invariant.h"

#include <array>
#include <cstdlib>

namespace foid::store {
namespace {

constexpr std::array kAllStates = {JobState::kQueued, JobState::kRunning, JobState::kDone,
                                   JobState::kFailed, JobState::kCancelled};

}  // namespace

const char* ToString(JobState state) {
  switch (state) {
    case JobState::kQueued:
      return "queued";
    case JobState::kRunning:
      return "running";
    case JobState::kDone:
      return "done";
    case JobState::kFailed:
      return "failed";
    case JobState::kCancelled:
      return "cancelled";
  }
  FOID_UNREACHABLE("a JobState outside the enum");
}

std::optional<JobState> JobStateFromString(std::string_view text) {
  for (const JobState state : kAllStates) {
    if (text == ToString(state)) return state;
  }
  return std::nullopt;
}

std::optional<JobState> JobStateFromStoredValue(int value) {
  for (const JobState state : kAllStates) {
    if (value == static_cast<int>(state)) return state;
  }
  return std::nullopt;
}

std::string JobStateSql(JobState state) { return std::to_string(static_cast<int>(state)); }

bool IsTerminal(JobState state) {
  return state == JobState::kDone || state == JobState::kFailed || state == JobState::kCancelled;
}

}  // namespace foid::store
