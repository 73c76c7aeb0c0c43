#include "server/metrics/histogram.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace foid::server {

Histogram::Histogram(std::vector<double> upper_bounds) : upper_bounds_(std::move(upper_bounds)) {
  if (upper_bounds_.empty()) throw std::invalid_argument("upper_bounds: must not be empty");
  for (std::size_t k = 0; k < upper_bounds_.size(); ++k) {
    if (!std::isfinite(upper_bounds_[k]) || (k > 0 && upper_bounds_[k] <= upper_bounds_[k - 1]))
      throw std::invalid_argument("upper_bounds: must be finite and strictly ascending");
  }
  bucket_counts_.assign(upper_bounds_.size() + 1, 0);
}

void Histogram::Observe(double value) {
  if (!(value >= 0)) value = 0;
  const auto bucket = std::lower_bound(upper_bounds_.begin(), upper_bounds_.end(), value);
  ++bucket_counts_[static_cast<std::size_t>(bucket - upper_bounds_.begin())];
  sum_ += value;
  ++count_;
}

std::vector<std::uint64_t> Histogram::CumulativeCounts() const {
  std::vector<std::uint64_t> cumulative(bucket_counts_.size());
  std::uint64_t running = 0;
  for (std::size_t k = 0; k < bucket_counts_.size(); ++k) cumulative[k] = running += bucket_counts_[k];
  return cumulative;
}

std::vector<double> WorkDurationBuckets() {
  return {0.01, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10, 30, 60, 300, 900, 3600};
}

std::vector<double> RequestDurationBuckets() {
  return {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5};
}

}  // namespace foid::server
