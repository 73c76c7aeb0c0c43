#include "server/admission_queue.h"

#include <exception>
#include <iostream>

namespace foid::server {
namespace {

std::string Key(const transport::RequestMessage& request) {
  return request.client_id + '\0' + request.request_id;
}

}  // namespace

AdmissionQueue::AdmissionQueue(Admit admit, Send send)
    : admit_(std::move(admit)), send_(std::move(send)), thread_([this] { Run(); }) {}

AdmissionQueue::~AdmissionQueue() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

bool AdmissionQueue::Enqueue(transport::RequestMessage request) {
  {
    std::lock_guard lock(mutex_);
    if (!in_flight_.insert(Key(request)).second) return false;
    queue_.push_back(std::move(request));
  }
  wake_.notify_one();
  return true;
}

void AdmissionQueue::Run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (stopping_) return;
    transport::RequestMessage request = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    const transport::ReplyMessage reply = admit_(request);
    try {
      send_(reply);
    } catch (const std::exception& error) {
      // As on the request thread: the client resends, and the store knows the request id.
      std::cerr << "foidd: could not send the reply to " << request.request_id << ": "
                << error.what() << "\n";
    }
    lock.lock();
    in_flight_.erase(Key(request));
  }
}

}  // namespace foid::server
