#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "proto/wire_messages.h"

namespace foid::server {

/// How much an AdmissionQueue holds at most, besides the request in admission.
struct AdmissionLimits {
  std::size_t submits = 256;  ///< requests: submits, campaign starts and adds together
  std::size_t body_bytes = 4 * transport::kMaxBodyBytes;  ///< four of the largest bodies
};

/// Admits submits on a thread of its own, so that parsing, validating and committing the
/// largest spec foidd accepts (16 MiB, or 4000 unit rows) never holds up the requests behind
/// it on the request front's thread (bench/admission_bench.cc measures it). campaign_start and
/// campaign_add come here too (RequestHandlers::AdmittedMethod) and are called submits below:
/// an add parses the campaign's stored record and result and commits a spec as large.
///
/// `admit` computes a submit's reply (on the queue's thread; it must not throw), `send` sends
/// it (RequestServer::SendReply is thread-safe). One request id is admitted once: a resend
/// that arrives while its original is queued or being admitted is dropped, since the
/// original's reply answers it.
///
/// The queue is bounded, in submits and in body bytes, since any program on the DDS domain
/// may send submits faster than they are admitted: a submit that finds it full is dropped
/// unanswered, and its client's resend (every second, proto/request_client.h) brings it back
/// once the queue has drained. Nothing accepted is lost: a dropped submit was never
/// acknowledged.
class AdmissionQueue {
 public:
  using Admit = std::function<transport::ReplyMessage(const transport::RequestMessage&)>;
  using Send = std::function<void(const transport::ReplyMessage&)>;

  enum class Outcome { kQueued, kDuplicate, kFull };

  AdmissionQueue(Admit admit, Send send, AdmissionLimits limits = {});
  /// Stops after the submit being admitted, if any; submits still queued get no reply (their
  /// clients resend them to the next daemon, which admits each once by its request id).
  ~AdmissionQueue();
  AdmissionQueue(const AdmissionQueue&) = delete;
  AdmissionQueue& operator=(const AdmissionQueue&) = delete;

  /// Queues a submit; nothing is queued if its request id is already queued or in admission
  /// (kDuplicate), or if it would pass a limit (kFull).
  Outcome Enqueue(transport::RequestMessage request);

 private:
  void Run();

  Admit admit_;
  Send send_;
  AdmissionLimits limits_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<transport::RequestMessage> queue_;
  std::set<std::string> in_flight_;  // client id, NUL, request id of queued and admitted ones
  std::size_t queued_bytes_ = 0;     // of the bodies in queue_
  std::size_t dropped_ = 0;          // since the queue was last found full
  bool stopping_ = false;
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace foid::server
