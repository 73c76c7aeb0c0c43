#include "server/metrics/service_metrics.h"

#include <array>
#include <optional>
#include <string_view>

#include "server/store/job_state.h"

namespace foid::server {
namespace {

constexpr std::size_t kEndedSeenKept = 4096;

std::string OutcomeLabel(TaskOutcomeKind kind) {
  switch (kind) {
    case TaskOutcomeKind::kCompleted: return "completed";
    case TaskOutcomeKind::kTimedOut: return "timed_out";
    case TaskOutcomeKind::kCrashed: return "crashed";
    case TaskOutcomeKind::kCancelled: return "cancelled";
  }
  return "other";
}

// An event's state as published (store::ToString(JobState)); anything else is no end.
bool IsTerminalState(std::string_view text) {
  const std::optional<store::JobState> state = store::JobStateFromString(text);
  return state && store::IsTerminal(*state);
}

std::string RequestKey(const std::string& client_id, const std::string& request_id) {
  return client_id + '\n' + request_id;
}

Histogram& HistogramOf(std::map<std::string, Histogram>& histograms, const std::string& label,
                       std::vector<double> (*buckets)()) {
  auto found = histograms.find(label);
  if (found == histograms.end()) found = histograms.emplace(label, Histogram(buckets())).first;
  return found->second;
}

}  // namespace

std::string ServiceMetrics::MethodLabel(const std::string& method) {
  static constexpr std::array<std::string_view, 11> kMethods{
      "submit", "status", "result", "list", "query", "cancel", "health", "find_requests",
      "campaign_start", "campaign_add", "campaign_show"};
  for (std::string_view known : kMethods)
    if (method == known) return method;
  return "other";
}

void ServiceMetrics::UnitEnded(const TaskOutcome& outcome) {
  const std::string label = OutcomeLabel(outcome.kind);
  std::lock_guard lock(mutex_);
  HistogramOf(values_.unit_seconds, label, WorkDurationBuckets).Observe(outcome.seconds);
  if (outcome.kind != TaskOutcomeKind::kCompleted) ++values_.worker_restarts[label];
}

void ServiceMetrics::JobEvent(const transport::JobEventMessage& event) {
  if (!IsTerminalState(event.state)) return;
  std::lock_guard lock(mutex_);
  if (!ended_seen_.insert(event.job_id).second) return;
  ended_seen_order_.push_back(event.job_id);
  if (ended_seen_order_.size() > kEndedSeenKept) {
    ended_seen_.erase(ended_seen_order_.front());
    ended_seen_order_.pop_front();
  }
  ++values_.jobs_ended[event.state];
  ended_pending_.push_back(event.job_id);
  if (ended_pending_.size() > kMaxEndedJobsPending) ended_pending_.pop_front();
}

void ServiceMetrics::RequestTaken(const transport::RequestMessage& request, Clock::time_point at) {
  const std::string key = RequestKey(request.client_id, request.request_id);
  std::lock_guard lock(mutex_);
  if (!in_flight_.emplace(key, InFlight{MethodLabel(request.method), at}).second) return;
  in_flight_order_.push_back(key);
  while (in_flight_order_.size() > kMaxRequestsInFlight) {
    in_flight_.erase(in_flight_order_.front());
    in_flight_order_.pop_front();
  }
}

void ServiceMetrics::RequestAnswered(const transport::ReplyMessage& reply, Clock::time_point at) {
  const std::string key = RequestKey(reply.client_id, reply.request_id);
  std::lock_guard lock(mutex_);
  const auto found = in_flight_.find(key);
  if (found == in_flight_.end()) return;  // forgotten (kMaxRequestsInFlight) or answered twice
  const InFlight request = found->second;
  in_flight_.erase(found);
  // The order queue keeps the key until it reaches the front; erasing a missing key is a no-op.
  ++values_.requests[{request.method, transport::ToString(reply.status)}];
  HistogramOf(values_.request_seconds, request.method, RequestDurationBuckets)
      .Observe(std::chrono::duration<double>(at - request.taken).count());
}

std::vector<std::string> ServiceMetrics::TakeEndedJobs() {
  std::lock_guard lock(mutex_);
  std::vector<std::string> ended(ended_pending_.begin(), ended_pending_.end());
  ended_pending_.clear();
  return ended;
}

void ServiceMetrics::JobDuration(const std::string& state, double run_seconds) {
  std::lock_guard lock(mutex_);
  HistogramOf(values_.job_seconds, state, WorkDurationBuckets).Observe(run_seconds);
}

ServiceMetrics::Snapshot ServiceMetrics::Read() const {
  std::lock_guard lock(mutex_);
  return values_;
}

}  // namespace foid::server
