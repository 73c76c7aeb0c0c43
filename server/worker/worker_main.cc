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
#include <iostream>
#include <string>

#include "core/job/heap_retention.h"
#include "server/worker/memory_limit.h"
#include "server/worker/worker_loop.h"

int main(int argc, char** argv) {
  constexpr int kTaskFd = 3;
  constexpr int kResultFd = 4;
  if (fcntl(kTaskFd, F_GETFD) < 0 || fcntl(kResultFd, F_GETFD) < 0) {
    std::cerr << "foid-worker: run by foidd only (it reads tasks on fd 3, writes results on "
                 "fd 4)\n";
    return 2;
  }
  std::size_t memory_limit_mib = 0;
  if (argc == 3 && std::string(argv[1]) == "--memory-limit-mib") {
    char* end = nullptr;
    memory_limit_mib = std::strtoull(argv[2], &end, 10);
    if (end == argv[2] || *end != '\0') {
      std::cerr << "foid-worker: --memory-limit-mib must be a whole number of MiB\n";
      return 2;
    }
  } else if (argc != 1) {
    std::cerr << "foid-worker: usage: foid-worker [--memory-limit-mib M]\n";
    return 2;
  }
  foid::RetainFreedHeapMemory();  // job units' runs reuse their buffers (heap_retention.h)
  // Before the limit, so that OpenBLAS never has to allocate its buffer under it.
  foid::server::ReserveBlasWorkBuffer();
  if (memory_limit_mib > 0) {
    if (const std::string problem = foid::server::ApplyMemoryLimit(memory_limit_mib);
        !problem.empty()) {
      std::cerr << "foid-worker: " << problem << "\n";
      return 3;
    }
  }
  return foid::server::RunWorkerLoop(kTaskFd, kResultFd);
}
