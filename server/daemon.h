#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "proto/wire_messages.h"
#include "server/http/http_options.h"
#include "server/job_admission.h"

namespace foid::server {

/// foidd's configuration: the command line (`foidd --help`) maps onto these one to one.
struct DaemonOptions {
  std::string database_path = "foid.sqlite";
  /// This daemon's id among several on one domain; empty: DefaultDaemonId(database_path)
  /// (server/daemon_id.h), stable across restarts.
  std::string daemon_id;
  /// How long after its start the daemon's discovery of its peers counts as settled: at a
  /// start with unfinished jobs, the wait for peers' announcements before asking them for
  /// copies of those jobs (server/peer_reconcile.h); and from then on its announcement lists
  /// the peers it sees, which lets a client stop waiting for more (proto/daemon_presence.h).
  double peer_discovery_s = 1.0;
  int workers = 2;
  std::optional<std::uint32_t> domain_id;  ///< Unset: CYCLONEDDS_URI's domain (default 0).
  /// Non-empty: the daemon's DDS Security identity folder (`foid security init DIR` writes
  /// DIR/daemon); read once at start, so a revocation takes effect at the next start.
  std::string security_folder;
  std::string worker_executable;           ///< foid-worker; default: next to foidd.
  std::size_t worker_memory_limit_mib = 4096;  ///< RLIMIT_AS per worker; 0 = none.
  /// --runs-per-unit (exact_units_by_samples false once it is given) and --default-time-limit.
  AdmissionPolicy admission;
  /// --http, --http-token: off unless http.listen is set (server/http/http_front.h).
  HttpOptions http;
  /// --retain DAYS: finished jobs older than this are pruned (server/retention_sweep.h); 0 keeps
  /// every job.
  double retain_days = 0;
};

/// The daemon, assembled: takes the database lock, opens and migrates the store, re-queues the
/// jobs a crash left running, starts the scheduler and its workers, and answers requests until
/// `Stop()`. Throws (StoreError, DdsError, std::invalid_argument) if it cannot start; once
/// running, a failing request only ever fails that request.
class Daemon {
 public:
  explicit Daemon(DaemonOptions options);
  ~Daemon();
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;

  /// Serves until Stop(); then stops the scheduler (running units go back to the queue).
  /// `each_turn`, if given, runs once per turn of the request loop (at least every 0.5 s):
  /// the systemd watchdog's proof that the loop is alive (server/log/service_notify.h).
  void Serve(const std::function<void()>& each_turn = {});
  /// Thread-safe; not async-signal-safe (call it from a thread that waited for the signal).
  void Stop();

 private:
  struct Parts;
  // Answers one request (a submit through the admission queue) and sends its reply.
  void ServeOne(transport::RequestMessage request);

  std::unique_ptr<Parts> parts_;
  std::atomic<bool> stop_requested_{false};
};

}  // namespace foid::server
