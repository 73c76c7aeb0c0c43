#include "server/admission_queue.h"

#include <exception>

#include "server/log/logger.h"

namespace foid::server {
namespace {

std::string Key(const transport::RequestMessage& request) {
  return request.client_id + '\0' + request.request_id;
}

}  // namespace

AdmissionQueue::AdmissionQueue(Admit admit, Send send, AdmissionLimits limits)
    : admit_(std::move(admit)),
      send_(std::move(send)),
      limits_(limits),
      thread_([this] { Run(); }) {}

AdmissionQueue::~AdmissionQueue() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

AdmissionQueue::Outcome AdmissionQueue::Enqueue(transport::RequestMessage request) {
  {
    std::lock_guard lock(mutex_);
    const std::string key = Key(request);
    if (in_flight_.contains(key)) return Outcome::kDuplicate;
    if (queue_.size() >= limits_.submits ||
        queued_bytes_ + request.body.size() > limits_.body_bytes) {
      // One line when the queue fills, not one per dropped submit: a flood must not fill
      // the log either.
      if (dropped_++ == 0)
        Log(LogLevel::kWarning, "admission_queue_full",
            "the admission queue is full (" + std::to_string(queue_.size()) + " submits, " +
                std::to_string(queued_bytes_) +
                " bytes); submits are dropped until it drains, and their clients' resends "
                "bring them back",
            {{"submits", queue_.size()}, {"bytes", queued_bytes_}});
      return Outcome::kFull;
    }
    if (dropped_ != 0) {
      Log(LogLevel::kInfo, "admission_queue_drained",
          "the admission queue accepts submits again (" + std::to_string(dropped_) +
              " dropped while it was full)",
          {{"dropped", dropped_}});
      dropped_ = 0;
    }
    in_flight_.insert(key);
    queued_bytes_ += request.body.size();
    queue_.push_back(std::move(request));
  }
  wake_.notify_one();
  return Outcome::kQueued;
}

void AdmissionQueue::Run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (stopping_) return;
    transport::RequestMessage request = std::move(queue_.front());
    queue_.pop_front();
    queued_bytes_ -= request.body.size();
    lock.unlock();
    const transport::ReplyMessage reply = admit_(request);
    try {
      send_(reply);
    } catch (const std::exception& error) {
      // As on the request thread: the client resends, and the store knows the request id.
      Log(LogLevel::kWarning, "reply_send_failed",
          "could not send the reply to " + request.request_id + ": " + error.what(),
          {{"request_id", request.request_id}, {"error", error.what()}});
    }
    lock.lock();
    in_flight_.erase(Key(request));
  }
}

}  // namespace foid::server
