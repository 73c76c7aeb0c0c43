#include "proto/wait_set.h"

#include <algorithm>

#include <dds/dds.h>

#include "proto/dds_error.h"

namespace foid::transport {

Clock::time_point DeadlineAfter(std::chrono::milliseconds timeout) {
  const Clock::time_point now = Clock::now();
  if (timeout <= std::chrono::milliseconds::zero()) return now;
  // Compare in the clock's own unit so that neither the cast nor the sum can overflow.
  const auto headroom = Clock::time_point::max() - now;
  if (std::chrono::duration_cast<std::chrono::milliseconds>(headroom) <= timeout) {
    return Clock::time_point::max();
  }
  return now + std::chrono::duration_cast<Clock::duration>(timeout);
}

WaitSet::WaitSet(EntityHandle participant)
    : waitset_(CheckDds(dds_create_waitset(participant), "dds_create_waitset")) {}

void WaitSet::Attach(EntityHandle condition) {
  CheckDds(dds_waitset_attach(waitset_.get(), condition, condition), "dds_waitset_attach");
}

std::int32_t WaitSet::WaitUntil(Clock::time_point deadline) {
  const auto remaining = std::max(Clock::duration::zero(), deadline - Clock::now());
  const dds_duration_t timeout_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(remaining).count();
  return CheckDds(dds_waitset_wait(waitset_.get(), nullptr, 0, timeout_ns), "dds_waitset_wait");
}

}  // namespace foid::transport
