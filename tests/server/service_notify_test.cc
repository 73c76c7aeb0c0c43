// foidd's sd_notify messages (server/log/service_notify.h), read from a unix datagram socket
// the test owns and names in NOTIFY_SOCKET, as systemd does for a Type=notify unit.

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/server/daemon_harness.h"
#include "tests/support/temp_directory.h"
#include "tests/support/wait_until.h"

namespace foid::testing {
namespace {

// The socket systemd would listen on; collects every datagram foidd sends.
class NotifySocket {
 public:
  explicit NotifySocket(std::string path) : path_(std::move(path)) {
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::strncpy(address.sun_path, path_.c_str(), sizeof address.sun_path - 1);
    if (fd_ < 0 || bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0)
      throw std::runtime_error("cannot bind " + path_ + ": " + std::strerror(errno));
  }
  ~NotifySocket() { close(fd_); }

  // Reads what arrived since the last call into messages().
  void Drain() {
    char buffer[4096];
    ssize_t got = 0;
    while ((got = recv(fd_, buffer, sizeof buffer, 0)) > 0) messages_.emplace_back(buffer, got);
  }
  bool Received(const std::string& message) {
    Drain();
    for (const std::string& one : messages_)
      if (one.find(message) != std::string::npos) return true;
    return false;
  }

 private:
  std::string path_;
  int fd_ = -1;
  std::vector<std::string> messages_;
};

TEST(ServiceNotifyTest, ReadyWatchdogAndStoppingReachTheNotifySocket) {
  test_support::TempDirectory folder("foidd-notify");
  NotifySocket socket(folder.File("notify"));
  // Set before the harness starts any thread; foidd inherits them. 200 ms: a ping every 100 ms.
  setenv("NOTIFY_SOCKET", folder.File("notify").c_str(), 1);
  setenv("WATCHDOG_USEC", "200000", 1);
  DaemonProcess daemon;
  daemon.Start();
  const auto within = [] { return std::chrono::steady_clock::now() + std::chrono::seconds(20); };
  EXPECT_TRUE(test_support::WaitUntil(within(), [&] { return socket.Received("READY=1"); }));
  EXPECT_TRUE(test_support::WaitUntil(within(), [&] { return socket.Received("WATCHDOG=1"); }));
  ASSERT_EQ(daemon.Stop(), 0);
  EXPECT_TRUE(test_support::WaitUntil(within(), [&] { return socket.Received("STOPPING=1"); }));
}

TEST(ServiceNotifyTest, NoWatchdogPingsWithoutWatchdogUsec) {
  test_support::TempDirectory folder("foidd-notify");
  NotifySocket socket(folder.File("notify"));
  setenv("NOTIFY_SOCKET", folder.File("notify").c_str(), 1);
  unsetenv("WATCHDOG_USEC");
  DaemonProcess daemon;
  daemon.Start();
  ASSERT_TRUE(test_support::WaitUntil(std::chrono::steady_clock::now() + std::chrono::seconds(20),
                                      [&] { return socket.Received("READY=1"); }));
  ASSERT_EQ(daemon.Stop(), 0);
  // STOPPING=1 is sent before the loop's last turn: every ping would have come before it.
  ASSERT_TRUE(socket.Received("STOPPING=1"));
  EXPECT_FALSE(socket.Received("WATCHDOG=1"));
}

}  // namespace
}  // namespace foid::testing
