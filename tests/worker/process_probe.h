#pragma once

// Looks at a child process through /proc, for the supervisor tests.

#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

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
