#include "tests/support/wait_until.h"

#include <algorithm>
#include <thread>

namespace foid::test_support {

bool WaitUntil(std::chrono::steady_clock::time_point deadline,
               const std::function<bool()>& predicate, std::chrono::milliseconds poll_interval) {
  for (;;) {
    if (predicate()) return true;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    const std::chrono::steady_clock::duration left = deadline - now;
    std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(poll_interval, left));
  }
}

}  // namespace foid::test_support
