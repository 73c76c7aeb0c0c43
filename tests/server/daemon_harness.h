#pragma once

// The real foidd, run as a child process on a fresh SQLite file in a temporary folder and on a
// DDS domain of this test process's own (loopback only), plus the calls the tests make on it.

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "proto/participant.h"
#include "proto/request_client.h"
#include "tests/support/temp_directory.h"

namespace foid::testing {

/// Points CYCLONEDDS_URI at tests/cyclonedds-loopback.xml and returns this process's domain id.
std::uint32_t UseLoopbackDomain();

/// Runs a program to completion; stdout captured, stderr to a file in `folder`.
struct ProgramRun {
  int exit_code = -1;
  std::string out;
  bool timed_out = false;  ///< killed at its time limit; `out` ends with the threads' stacks
};
ProgramRun RunProgram(const std::vector<std::string>& arguments);
/// As above, but a program still running after `time_limit` is killed (SIGKILL) once gdb has
/// printed the stacks of its threads and of the processes `trace_also` into `out`: a test that
/// would hang fails and says where.
ProgramRun RunProgram(const std::vector<std::string>& arguments,
                      std::optional<std::chrono::milliseconds> time_limit,
                      const std::vector<int>& trace_also);

/// The `foid` client against the test domain.
ProgramRun RunClient(std::vector<std::string> arguments, std::uint32_t domain);

nlohmann::json ReadExample(const std::string& name);
/// Writes `spec` to a file in `folder` and returns its path.
std::string WriteSpec(const std::filesystem::path& folder, const std::string& name,
                      const nlohmann::json& spec);

/// A result without what differs between two runs of the same spec: the job id, the daemon
/// that ran it, wall-clock timing, and the SDP solver's own time.
nlohmann::json WithoutTimes(nlohmann::json result);

class DaemonProcess {
 public:
  /// Makes a temporary folder for the database and the log; does not start foidd.
  DaemonProcess();
  ~DaemonProcess();  ///< Kills foidd if it still runs, removes the folder.

  /// The DDS Security identity folder of this harness's own participant (the one Call and
  /// Start's health check use); empty, the default: none. Call before the first Start.
  void UseSecurity(std::string identity_folder) { security_folder_ = std::move(identity_folder); }

  /// foidd started as `launcher` followed by its command line (e.g. NetnsHosts::Command, to run
  /// it on another network namespace), and `healthy` asked instead of this process's own
  /// participant whether it answers (that participant cannot reach another namespace).
  /// Call before Start.
  void UseLauncher(std::function<std::vector<std::string>(std::vector<std::string>)> launcher,
                   std::function<bool()> healthy) {
    launcher_ = std::move(launcher);
    healthy_ = std::move(healthy);
  }

  /// Runs foidd as `--daemon-id ID`, and addresses Call and Start's health check to that id,
  /// so that several DaemonProcess on one domain (tests/server/multi_daemon_*) each reach
  /// their own. Empty, the default: foidd's default id, calls to any daemon.
  void UseDaemonId(std::string id) { daemon_id_ = std::move(id); }
  const std::string& daemon_id() const { return daemon_id_; }

  /// Starts foidd and waits until it answers `health`. Extra arguments are appended.
  void Start(const std::vector<std::string>& extra_arguments = {});
  /// SIGTERM, and waits for a clean exit; returns the exit status.
  int Stop();
  /// SIGKILL, as a crash would.
  void Kill();
  bool Running();

  /// A raw request over DDS (the tests of malformed input need to send what `foid` refuses);
  /// not with UseLauncher, which leaves this process without a participant (throws).
  struct Reply {
    int status = -1;  // ReplyStatus, -1: no reply
    std::string error;
    nlohmann::json body;
  };
  Reply Call(const std::string& method, const std::string& body,
             std::chrono::milliseconds timeout = std::chrono::seconds(20));

  /// foidd's --db: `path` instead of foid.sqlite in folder() (a file on a disk of the test's
  /// own, tests/server/daemon_disk_full_test.cc). Call before Start.
  void UseDatabase(std::string path) { database_ = std::move(path); }

  std::uint32_t domain() const { return domain_; }
  /// foidd's process id while it runs (its /proc entry: memory), else -1.
  pid_t pid() const { return pid_; }
  const std::filesystem::path& folder() const { return folder_.path(); }
  std::string database() const {
    return database_.empty() ? folder_.File("foid.sqlite") : database_;
  }
  std::string Log() const;

 private:
  std::uint32_t domain_;
  test_support::TempDirectory folder_{"foidd-test"};  // removed after foidd is stopped
  pid_t pid_ = -1;
  std::string last_exit_;  ///< how foidd last ended, as Running() saw it ("exit code 1")
  std::string security_folder_;
  std::function<std::vector<std::string>(std::vector<std::string>)> launcher_;
  std::function<bool()> healthy_;

  std::string daemon_id_;
  std::string database_;
  std::optional<transport::Participant> participant_;
  std::optional<transport::RequestClient> client_;
};

}  // namespace foid::testing
