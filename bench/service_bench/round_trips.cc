// a. Request-reply round trips of `health` (a COUNT query on SQLite) and `status` (one job
// lookup), one at a time, to a foidd child with one worker.
#include <string>
#include <utility>
#include <vector>

#include "bench/service_bench/measurements.h"

namespace foid::bench {
namespace {

json MeasureRoundTrips(FoiddSession& daemon, const std::string& method, const json& body,
                       const BenchOptions& options) {
  const std::string text = body.dump();
  for (int call = 0; call < options.warm_up_calls; ++call) daemon.CallText(method, text);
  std::vector<double> microseconds;
  microseconds.reserve(options.round_trips);
  std::size_t reply_bytes = 0;
  for (int call = 0; call < options.round_trips; ++call) {
    if (call % 256 == 0) ThrowIfStopRequested();
    const auto start = Clock::now();
    const auto reply = daemon.CallText(method, text, milliseconds(5000));
    microseconds.push_back(Microseconds(Clock::now() - start));
    if (reply.status != foid::transport::ReplyStatus::kOk)
      throw std::runtime_error(method + " failed: " + reply.error);
    reply_bytes = reply.body.size();
  }
  json stats = Percentiles(std::move(microseconds));
  stats["request_bytes"] = text.size();
  stats["reply_bytes"] = reply_bytes;
  return stats;
}

}  // namespace

json MeasureLatency(const BenchOptions& options) {
  std::cerr << "round trips: starting foidd --workers 1\n";
  FoiddSession daemon(options, 1);
  // `status` asks about a finished job, so that no work runs while it is measured.
  const std::string job = SubmitOne(daemon, DesignSpec(0));
  daemon.WaitForTerminalJobs(1, options.job_timeout_s, milliseconds(20));
  std::cerr << "round trips: " << options.round_trips << " × health, status\n";
  json report = {{"foidd_start_s", daemon.start_seconds()}, {"load_average", LoadAverage()}};
  report["health"] = MeasureRoundTrips(daemon, "health", json::object(), options);
  report["status"] = MeasureRoundTrips(daemon, "status", {{"job", job}}, options);
  return report;
}

}  // namespace foid::bench
