#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "proto/wire_messages.h"

namespace foid::server {

/// Admits submits on a thread of its own, so that parsing, validating and committing the
/// largest spec foidd accepts (16 MiB, or 4000 unit rows) never holds up the requests behind
/// it on the request front's thread (bench/admission_bench.cc measures it).
///
/// `admit` computes a submit's reply (on the queue's thread; it must not throw), `send` sends
/// it (RequestServer::SendReply is thread-safe). One request id is admitted once: a resend
/// that arrives while its original is queued or being admitted is dropped, since the
/// original's reply answers it.
class AdmissionQueue {
 public:
  using Admit = std::function<transport::ReplyMessage(const transport::RequestMessage&)>;
  using Send = std::function<void(const transport::ReplyMessage&)>;

  AdmissionQueue(Admit admit, Send send);
  /// Stops after the submit being admitted, if any; submits still queued get no reply (their
  /// clients resend them to the next daemon, which admits each once by its request id).
  ~AdmissionQueue();
  AdmissionQueue(const AdmissionQueue&) = delete;
  AdmissionQueue& operator=(const AdmissionQueue&) = delete;

  /// Queues a submit; false (and nothing queued) if its request id is already queued or in
  /// admission.
  bool Enqueue(transport::RequestMessage request);

 private:
  void Run();

  Admit admit_;
  Send send_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<transport::RequestMessage> queue_;
  std::set<std::string> in_flight_;  // client id, NUL, request id of queued and admitted ones
  bool stopping_ = false;
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace foid::server
