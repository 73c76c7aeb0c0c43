#pragma once

// Separate "hosts" on one machine for the tests that run foidd and foid on different machines:
// N network namespaces, each with its own interface eth0 (10.77.0.<i+1>/24) on a bridge that
// lives in one more namespace (the "switch"), loopback up, no route to anywhere else. A
// process runs on a host through `ip netns exec`. Everything is removed when this goes, and
// leftovers of an earlier run that crashed (namespaces named after a process that no longer
// exists) at construction. Needs CAP_NET_ADMIN and CAP_SYS_ADMIN (`ip netns add` mounts).

#include <sys/types.h>

#include <cstddef>
#include <string>
#include <vector>

#include "tests/support/temp_directory.h"

namespace foid::test_support {

/// Empty when this process may make network namespaces; otherwise why not (the missing
/// capability, or the missing `ip` program and its Debian package).
std::string NetnsUnavailableReason();

class NetnsHosts {
 public:
  /// Makes `count` hosts (at most 200). Throws with the failing `ip` command's output.
  explicit NetnsHosts(std::size_t count);
  ~NetnsHosts();  ///< Kills what still runs in the namespaces, then deletes them.
  NetnsHosts(const NetnsHosts&) = delete;
  NetnsHosts& operator=(const NetnsHosts&) = delete;

  std::size_t size() const { return names_.size(); }
  const std::string& name(std::size_t host) const { return names_.at(host); }
  /// The IPv4 address of host `host`'s eth0, e.g. "10.77.0.1".
  std::string address(std::size_t host) const;

  /// Which peers a host's Cyclone DDS configuration lists.
  enum class Peers { kOtherHosts, kNone };
  /// Writes a Cyclone DDS configuration for `host`: its own interface by address, multicast
  /// off, unicast discovery to the other hosts' addresses (or to none); returns its path.
  std::string WriteDdsConfig(std::size_t host, Peers peers = Peers::kOtherHosts) const;

  /// `argv` run on `host` with CYCLONEDDS_URI set to `dds_config`:
  /// ip netns exec NAME env CYCLONEDDS_URI=file://CONFIG ARGV… (each program exec()s the next,
  /// so a child started with it keeps its pid).
  std::vector<std::string> Command(std::size_t host, const std::string& dds_config,
                                   const std::vector<std::string>& argv) const;

 private:
  std::string prefix_;  // "foidnet-<pid>-", every namespace's name starts with it
  std::string switch_;  // the namespace of the bridge
  std::vector<std::string> names_;
  TempDirectory folder_{"foid-netns"};  // the DDS configurations
};

}  // namespace foid::test_support
