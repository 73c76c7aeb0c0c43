#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "proto/wire_messages.h"
#include "server/http/http_options.h"
#include "server/metrics/service_metrics.h"

namespace foid::server {

/// What the HTTP front reads of the daemon. The functions are called from the front's own
/// threads and must be thread-safe (the scheduler's worker counts, the spread coordinator's
/// peer list are).
struct HttpSources {
  std::string database_path;
  std::string daemon_id, host, version;
  double started_at = 0;  ///< unix seconds
  /// The daemon's counts; a scrape also times the jobs ended since the last one from the store.
  ServiceMetrics* metrics = nullptr;
  std::function<int()> workers, busy_workers;
  std::function<std::vector<transport::DaemonAnnouncementMessage>()> peers;
};

/// foidd's read-only HTTP server (docs/service.md "Metrics and dashboard"): /metrics, the
/// dashboard at /, /api/health, /api/jobs and /jobs/ID/report. It runs on threads of its own
/// and reads the database through a read-only connection of its own, so nothing it does
/// waits on, or holds up, the DDS request loop or the scheduler; a report is drawn by one
/// gnuplot at a time. Every request is bounded (request_guard.h, guarded_server.h).
class HttpFront {
 public:
  /// Binds the address and starts serving. Throws InvalidArgument for bad options and
  /// std::runtime_error if the address cannot be bound.
  HttpFront(const HttpOptions& options, HttpSources sources);
  ~HttpFront();  ///< Stops serving and joins its threads.
  HttpFront(const HttpFront&) = delete;
  HttpFront& operator=(const HttpFront&) = delete;

  int port() const;
  /// http://HOST:PORT/ as a browser would open it.
  std::string url() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foid::server
