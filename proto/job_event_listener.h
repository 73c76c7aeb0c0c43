#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "proto/participant.h"
#include "proto/wire_messages.h"

namespace foid::transport {

// The events of one job, as a client sees them. The reader is TRANSIENT_LOCAL and filtered to
// the job id, so a listener created after the job started still receives its latest state
// first while that is among the daemon's latest kJobEventHistory events (proto/qos.h); for an
// older job, ask for its status. One thread at a time; destroy it before its Participant.
class JobEventListener {
 public:
  JobEventListener(const Participant& participant, std::string job_id);
  ~JobEventListener();
  JobEventListener(JobEventListener&&) noexcept;
  JobEventListener& operator=(JobEventListener&&) noexcept;

  const std::string& job_id() const;

  // Waits up to `timeout` for an event not returned before; std::nullopt on timeout. Events
  // are KEEP_LAST 1: when several arrived since the last call, only the latest is returned.
  std::optional<JobEventMessage> WaitForEvent(std::chrono::milliseconds timeout);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foid::transport
