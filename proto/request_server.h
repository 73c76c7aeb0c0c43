#pragma once

#include <chrono>
#include <memory>
#include <vector>

#include "proto/participant.h"
#include "proto/wire_messages.h"

namespace foid::transport {

// The daemon's end of the service: reads requests, writes replies and job events.
//
// Wake, SendReply and PublishJobEvent may be called from any thread; WaitForRequests from one
// thread at a time. Destroy the server before its Participant.
class RequestServer {
 public:
  // How long the last event of a finished job stays published (for late listeners) before
  // DisposeFinishedJobEvents unregisters its instance. `foid wait` also polls status, so a
  // listener that comes later still learns the end.
  static constexpr std::chrono::milliseconds kFinishedEventGrace{std::chrono::seconds(60)};

  explicit RequestServer(const Participant& participant,
                         std::chrono::milliseconds finished_event_grace = kFinishedEventGrace);
  ~RequestServer();
  RequestServer(RequestServer&&) noexcept;
  RequestServer& operator=(RequestServer&&) noexcept;

  // Blocks until requests arrive, Wake() is called, or `timeout` passes; returns every request
  // taken (possibly none: after a Wake, a timeout, or only an unregister notice), from
  // kControlTopic (on_control_topic set) and kRequestTopic. A Wake that
  // came while no one was waiting makes the next call return at once.
  std::vector<RequestMessage> WaitForRequests(std::chrono::milliseconds timeout);

  // Thread-safe (a guard condition in the waitset); safe in the thread that handles SIGTERM,
  // not inside an async signal handler.
  void Wake();

  // Writes the reply (a sample of the keyless Reply topic, proto/foid.idl, so nothing per
  // request stays in the writer). Throws DdsError if the write fails: then the
  // reply is lost, and the client's resend asks again. DDS_RETCODE_TIMEOUT means flow control
  // held the write for the reliable max_blocking_time (1 s): some reader has not acknowledged
  // more than Cyclone's Internal/Watermarks/WhcHigh bytes (default 500 kB), e.g. a large reply
  // still in flight or a client that died mid-transfer and whose lease has not yet expired.
  void SendReply(const ReplyMessage& reply);

  // The latest state of a job: KEEP_LAST 1 per job id, TRANSIENT_LOCAL, so a late listener
  // still gets it. A final state (done, failed, cancelled) starts the job's grace period.
  void PublishJobEvent(const JobEventMessage& event);

  // Unregisters (and so disposes) the event instances of jobs whose final state was published
  // more than the grace period ago, so that a daemon that has finished 10^5 jobs does not keep
  // 10^5 instances in its writer, nor make every listener's reader hold them. Returns how
  // many it removed. Any thread; the daemon calls it from its request loop.
  int DisposeFinishedJobEvents();

  // Job ids whose event instance is registered now (published and not yet disposed).
  int job_event_instances() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foid::transport
