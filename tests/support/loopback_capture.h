#pragma once

// Every frame that crosses the loopback interface while the capture runs, through an AF_PACKET
// socket (what tcpdump reads), so a test can tell what an eavesdropper on lo would see. Needs
// CAP_NET_RAW: Available() is false without it.

#include <arpa/inet.h>
#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <string>
#include <thread>

namespace foid::test_support {

class LoopbackCapture {
 public:
  LoopbackCapture() {
    socket_ = socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
    if (socket_ < 0) return;
    sockaddr_ll address{};
    address.sll_family = AF_PACKET;
    address.sll_protocol = htons(ETH_P_ALL);
    address.sll_ifindex = static_cast<int>(if_nametoindex("lo"));
    const int buffer = 16 << 20;  // a burst of fragments must not overflow the socket
    setsockopt(socket_, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
    if (address.sll_ifindex == 0 ||
        bind(socket_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
      close(socket_);
      socket_ = -1;
      return;
    }
    reader_ = std::thread([this] { Read(); });
  }
  ~LoopbackCapture() {
    Stop();
    if (socket_ >= 0) close(socket_);
  }
  LoopbackCapture(const LoopbackCapture&) = delete;
  LoopbackCapture& operator=(const LoopbackCapture&) = delete;

  bool Available() const { return socket_ >= 0; }

  /// Ends the capture (after draining what the socket still holds).
  void Stop() {
    stop_ = true;
    if (reader_.joinable()) reader_.join();
  }

  /// The frames captured so far, concatenated.
  std::string Bytes() {
    std::lock_guard lock(mutex_);
    return bytes_;
  }
  std::size_t frames() {
    std::lock_guard lock(mutex_);
    return frames_;
  }

 private:
  void Read() {
    char frame[65536 + 64];
    for (;;) {
      pollfd ready{socket_, POLLIN, 0};
      const int events = poll(&ready, 1, 50);
      if (events <= 0) {
        if (stop_) return;  // only once the socket is empty
        continue;
      }
      const ssize_t size = recv(socket_, frame, sizeof frame, 0);
      if (size <= 0) continue;
      std::lock_guard lock(mutex_);
      bytes_.append(frame, static_cast<std::size_t>(size));
      ++frames_;
    }
  }

  int socket_ = -1;
  std::atomic<bool> stop_{false};
  std::thread reader_;
  std::mutex mutex_;
  std::string bytes_;
  std::size_t frames_ = 0;
};

}  // namespace foid::test_support
