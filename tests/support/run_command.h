#pragma once

// The one helper of the tests that run a program through the shell and read what it prints.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace foid::test_support {

struct CommandOutcome {
  int exit_code = -1;  ///< -1: the shell could not start, or the program died of a signal
  std::string output;  ///< stdout (append " 2>&1" to the command for stderr too)
};

/// Runs `command` with /bin/sh and returns its exit code and standard output.
inline CommandOutcome RunCommand(const std::string& command) {
  CommandOutcome outcome;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return outcome;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) outcome.output += buffer.data();
  const int status = pclose(pipe);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

}  // namespace foid::test_support
