#include "client/security/openssl_tool.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace foid::client::security {
namespace {

std::string CommandLine(const std::vector<std::string>& arguments) {
  std::string text = "openssl";
  for (const std::string& argument : arguments) text += " " + argument;
  return text;
}

// Everything the child wrote to `fd` until it closed it.
std::string ReadAll(int fd) {
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t count = read(fd, buffer, sizeof buffer);
    if (count > 0)
      text.append(buffer, static_cast<std::size_t>(count));
    else if (count == 0 || errno != EINTR)
      break;
  }
  return text;
}

}  // namespace

void RunOpenssl(const std::vector<std::string>& arguments,
                const std::filesystem::path& working_folder) {
  std::vector<char*> argv;
  std::string program = "openssl";
  argv.push_back(program.data());
  std::vector<std::string> copies = arguments;
  for (std::string& argument : copies) argv.push_back(argument.data());
  argv.push_back(nullptr);
  const std::string folder = working_folder.string();

  int error_pipe[2];
  if (pipe2(error_pipe, O_CLOEXEC) != 0)
    throw OpensslError(CommandLine(arguments) + ": pipe failed: " + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) {
    close(error_pipe[0]);
    close(error_pipe[1]);
    throw OpensslError(CommandLine(arguments) + ": fork failed: " + std::strerror(errno));
  }
  if (pid == 0) {
    // The child: only async-signal-safe calls until exec.
    const int null = open("/dev/null", O_RDWR);
    if (null >= 0) {
      dup2(null, STDIN_FILENO);
      dup2(null, STDOUT_FILENO);
    }
    dup2(error_pipe[1], STDERR_FILENO);
    if (chdir(folder.c_str()) != 0) _exit(126);
    execvp("openssl", argv.data());
    static const char kMissing[] = "cannot run openssl: is the openssl package installed?\n";
    [[maybe_unused]] const ssize_t ignored = write(STDERR_FILENO, kMissing, sizeof kMissing - 1);
    _exit(127);
  }
  close(error_pipe[1]);
  const std::string errors = ReadAll(error_pipe[0]);
  close(error_pipe[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  std::string reason = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                         : "killed by signal " + std::to_string(WTERMSIG(status));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 126) reason += " (cannot enter " + folder + ")";
  throw OpensslError("`" + CommandLine(arguments) + "` in " + folder + " failed (" + reason +
                     "): " + errors);
}

}  // namespace foid::client::security
