#pragma once

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "proto/job_event_listener.h"

namespace foid::transport::test_support {

// A writer's history reaches a reader that joins late as separate samples, so a take may
// land between them: the reader's KEEP_LAST 1 then yields an earlier state first (CI saw
// "queued" before "done" once). What a client can rely on is what these check: the states
// it sees come in publication order and end with the latest.

// The events `listener` receives until one has state `last` or `timeout` passes between two
// of them, at most `at_most` events.
inline std::vector<JobEventMessage> EventsUntilState(JobEventListener& listener,
                                                     const std::string& last,
                                                     std::chrono::milliseconds timeout,
                                                     std::size_t at_most) {
  std::vector<JobEventMessage> seen;
  while (seen.size() < at_most && (seen.empty() || seen.back().state != last)) {
    auto event = listener.WaitForEvent(timeout);
    if (!event) break;
    seen.push_back(std::move(*event));
  }
  return seen;
}

// Whether the states of `seen` appear in `published` in the same order (a subsequence).
inline bool InPublicationOrder(const std::vector<JobEventMessage>& seen,
                               const std::vector<std::string>& published) {
  auto next = published.begin();
  for (const JobEventMessage& event : seen) {
    next = std::find(next, published.end(), event.state);
    if (next == published.end()) return false;
    ++next;
  }
  return true;
}

}  // namespace foid::transport::test_support
