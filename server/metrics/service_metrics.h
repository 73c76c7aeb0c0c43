#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "proto/wire_messages.h"
#include "server/metrics/histogram.h"
#include "server/worker/worker_pool.h"

namespace foid::server {

/// What foidd counts for /metrics (docs/service.md "Metrics"), fed by the daemon's threads
/// as things happen: units ending (the worker slots' threads), job events (the scheduler, the
/// request front, the admission thread), requests taken and answered. Every call takes one
/// mutex for a few map updates and never blocks on anything else, so no caller waits for a
/// scrape. Values only grow (counters and histograms) until the daemon restarts.
class ServiceMetrics {
 public:
  using Clock = std::chrono::steady_clock;

  /// Most requests remembered between being taken and answered (a submit waits in the
  /// admission queue, or is dropped unanswered when it is full and comes back with a resend);
  /// past it the oldest is forgotten and its answer not timed.
  static constexpr std::size_t kMaxRequestsInFlight = 4096;
  /// Most ended jobs kept for TakeEndedJobs between two scrapes; past it the oldest go unseen
  /// by the job-duration histogram (foid_jobs_ended_total still counts them).
  static constexpr std::size_t kMaxEndedJobsPending = 10000;

  struct Snapshot {
    std::map<std::string, Histogram> unit_seconds;      // by outcome
    std::map<std::string, std::uint64_t> worker_restarts;  // by reason
    std::map<std::string, Histogram> job_seconds;       // by final state
    std::map<std::string, std::uint64_t> jobs_ended;    // by final state
    std::map<std::pair<std::string, std::string>, std::uint64_t> requests;  // (method, status)
    std::map<std::string, Histogram> request_seconds;  // by method
  };

  /// A worker slot's task ended: its time in the slot, by outcome; a worker that did not
  /// complete its task (crashed, killed at its time limit or by a cancel) is restarted for the
  /// slot's next task, and counts as a restart.
  void UnitEnded(const TaskOutcome& outcome);
  /// A job event: a first terminal one counts the job as ended and queues it for its duration
  /// (TakeEndedJobs), which the store knows.
  void JobEvent(const transport::JobEventMessage& event);
  /// The request loop took a request (only a request's first copy starts its clock).
  void RequestTaken(const transport::RequestMessage& request, Clock::time_point at = Clock::now());
  /// Its reply was sent: counted by method and status, timed since it was taken.
  void RequestAnswered(const transport::ReplyMessage& reply, Clock::time_point at = Clock::now());

  /// The jobs ended since the last call, oldest first, for their durations (JobDuration).
  std::vector<std::string> TakeEndedJobs();
  /// A job that ended after running `run_seconds` (from its first start to its end).
  void JobDuration(const std::string& state, double run_seconds);

  Snapshot Read() const;

  /// The method as a label: one of the service's methods, else "other" (a hostile client
  /// must not be able to grow the metrics with names of its choosing).
  static std::string MethodLabel(const std::string& method);

 private:
  struct InFlight {
    std::string method;
    Clock::time_point taken;
  };

  mutable std::mutex mutex_;
  Snapshot values_;
  std::map<std::string, InFlight> in_flight_;  // by client id + request id
  std::deque<std::string> in_flight_order_;
  std::deque<std::string> ended_pending_;
  // Jobs already counted as ended, for the terminal events that repeat (a failed job's
  // cancel): the latest ones only, since a repeat follows its first at once.
  std::set<std::string> ended_seen_;
  std::deque<std::string> ended_seen_order_;
};

}  // namespace foid::server
