#pragma once

#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <utility>

namespace foid::server {

/// The HTML reports the dashboard drew lately, by job id. A finished job's result never
/// changes, so a report is drawn once (gnuplot, a second or more) and then served from here.
/// Drawing is serialized: one gnuplot at a time, whatever the number of requests. Thread-safe.
class ReportCache {
 public:
  static constexpr std::size_t kMaxReports = 16;
  static constexpr std::size_t kMaxBytes = 64u << 20;

  /// The report of `job_id`, drawn by `draw` if not kept (what `draw` throws goes through,
  /// and nothing is kept).
  std::string Get(const std::string& job_id, const std::function<std::string()>& draw);

 private:
  std::mutex mutex_;
  std::deque<std::pair<std::string, std::string>> reports_;  // newest last
  std::size_t bytes_ = 0;
};

}  // namespace foid::server
