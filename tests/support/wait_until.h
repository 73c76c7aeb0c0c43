#pragma once

// The one polling wait of the tests: for a state that another thread or process reaches and
// that offers no signal to wait on (a status over DDS, a child's exit, a file in /proc).

#include <chrono>
#include <functional>

namespace foid::test_support {

/// How long WaitUntil sleeps between two looks: short beside any wait a test makes, long enough
/// that a poll over DDS or through a client program does not load the machine.
inline constexpr std::chrono::milliseconds kPollInterval{20};

/// Calls `predicate` until it returns true (true) or `deadline` passes (false), sleeping
/// `poll_interval` between calls. The predicate is called at least once, and once more at the
/// deadline, so a state reached during the last sleep still counts. The deadline is a guard
/// against a hang, never a measure of speed.
bool WaitUntil(std::chrono::steady_clock::time_point deadline,
               const std::function<bool()>& predicate,
               std::chrono::milliseconds poll_interval = kPollInterval);

}  // namespace foid::test_support
