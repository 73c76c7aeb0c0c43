#include "server/http/guarded_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <string>

#include "server/http/request_guard.h"

namespace foid::server {
namespace {

using Clock = std::chrono::steady_clock;

int MillisecondsUntil(Clock::time_point deadline) {
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(left, 0, 60000));
}

bool WaitFor(int sock, short events, Clock::time_point deadline) {
  pollfd entry{sock, events, 0};
  while (true) {
    const int ready = poll(&entry, 1, MillisecondsUntil(deadline));
    if (ready > 0) return true;
    if (ready == 0 || errno != EINTR) return false;
  }
}

void AddressOf(const sockaddr_storage& address, std::string& ip, int& port) {
  char text[INET6_ADDRSTRLEN] = "";
  if (address.ss_family == AF_INET) {
    const auto& v4 = reinterpret_cast<const sockaddr_in&>(address);
    inet_ntop(AF_INET, &v4.sin_addr, text, sizeof text);
    port = ntohs(v4.sin_port);
  } else if (address.ss_family == AF_INET6) {
    const auto& v6 = reinterpret_cast<const sockaddr_in6&>(address);
    inet_ntop(AF_INET6, &v6.sin6_addr, text, sizeof text);
    port = ntohs(v6.sin6_port);
  }
  ip = text;
}

// The connection as cpp-httplib reads it: first the bytes the guard already read (the head,
// and whatever came with it), then the socket, every wait bounded by the connection's deadline.
class PrefixedSocketStream : public httplib::Stream {
 public:
  PrefixedSocketStream(int sock, std::string prefix, Clock::time_point deadline)
      : sock_(sock), prefix_(std::move(prefix)), deadline_(deadline) {}

  bool is_readable() const override {
    return offset_ < prefix_.size() || WaitFor(sock_, POLLIN, deadline_);
  }
  bool is_writable() const override { return WaitFor(sock_, POLLOUT, deadline_); }

  ssize_t read(char* ptr, size_t size) override {
    if (offset_ < prefix_.size()) {
      const std::size_t count = std::min(size, prefix_.size() - offset_);
      std::copy_n(prefix_.data() + offset_, count, ptr);
      offset_ += count;
      return static_cast<ssize_t>(count);
    }
    if (!WaitFor(sock_, POLLIN, deadline_)) return -1;
    return recv(sock_, ptr, size, 0);
  }

  ssize_t write(const char* ptr, size_t size) override {
    std::size_t sent = 0;
    while (sent < size) {
      if (!WaitFor(sock_, POLLOUT, deadline_)) return -1;
      const ssize_t count = send(sock_, ptr + sent, size - sent, MSG_NOSIGNAL);
      if (count < 0 && errno == EINTR) continue;
      if (count <= 0) return -1;
      sent += static_cast<std::size_t>(count);
    }
    return static_cast<ssize_t>(sent);
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (getpeername(sock_, reinterpret_cast<sockaddr*>(&address), &length) == 0)
      AddressOf(address, ip, port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (getsockname(sock_, reinterpret_cast<sockaddr*>(&address), &length) == 0)
      AddressOf(address, ip, port);
  }
  socket_t socket() const override { return sock_; }

 private:
  int sock_;
  std::string prefix_;
  std::size_t offset_ = 0;
  Clock::time_point deadline_;
};

void SendRefusal(int sock, int status, const char* reason, const std::string& body,
                 Clock::time_point deadline) {
  const std::string response = "HTTP/1.1 " + std::to_string(status) + " " + reason +
                               "\r\nContent-Type: text/plain; charset=utf-8\r\nContent-Length: " +
                               std::to_string(body.size() + 1) + "\r\nConnection: close\r\n\r\n" +
                               body + "\n";
  PrefixedSocketStream(sock, "", deadline).write(response.data(), response.size());
}

// Closes so that a response sent before the client finished sending still reaches it: a close
// with unread bytes would reset the connection and could discard the response. What the client
// still sends is read and dropped, within a bound.
void CloseGracefully(int sock) {
  shutdown(sock, SHUT_WR);
  const Clock::time_point deadline = Clock::now() + std::chrono::seconds(1);
  char sink[4096];
  for (std::size_t drained = 0; drained < (1u << 20) && WaitFor(sock, POLLIN, deadline);) {
    const ssize_t count = recv(sock, sink, sizeof sink, 0);
    if (count <= 0) break;
    drained += static_cast<std::size_t>(count);
  }
  close(sock);
}

}  // namespace

BoundedThreadPool::BoundedThreadPool(std::size_t threads, std::size_t max_waiting)
    : max_waiting_(max_waiting) {
  for (std::size_t k = 0; k < threads; ++k) threads_.emplace_back([this] { Run(); });
}

BoundedThreadPool::~BoundedThreadPool() { shutdown(); }

void BoundedThreadPool::enqueue(std::function<void()> task) {
  std::unique_lock lock(mutex_);
  task_taken_.wait(lock, [this] { return closing_ || waiting_.size() < max_waiting_; });
  waiting_.push_back(std::move(task));
  task_added_.notify_one();
}

void BoundedThreadPool::shutdown() {
  {
    std::lock_guard lock(mutex_);
    if (shut_down_) return;
    closing_ = shut_down_ = true;
  }
  task_added_.notify_all();
  task_taken_.notify_all();
  for (std::thread& thread : threads_)
    if (thread.joinable()) thread.join();
}

void BoundedThreadPool::Run() {
  while (true) {
    std::function<void()> task;
    {
      std::unique_lock lock(mutex_);
      task_added_.wait(lock, [this] { return shut_down_ || !waiting_.empty(); });
      if (waiting_.empty()) return;  // shut down, nothing left (each task closes its socket)
      task = std::move(waiting_.front());
      waiting_.pop_front();
    }
    task_taken_.notify_one();
    task();
  }
}

bool GuardedHttpServer::process_and_close_socket(socket_t sock) {
  // cpp-httplib accepts without SOCK_CLOEXEC: a gnuplot that a report starts meanwhile must not
  // inherit the connection and hold it open past its close.
  fcntl(sock, F_SETFD, FD_CLOEXEC);
  const Clock::time_point accepted = Clock::now();
  const Clock::time_point head_deadline = accepted + kHeadTimeout;
  const Clock::time_point deadline = accepted + kConnectionTimeout;
  std::string head;
  HeadState state = HeadState::kIncomplete;
  while (!stopping_.load() && state == HeadState::kIncomplete) {
    if (!WaitFor(sock, POLLIN, head_deadline)) {
      if (Clock::now() >= head_deadline)
        SendRefusal(sock, 408, "Request Timeout", "the request head took longer than 5 s", deadline);
      break;
    }
    char buffer[4096];
    const std::size_t room = kMaxHttpHeadBytes + 1 - head.size();
    const ssize_t count = recv(sock, buffer, std::min(sizeof buffer, room), 0);
    if (count < 0 && errno == EINTR) continue;
    if (count <= 0) break;
    head.append(buffer, static_cast<std::size_t>(count));
    state = ClassifyRequestHead(head);
  }
  if (state == HeadState::kRequestLineTooLong) {
    SendRefusal(sock, 414, "URI Too Long",
                "the request line exceeds " + std::to_string(kMaxHttpRequestLineBytes) + " bytes",
                deadline);
  } else if (state == HeadState::kHeadTooLarge) {
    SendRefusal(sock, 431, "Request Header Fields Too Large",
                "the request head exceeds " + std::to_string(kMaxHttpHeadBytes) + " bytes",
                deadline);
  } else if (state == HeadState::kComplete && !stopping_.load()) {
    PrefixedSocketStream stream(sock, std::move(head), deadline);
    bool connection_closed = false;
    process_request(stream, /*close_connection=*/true, connection_closed, nullptr);
  }
  CloseGracefully(sock);
  return true;
}

}  // namespace foid::server
