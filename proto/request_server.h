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
// thread at a time. Destroy the server before its Participant. Each of the two request readers
// is taken by a thread of the server's own, so that copying a large request out of DDS never
// holds up WaitForRequests' caller or the other topic's requests.
//
// daemon_id: this daemon's id. A request whose target is another daemon's id is dropped (it is
// that daemon's); an empty target is for any daemon. Every reply carries daemon_id. A server
// without an id (a test service) takes every request.
class RequestServer {
 public:
  explicit RequestServer(const Participant& participant, std::string daemon_id = "");
  ~RequestServer();
  RequestServer(RequestServer&&) noexcept;
  RequestServer& operator=(RequestServer&&) noexcept;

  // Blocks until requests arrive, Wake() is called, or `timeout` passes; returns every request
  // taken (possibly none: after a Wake, a timeout, or only an unregister notice), from
  // kControlTopic (on_control_topic set) and kRequestTopic, addressed to this daemon or to
  // any. A Wake that
  // came while no one was waiting makes the next call return at once.
  std::vector<RequestMessage> WaitForRequests(std::chrono::milliseconds timeout);

  // Thread-safe; safe in the thread that handles SIGTERM, not inside an async signal handler.
  void Wake();

  // Writes the reply (a sample of the keyless Reply topic, proto/foid.idl, so nothing per
  // request stays in the writer), through the small or the large replies' writer by its size
  // (proto/qos.h: each keeps only its latest few, so a reader that never acknowledges cannot
  // hold it). Throws DdsError if the write fails: then the reply is lost, and the client's
  // resend asks again. DDS_RETCODE_TIMEOUT means flow control held the write for the reliable
  // max_blocking_time (1 s): the replies a writer keeps exceed Cyclone's
  // Internal/Watermarks/WhcHigh (500 kB by default, 64 MiB in foid's configurations) and are
  // not all acknowledged yet. The reply's daemon field is set to this daemon's id.
  void SendReply(ReplyMessage reply);

  // A job's new state, on the keyless JobEvent topic: the writer keeps the latest
  // kJobEventHistory events of all jobs (TRANSIENT_LOCAL), so a listener that joins while its
  // job is busy still gets the job's latest event if it is among them, and the daemon holds
  // the same bounded history whether it has run ten jobs or 10^6. `foid wait` also asks for
  // the status, so a listener whose job's events are older learns the state from that.
  void PublishJobEvent(const JobEventMessage& event);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foid::transport
