#include "proto/job_event_listener.h"

#include <dds/dds.h>

#include "proto/filtered_reader.h"
#include "proto/qos.h"
#include "proto/wait_set.h"
#include "proto/wire_codec.h"

namespace foid::transport {
namespace {

// Runs inside Cyclone for every job event reaching this reader (any thread): compares only.
bool IsEventOfJob(const void* sample, void* job_id) {
  const char* id = static_cast<const foid_wire_JobEvent*>(sample)->job_id;
  return id != nullptr && *static_cast<const std::string*>(job_id) == id;
}

}  // namespace

struct JobEventListener::Impl {
  Impl(EntityHandle participant, std::string id)
      : job_id(std::move(id)),
        events(participant, foid_wire_JobEvent_desc, kJobEventTopic, JobEventReaderQos().get(),
               IsEventOfJob, &job_id) {}

  std::string job_id;     // on the heap with the Impl: the filter points to it
  FilteredReader events;  // only the events of job_id
};

JobEventListener::JobEventListener(const Participant& participant, std::string job_id)
    : impl_(std::make_unique<Impl>(participant.handle(), std::move(job_id))) {}

JobEventListener::~JobEventListener() = default;
JobEventListener::JobEventListener(JobEventListener&&) noexcept = default;
JobEventListener& JobEventListener::operator=(JobEventListener&&) noexcept = default;

const std::string& JobEventListener::job_id() const { return impl_->job_id; }

std::optional<JobEventMessage> JobEventListener::WaitForEvent(std::chrono::milliseconds timeout) {
  const Clock::time_point deadline = DeadlineAfter(timeout);
  for (;;) {
    std::optional<JobEventMessage> latest;
    TakeEach(impl_->events.reader(), [&latest](const void* sample) {
      latest = FromWire(*static_cast<const foid_wire_JobEvent*>(sample));
    });
    if (latest) return latest;
    if (Clock::now() >= deadline) return std::nullopt;
    impl_->events.WaitForSamples(deadline);
  }
}

}  // namespace foid::transport
