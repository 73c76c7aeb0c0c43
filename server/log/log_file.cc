#include "server/log/log_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace foid::server {

void OpenLogFile(const std::string& path) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0640);
  if (fd < 0)
    throw std::runtime_error("--log-file: cannot open " + path + ": " + std::strerror(errno));
  // dup2 replaces fd 2 at once: no line is lost between the old file and the new one.
  const bool moved = dup2(fd, STDERR_FILENO) >= 0;
  const int error = errno;
  close(fd);
  if (!moved)
    throw std::runtime_error("--log-file: cannot write to " + path + ": " + std::strerror(error));
}

}  // namespace foid::server
