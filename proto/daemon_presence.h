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

// Why DaemonDirectory::WaitForDaemons returned.
enum class DaemonsFound {
  kNone,       // no daemon was alive within the timeout
  kComplete,   // the peer lists are complete: every daemon they name is known
  kSettled,    // no new daemon matched for the settle window
  kAtTimeout,  // daemons were alive at the timeout, but the directory neither complete nor settled
};

// True when `entries` hold every daemon of the domain as far as the daemons themselves know:
// some daemon is alive, each alive daemon's announcement carries its peer list (an empty one
// means its own discovery had not settled when it announced), and every id those lists name
// has an entry, alive or gone. Then a reader need not wait to discover more: a client starts
// in the time discovery takes instead of a fixed settle window.
bool PeerListsComplete(const std::vector<DaemonEntry>& entries);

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

  // Waits until at least one daemon is alive and every matched announcement writer has
  // delivered its sample, and then until the directory is complete (PeerListsComplete) or,
  // failing that, until no new writer matched for `settle` (discovery of several daemons
  // completes within milliseconds of each other on one network). Returns why it stopped.
  DaemonsFound WaitForDaemons(std::chrono::milliseconds timeout,
                              std::chrono::milliseconds settle = std::chrono::milliseconds(150)) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foid::transport
