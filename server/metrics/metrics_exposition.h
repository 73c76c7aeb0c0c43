#pragma once

#include <cstdint>
#include <string>

#include "server/metrics/service_metrics.h"
#include "server/store/job_records.h"

namespace foid::server {

/// What /metrics reads at the moment of the scrape, beside ServiceMetrics's counts.
struct DaemonGauges {
  store::StateCounts jobs;
  int workers = 0, busy_workers = 0;
  int peers = 0;  ///< live peers of this daemon's version (not counting itself)
  std::int64_t database_bytes = 0, wal_bytes = 0;
  double uptime_s = 0;
};

/// The whole /metrics page in Prometheus's text format 0.0.4: every family named foid_*, its
/// unit in its name (_seconds, _bytes, _total for counters), with HELP and TYPE lines. The
/// families and their labels are listed in docs/service.md "Metrics".
std::string ExposeMetrics(const ServiceMetrics::Snapshot& counts, const DaemonGauges& gauges);

}  // namespace foid::server
