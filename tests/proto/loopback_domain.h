#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace foid::transport::test_support {

// Points Cyclone DDS at the loopback-only test configuration and returns this process's own
// domain id, so that tests running in parallel never meet. Call before the first Participant.
inline std::uint32_t UseLoopbackDomain() {
  setenv("CYCLONEDDS_URI", "file://" FOID_CYCLONEDDS_LOOPBACK_XML, /*overwrite=*/1);
  return 1 + static_cast<std::uint32_t>(getpid()) % 230;
}

}  // namespace foid::transport::test_support
