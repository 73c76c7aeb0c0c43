#pragma once

#include <chrono>
#include <cstddef>

#include "server/store/stored_jobs.h"

namespace foid::server {

/// `foidd --retain DAYS` (docs/service.md "Retention and backup"): finished jobs older than
/// DAYS are pruned from the request loop, a batch of at most kBatchJobs (one transaction) at a
/// time so that no request waits behind a long delete. A sweep runs at start and then every
/// kInterval; a full batch is followed by the next one at the loop's next turn.
class RetentionSweep {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::minutes kInterval{10};
  static constexpr int kBatchJobs = 200;

  /// `retain_days` 0: keep every job (Run does nothing).
  explicit RetentionSweep(double retain_days) : retain_days_(retain_days) {}

  /// Prunes a batch if one is due and logs (server/log/logger.h) what it removed, or why it
  /// could not. Returns the number of jobs removed.
  std::size_t Run(store::StoredJobs jobs, Clock::time_point now);

 private:
  double retain_days_;
  Clock::time_point next_{};
};

}  // namespace foid::server
