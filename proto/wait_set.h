#pragma once

#include <chrono>
#include <cstdint>

#include "proto/dds_entity.h"

// Internal to foid_transport: a DDS waitset waited on until a steady_clock deadline.
namespace foid::transport {

using Clock = std::chrono::steady_clock;

// now + timeout, saturating (a timeout of milliseconds::max() waits "forever"); a negative
// timeout is treated as zero.
Clock::time_point DeadlineAfter(std::chrono::milliseconds timeout);

class WaitSet {
 public:
  explicit WaitSet(EntityHandle participant);

  // Attaches a condition (read/guard condition, or an entity whose status mask is set).
  void Attach(EntityHandle condition);
  // Blocks until an attached condition triggers or `deadline` passes (returns at once if one
  // has triggered already). Returns the number of triggered conditions, 0 on timeout.
  std::int32_t WaitUntil(Clock::time_point deadline);

 private:
  DdsEntity waitset_;
};

}  // namespace foid::transport
