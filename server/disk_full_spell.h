#pragma once

#include <chrono>
#include <optional>

namespace foid::server {

/// A spell of full-disk failures of the job store, as the scheduler lives through one: when it
/// began (so that it is logged once, not once per retry), when to retry next, and how long it
/// lasted. Retries back off from kFirstRetry, doubling up to kLongestRetry: a disk that stays
/// full costs about one failed write a second, and one that is freed is written to again
/// within kLongestRetry. Time is passed in, so that tests need no clock.
class DiskFullSpell {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr Clock::duration kFirstRetry = std::chrono::milliseconds(50);
  static constexpr Clock::duration kLongestRetry = std::chrono::seconds(1);

  /// A write failed at `now` because the disk is full. True when this begins a spell (the
  /// caller logs it). A failure of the pass that a due retry started doubles the wait; further
  /// failures before the next retry is due (the same pass) change nothing.
  bool Failed(Clock::time_point now);

  /// A retry pass ended at `now` without a full-disk failure: how long the spell lasted, if one
  /// was under way (it is then over).
  std::optional<Clock::duration> Ended(Clock::time_point now);

  /// True from the first failure until Ended.
  bool active() const { return began_.has_value(); }

  /// Whether the writes that failed may be tried again at `now` (always, outside a spell).
  bool RetryDue(Clock::time_point now) const { return !active() || now >= next_retry_; }

  /// When the next retry is due (meaningful only while active).
  Clock::time_point next_retry() const { return next_retry_; }

 private:
  std::optional<Clock::time_point> began_;
  Clock::duration wait_ = kFirstRetry;
  Clock::time_point next_retry_{};
};

}  // namespace foid::server
