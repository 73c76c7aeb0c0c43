#pragma once

#include <cstdint>
#include <vector>

namespace foid::server {

/// A Prometheus histogram's state: counts per bucket of fixed upper bounds (ascending, the
/// last bucket +Inf implied), their sum and count. Not thread-safe: its owner locks.
class Histogram {
 public:
  /// Throws std::invalid_argument unless `upper_bounds` is non-empty, finite and ascending.
  explicit Histogram(std::vector<double> upper_bounds);

  /// A negative or NaN value (a clock that stepped back) is counted as 0.
  void Observe(double value);

  const std::vector<double>& upper_bounds() const { return upper_bounds_; }
  /// Observations ≤ upper_bounds()[k], cumulative as the exposition format wants them.
  std::vector<std::uint64_t> CumulativeCounts() const;
  double sum() const { return sum_; }
  std::uint64_t count() const { return count_; }

 private:
  std::vector<double> upper_bounds_;
  std::vector<std::uint64_t> bucket_counts_;  // per bucket, not cumulative; the last is +Inf
  double sum_ = 0;
  std::uint64_t count_ = 0;
};

/// Buckets for work that takes from milliseconds to an hour (units, jobs), in seconds.
std::vector<double> WorkDurationBuckets();
/// Buckets for request round trips inside the daemon, 0.5 ms to 5 s, in seconds.
std::vector<double> RequestDurationBuckets();

}  // namespace foid::server
