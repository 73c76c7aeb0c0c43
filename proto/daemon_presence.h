#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "proto/participant.h"
#include "proto/wire_messages.h"

namespace foid::transport {

// A daemon's side of the announcement topic (kDaemonTopic, proto/foid.idl): its latest id,
// host and load, kept TRANSIENT_LOCAL for readers that join later. Destroying it (or
// Withdraw) disposes and unregisters the daemon's instance: readers see it leave at once.
// A daemon that dies without that is marked NOT_ALIVE_NO_WRITERS by DDS liveliness after
// kDaemonLease (proto/qos.h). Thread-safe as Cyclone's writes are.
class DaemonAnnouncer {
 public:
  explicit DaemonAnnouncer(const Participant& participant);
  ~DaemonAnnouncer();
  DaemonAnnouncer(DaemonAnnouncer&&) noexcept;
  DaemonAnnouncer& operator=(DaemonAnnouncer&&) noexcept;

  // Throws DdsError if the write fails.
  void Publish(const DaemonAnnouncementMessage& announcement);
  // Disposes and unregisters the last published instance (no-op before the first Publish).
  void Withdraw();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One daemon as a directory sees it.
struct DaemonEntry {
  DaemonAnnouncementMessage announcement;
  // False once the daemon withdrew (NOT_ALIVE_DISPOSED) or its writer's liveliness lapsed
  // (NOT_ALIVE_NO_WRITERS: it died, or its host went away).
  bool alive = false;
  // True when it withdrew (a clean stop: NOT_ALIVE_DISPOSED); false with !alive: its writer's
  // liveliness lapsed (NOT_ALIVE_NO_WRITERS).
  bool withdrawn = false;
};

// Everyone's view of the announcement topic: which daemons serve on the domain.
class DaemonDirectory {
 public:
  explicit DaemonDirectory(const Participant& participant);
  ~DaemonDirectory();
  DaemonDirectory(DaemonDirectory&&) noexcept;
  DaemonDirectory& operator=(DaemonDirectory&&) noexcept;

  // Every daemon this reader knows, alive or not, sorted by id.
  std::vector<DaemonEntry> Entries() const;
  // The alive ones, sorted by id.
  std::vector<DaemonAnnouncementMessage> Live() const;

  // Waits until at least one daemon is alive and the directory has settled: every matched
  // announcement writer has delivered its sample and no new one matched for `settle`
  // (discovery of several daemons completes within milliseconds of each other on one
  // network). True if a daemon is alive by then; false if none within `timeout`.
  bool WaitForDaemons(std::chrono::milliseconds timeout,
                      std::chrono::milliseconds settle = std::chrono::milliseconds(150)) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foid::transport
