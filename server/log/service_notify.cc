#include "server/log/service_notify.h"

#include <systemd/sd-daemon.h>

#include <cstdint>

#include "server/log/logger.h"

namespace foid::server {
namespace {

// sd_notify's failures are logged once each: a daemon outside systemd (no NOTIFY_SOCKET) gets
// 0, not an error, so a failure means a socket that systemd named but foidd cannot reach.
void Notify(const char* state, const char* event) {
  const int sent = sd_notify(/*unset_environment=*/0, state);
  if (sent < 0)
    Log(LogLevel::kWarning, event, std::string("could not notify systemd (") + state + ")",
        {{"errno", -sent}});
}

}  // namespace

ServiceNotifier::ServiceNotifier() {
  std::uint64_t watchdog_usec = 0;
  if (sd_watchdog_enabled(/*unset_environment=*/0, &watchdog_usec) > 0 && watchdog_usec > 0)
    ping_interval_ = std::chrono::microseconds(static_cast<long long>(watchdog_usec / 2));
}

void ServiceNotifier::Ready() { Notify("READY=1", "notify_ready_failed"); }

void ServiceNotifier::Stopping() { Notify("STOPPING=1", "notify_stopping_failed"); }

void ServiceNotifier::Heartbeat() {
  if (!ping_interval_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ping_ < *ping_interval_) return;
  last_ping_ = now;
  Notify("WATCHDOG=1", "notify_watchdog_failed");
}

}  // namespace foid::server
