#include "tests/support/netns_hosts.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "tests/support/run_command.h"

namespace foid::test_support {
namespace {

constexpr std::string_view kPrefix = "foidnet-";
constexpr int kCapNetAdmin = 12;  // linux/capability.h
constexpr int kCapSysAdmin = 21;

std::string IpProgram() {
  for (const char* path : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}) {
    if (access(path, X_OK) == 0) return path;
  }
  return {};
}

// Runs `ip ARGUMENTS`; throws with its output when it fails.
std::string Ip(const std::string& arguments) {
  const std::string command = IpProgram() + " " + arguments;
  const CommandOutcome outcome = RunCommand(command + " 2>&1");
  if (outcome.exit_code != 0) {
    throw std::runtime_error("`" + command + "` failed: " + outcome.output);
  }
  return outcome.output;
}

// Kills every process in namespace `name`, then deletes it (errors ignored: best effort).
void Remove(const std::string& name) {
  const CommandOutcome pids = RunCommand(IpProgram() + " netns pids " + name + " 2>/dev/null");
  std::istringstream list(pids.output);
  for (pid_t pid = 0; list >> pid;) kill(pid, SIGKILL);
  RunCommand(IpProgram() + " netns delete " + name + " 2>/dev/null");
}

// Namespaces of an earlier run whose process is gone ("foidnet-<pid>-…" with no such pid).
void RemoveLeftovers() {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/run/netns", error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(kPrefix, 0) != 0) continue;
    const pid_t owner = static_cast<pid_t>(std::atol(name.c_str() + kPrefix.size()));
    if (owner > 0 && kill(owner, 0) != 0 && errno == ESRCH) Remove(name);
  }
}

}  // namespace

std::string NetnsUnavailableReason() {
  if (IpProgram().empty()) return "no `ip` program (Debian package iproute2)";
  std::ifstream status("/proc/self/status");
  std::string line;
  std::uint64_t effective = 0;
  while (std::getline(status, line)) {
    if (line.rfind("CapEff:", 0) == 0) effective = std::stoull(line.substr(7), nullptr, 16);
  }
  std::string missing;
  if ((effective >> kCapNetAdmin & 1U) == 0) missing += " CAP_NET_ADMIN";
  if ((effective >> kCapSysAdmin & 1U) == 0) missing += " CAP_SYS_ADMIN";
  if (!missing.empty()) {
    return "making network namespaces (ip netns add) needs" + missing + ", which this process lacks";
  }
  return {};
}

NetnsHosts::NetnsHosts(std::size_t count)
    : prefix_(std::string(kPrefix) + std::to_string(getpid()) + "-"), switch_(prefix_ + "switch") {
  if (count == 0 || count > 200) throw std::invalid_argument("NetnsHosts: count must be 1..200");
  RemoveLeftovers();
  // Also what a previous NetnsHosts of this same process may have left.
  Remove(switch_);
  try {
    Ip("netns add " + switch_);
    Ip("-n " + switch_ + " link add br0 type bridge");
    Ip("-n " + switch_ + " link set br0 up");
    for (std::size_t host = 0; host < count; ++host) {
      const std::string name = prefix_ + std::to_string(host);
      Remove(name);
      Ip("netns add " + name);
      names_.push_back(name);
      const std::string port = "port" + std::to_string(host);
      // One veth pair: eth0 on the host, its peer a port of the bridge.
      Ip("link add eth0 netns " + name + " type veth peer name " + port + " netns " + switch_);
      Ip("-n " + switch_ + " link set " + port + " master br0 up");
      Ip("-n " + name + " addr add " + address(host) + "/24 dev eth0");
      Ip("-n " + name + " link set eth0 up");
      Ip("-n " + name + " link set lo up");
    }
  } catch (...) {
    for (const std::string& name : names_) Remove(name);
    Remove(switch_);
    throw;
  }
}

NetnsHosts::~NetnsHosts() {
  for (const std::string& name : names_) Remove(name);
  Remove(switch_);
}

std::string NetnsHosts::address(std::size_t host) const {
  return "10.77.0." + std::to_string(host + 1);
}

std::string NetnsHosts::WriteDdsConfig(std::size_t host, Peers peers) const {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<CycloneDDS xmlns=\"https://cdds.io/config\">\n  <Domain id=\"any\">\n"
      << "    <General>\n      <Interfaces>\n        <NetworkInterface address=\""
      << address(host) << "\"/>\n      </Interfaces>\n"
      << "      <AllowMulticast>false</AllowMulticast>\n    </General>\n"
      << "    <Discovery>\n      <ParticipantIndex>auto</ParticipantIndex>\n"
      << "      <MaxAutoParticipantIndex>9</MaxAutoParticipantIndex>\n";
  if (peers == Peers::kOtherHosts && size() > 1) {
    xml << "      <Peers>\n";
    for (std::size_t other = 0; other < size(); ++other) {
      if (other != host) xml << "        <Peer address=\"" << address(other) << "\"/>\n";
    }
    xml << "      </Peers>\n";
  }
  xml << "    </Discovery>\n"
      << "    <Internal>\n      <Watermarks>\n        <WhcHigh>64MiB</WhcHigh>\n"
      << "      </Watermarks>\n    </Internal>\n  </Domain>\n</CycloneDDS>\n";
  const std::string path = folder_.File(
      name(host) + (peers == Peers::kOtherHosts ? "-peers" : "-no-peers") + ".xml");
  std::ofstream(path) << xml.str();
  return path;
}

std::vector<std::string> NetnsHosts::Command(std::size_t host, const std::string& dds_config,
                                             const std::vector<std::string>& argv) const {
  std::vector<std::string> command = {IpProgram(), "netns", "exec", name(host), "/usr/bin/env",
                                      "CYCLONEDDS_URI=file://" + dds_config};
  command.insert(command.end(), argv.begin(), argv.end());
  return command;
}

}  // namespace foid::test_support
