#pragma once

#include <chrono>
#include <optional>

namespace foid::server {

/// foidd's messages to systemd (sd_notify(3); the unit is deploy/systemd/foidd.service,
/// docs/service.md "Run foidd under systemd"): READY=1 once the store is open and DDS is up,
/// WATCHDOG=1 from the request loop, STOPPING=1 when a stop begins. Without NOTIFY_SOCKET
/// (foidd not started by systemd) every call does nothing.
class ServiceNotifier {
 public:
  /// Reads WATCHDOG_USEC (sd_watchdog_enabled(3)): with it set, Heartbeat pings at half of it.
  ServiceNotifier();

  void Ready();
  void Stopping();
  /// A ping if half the watchdog interval has passed since the last: call it from the loop
  /// whose life the watchdog vouches for (Daemon::Serve's each_turn). One thread only.
  void Heartbeat();

  /// Half of WATCHDOG_USEC, if the watchdog is on.
  std::optional<std::chrono::microseconds> ping_interval() const { return ping_interval_; }

 private:
  std::optional<std::chrono::microseconds> ping_interval_;
  std::chrono::steady_clock::time_point last_ping_{};
};

}  // namespace foid::server
