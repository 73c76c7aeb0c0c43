#include "server/metrics/metrics_exposition.h"

#include <array>
#include <utility>

#include "server/metrics/prometheus_text.h"

namespace foid::server {
namespace {

// Every family is written even before its first observation, so that a dashboard's query
// finds it at once; label sets seen so far follow.
void LabelledCounters(PrometheusText& text, const std::string& name, const std::string& label,
                      const std::map<std::string, std::uint64_t>& values) {
  for (const auto& [value, count] : values)
    text.Sample(name, {{label, value}}, static_cast<double>(count));
}

void LabelledHistograms(PrometheusText& text, const std::string& name, const std::string& label,
                        const std::map<std::string, Histogram>& values) {
  for (const auto& [value, histogram] : values)
    text.HistogramSamples(name, {{label, value}}, histogram);
}

}  // namespace

std::string ExposeMetrics(const ServiceMetrics::Snapshot& counts, const DaemonGauges& gauges) {
  PrometheusText text;
  text.Family("foid_jobs", "gauge", "Jobs in the database by state.");
  const std::array<std::pair<const char*, int>, 5> states{{{"queued", gauges.jobs.queued},
                                                           {"running", gauges.jobs.running},
                                                           {"done", gauges.jobs.done},
                                                           {"failed", gauges.jobs.failed},
                                                           {"cancelled", gauges.jobs.cancelled}}};
  for (const auto& [state, jobs] : states) text.Sample("foid_jobs", {{"state", state}}, jobs);

  text.Family("foid_queue_length", "gauge",
              "Jobs waiting for a worker (queued), as the daemon's announcement carries it.");
  text.Sample("foid_queue_length", {}, gauges.jobs.queued);
  text.Family("foid_workers", "gauge", "Worker processes (foidd --workers).");
  text.Sample("foid_workers", {}, gauges.workers);
  text.Family("foid_workers_busy", "gauge", "Worker processes running a unit now.");
  text.Sample("foid_workers_busy", {}, gauges.busy_workers);
  text.Family("foid_peers", "gauge", "Other live daemons of this version on the DDS domain.");
  text.Sample("foid_peers", {}, gauges.peers);

  text.Family("foid_jobs_ended_total", "counter",
              "Jobs that reached a final state since the daemon started, by that state.");
  LabelledCounters(text, "foid_jobs_ended_total", "state", counts.jobs_ended);
  text.Family("foid_job_duration_seconds", "histogram",
              "Wall time of a job from its first start to its end, by final state (jobs that "
              "never started are not observed).");
  LabelledHistograms(text, "foid_job_duration_seconds", "state", counts.job_seconds);
  text.Family("foid_unit_duration_seconds", "histogram",
              "Wall time of a unit of work in its worker slot, by outcome (completed, "
              "timed_out, crashed, cancelled).");
  LabelledHistograms(text, "foid_unit_duration_seconds", "outcome", counts.unit_seconds);
  text.Family("foid_worker_restarts_total", "counter",
              "Worker processes that died or were killed running a unit and are restarted "
              "for the slot's next unit, by reason.");
  LabelledCounters(text, "foid_worker_restarts_total", "reason", counts.worker_restarts);

  text.Family("foid_requests_total", "counter",
              "DDS requests answered, by method and reply status.");
  for (const auto& [key, count] : counts.requests)
    text.Sample("foid_requests_total", {{"method", key.first}, {"status", key.second}},
                static_cast<double>(count));
  text.Family("foid_request_duration_seconds", "histogram",
              "Time from the request loop taking a request (its first copy) to its reply "
              "being sent, by method.");
  LabelledHistograms(text, "foid_request_duration_seconds", "method", counts.request_seconds);

  text.Family("foid_database_size_bytes", "gauge", "Size of the SQLite database file.");
  text.Sample("foid_database_size_bytes", {}, static_cast<double>(gauges.database_bytes));
  text.Family("foid_database_wal_size_bytes", "gauge",
              "Size of the database's write-ahead log (the -wal file).");
  text.Sample("foid_database_wal_size_bytes", {}, static_cast<double>(gauges.wal_bytes));
  text.Family("foid_uptime_seconds", "gauge", "Seconds since this daemon started.");
  text.Sample("foid_uptime_seconds", {}, gauges.uptime_s);
  return text.text();
}

}  // namespace foid::server
