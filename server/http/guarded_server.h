#pragma once

// cpp-httplib behind bounds of foidd's own: private to server/http (no other header includes
// <httplib.h>, so its macros and types stay out of the daemon).

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include <httplib.h>

namespace foid::server {

/// cpp-httplib's thread pool with a bound on the connections waiting for a thread: the
/// listener blocks while it is full, so that a flood of connections waits in the kernel's
/// listen backlog instead of taking file descriptors that SQLite, DDS and the workers' pipes
/// need.
class BoundedThreadPool : public httplib::TaskQueue {
 public:
  BoundedThreadPool(std::size_t threads, std::size_t max_waiting);
  ~BoundedThreadPool() override;

  void enqueue(std::function<void()> task) override;
  void shutdown() override;

 private:
  void Run();

  std::size_t max_waiting_;
  std::mutex mutex_;
  std::condition_variable task_added_, task_taken_;
  std::deque<std::function<void()>> waiting_;
  bool closing_ = false, shut_down_ = false;
  std::vector<std::thread> threads_;
};

/// An httplib::Server that reads each connection's request head itself, within bounds, before
/// cpp-httplib parses it: at most kMaxHttpHeadBytes (request_guard.h) and kHeadTimeout, else
/// 414 (request line), 431 (head) or 408 (too slow), then the connection is closed. cpp-httplib
/// itself bounds neither the number of header lines nor the time a head may take. One request
/// per connection; every connection ends by kConnectionTimeout.
class GuardedHttpServer : public httplib::Server {
 public:
  static constexpr std::chrono::seconds kHeadTimeout{5};
  static constexpr std::chrono::seconds kConnectionTimeout{30};

  /// From now on a connection is closed as soon as a thread takes it.
  void BeginStop() { stopping_.store(true); }

 private:
  bool process_and_close_socket(socket_t sock) override;

  std::atomic<bool> stopping_{false};
};

}  // namespace foid::server
