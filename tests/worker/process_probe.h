#pragma once

// Looks at a child process through /proc, for the supervisor tests.

#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/support/wait_until.h"
#include "tests/worker/worker_tasks.h"

namespace foid::server::testing {

// True once `pid` is gone entirely: not running and not a zombie waiting to be reaped.
inline bool ProcessIsGone(pid_t pid) {
  return kill(pid, 0) != 0 && errno == ESRCH;
}

// True if this process has no child left, reaped or not.
inline bool HasNoChildren() {
  int status = 0;
  return waitpid(-1, &status, WNOHANG) < 0 && errno == ECHILD;
}

// The bytes `pid` has read through read(2) and its kin so far (/proc/PID/io "rchar"); 0 if that
// file cannot be read. An idle worker waits in read(2) on its task pipe, so the count grows by a
// task frame's size exactly when the worker has taken the task.
inline std::uint64_t BytesReadBy(pid_t pid) {
  std::ifstream file("/proc/" + std::to_string(pid) + "/io");
  std::string key;
  std::uint64_t value = 0;
  while (file >> key >> value) {
    if (key == "rchar:") return value;
  }
  return 0;
}

// Waits (a generous guard, not a timing) until the worker `pid`, which had read `baseline` bytes
// while idle, has read a one-frame task of `task_bytes` (its 4-byte header, then the payload):
// the readiness signal for a test that must act while the worker runs that task.
inline bool WaitUntilTaskIsRead(pid_t pid, std::uint64_t baseline, std::size_t task_bytes) {
  return test_support::WaitUntil(std::chrono::steady_clock::now() + kGenerousTimeout, [&] {
    return BytesReadBy(pid) >= baseline + 4 + task_bytes;
  }, std::chrono::milliseconds(1));
}

inline std::vector<std::string> EnvironmentOf(pid_t pid) {
  std::ifstream file("/proc/" + std::to_string(pid) + "/environ", std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::vector<std::string> entries;
  std::string entry;
  for (const char c : text) {
    if (c == '\0') {
      entries.push_back(entry);
      entry.clear();
    } else {
      entry += c;
    }
  }
  return entries;
}

// The open fds of `pid`, each with what it points to.
inline std::vector<std::pair<int, std::string>> OpenFdsOf(pid_t pid) {
  std::vector<std::pair<int, std::string>> fds;
  for (const auto& entry :
       std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/fd")) {
    std::error_code error;
    const std::filesystem::path target = std::filesystem::read_symlink(entry.path(), error);
    fds.emplace_back(std::stoi(entry.path().filename().string()), target.string());
  }
  return fds;
}

}  // namespace foid::server::testing
