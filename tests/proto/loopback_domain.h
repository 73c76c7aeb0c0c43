#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace foid::transport::test_support {

// Points Cyclone DDS at the loopback-only test configuration and returns this process's own
// domain id, so that tests running in parallel never meet. Call before the first Participant.
//
// The id is claimed, not guessed: 1 + pid % 230 alone let two concurrent tests whose pids
// agree mod 230 share a domain (one test's client then met the other's service). Each id has
// a lock file; the process takes the first free one from its pid's id on, with flock, and
// holds it until it exits (the kernel drops the lock with the process, even on SIGKILL).
inline std::uint32_t UseLoopbackDomain() {
  setenv("CYCLONEDDS_URI", "file://" FOID_CYCLONEDDS_LOOPBACK_XML, /*overwrite=*/1);
  static const std::uint32_t claimed = [] {
    constexpr std::uint32_t kDomains = 230;  // ids 1..230 (tests/cyclonedds-loopback.xml)
    const std::uint32_t first = static_cast<std::uint32_t>(getpid()) % kDomains;
    for (std::uint32_t i = 0; i < kDomains; ++i) {
      const std::uint32_t domain = 1 + (first + i) % kDomains;
      const std::string path = "/tmp/foid-test-domain-" + std::to_string(domain) + ".lock";
      const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (flock(fd, LOCK_EX | LOCK_NB) == 0) return domain;  // fd kept open: the claim
      close(fd);
    }
    throw std::runtime_error("UseLoopbackDomain: all 230 test domains are taken");
  }();
  return claimed;
}

}  // namespace foid::transport::test_support
