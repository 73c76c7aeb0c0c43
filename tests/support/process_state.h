#pragma once

// What the kernel says a process or a thread is doing (/proc), for the tests that must act
// once a child has died or a thread has gone to sleep in a wait, and have no other signal.

#include <sys/types.h>

#include <cstddef>
#include <fstream>
#include <iterator>
#include <string>

namespace foid::test_support {

/// The state letter of a /proc/…/stat file ('R' running, 'S' asleep, 'Z' a zombie not yet
/// reaped, …); '?' if it cannot be read (the process is gone).
inline char StateInStatFile(const std::string& path) {
  std::ifstream file(path);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::size_t name_end = text.rfind(')');  // the name in parentheses may hold anything
  return name_end != std::string::npos && name_end + 2 < text.size() ? text[name_end + 2] : '?';
}

/// The state of process `pid`.
inline char ProcessState(pid_t pid) {
  return StateInStatFile("/proc/" + std::to_string(pid) + "/stat");
}

/// The state of this process's thread `tid` (gettid()).
inline char ThreadState(pid_t tid) {
  return StateInStatFile("/proc/self/task/" + std::to_string(tid) + "/stat");
}

}  // namespace foid::test_support
