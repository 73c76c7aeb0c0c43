// foid-worker: runs job units for the daemon's supervisor (worker_process.h). Tasks arrive
// as frames on fd 3 and results leave on fd 4, so that whatever the solver libraries print
// on stdout cannot corrupt the protocol. Exits when fd 3 reaches EOF.
//
//   foid-worker [--memory-limit-mib M]
//
// Exit codes: 0 fd 3 closed, 1 a broken frame stream, 2 not started by foidd (no fd 3 and 4,
// or a bad command line), 3 the memory limit cannot be applied (memory_limit.h).
#include <fcntl.h>

#include <cstdlib>
#include <string>

#include "core/job/heap_retention.h"
#include "server/log/logger.h"
#include "server/worker/memory_limit.h"
#include "server/worker/worker_loop.h"

int main(int argc, char** argv) {
  using foid::server::Log;
  using foid::server::LogLevel;
  // foidd passes its --log-format on (docs/service.md "Logs"); the worker's fd 2 is foidd's.
  const char* log_format = std::getenv("FOID_LOG_FORMAT");
  foid::server::Logger::Process().Configure(
      "foid-worker", log_format != nullptr && std::string(log_format) == "json"
                         ? foid::server::LogFormat::kJson
                         : foid::server::LogFormat::kText);
  if (const char* daemon = std::getenv("FOID_DAEMON_ID"))
    foid::server::Logger::Process().SetDaemonId(daemon);
  constexpr int kTaskFd = 3;
  constexpr int kResultFd = 4;
  if (fcntl(kTaskFd, F_GETFD) < 0 || fcntl(kResultFd, F_GETFD) < 0) {
    Log(LogLevel::kError, "not_started_by_foidd",
        "run by foidd only (it reads tasks on fd 3, writes results on fd 4)");
    return 2;
  }
  std::size_t memory_limit_mib = 0;
  if (argc == 3 && std::string(argv[1]) == "--memory-limit-mib") {
    char* end = nullptr;
    memory_limit_mib = std::strtoull(argv[2], &end, 10);
    if (end == argv[2] || *end != '\0') {
      Log(LogLevel::kError, "invalid_command_line",
          "--memory-limit-mib must be a whole number of MiB", {{"value", argv[2]}});
      return 2;
    }
  } else if (argc != 1) {
    Log(LogLevel::kError, "invalid_command_line", "usage: foid-worker [--memory-limit-mib M]");
    return 2;
  }
  foid::RetainFreedHeapMemory();  // job units' runs reuse their buffers (heap_retention.h)
  // Before the limit, so that OpenBLAS never has to allocate its buffer under it.
  foid::server::ReserveBlasWorkBuffer();
  if (memory_limit_mib > 0) {
    if (const std::string problem = foid::server::ApplyMemoryLimit(memory_limit_mib);
        !problem.empty()) {
      Log(LogLevel::kError, "memory_limit_failed", problem,
          {{"memory_limit_mib", memory_limit_mib}});
      return 3;
    }
  }
  return foid::server::RunWorkerLoop(kTaskFd, kResultFd);
}
