// foid-worker: runs job units for the daemon's supervisor (worker_process.h). Tasks arrive
// as frames on fd 3 and results leave on fd 4, so that whatever the solver libraries print
// on stdout cannot corrupt the protocol. Exits when fd 3 reaches EOF.
#include <fcntl.h>

#include <iostream>

#include "server/worker/worker_loop.h"

int main() {
  constexpr int kTaskFd = 3;
  constexpr int kResultFd = 4;
  if (fcntl(kTaskFd, F_GETFD) < 0 || fcntl(kResultFd, F_GETFD) < 0) {
    std::cerr << "foid-worker: run by foidd only (it reads tasks on fd 3, writes results on "
                 "fd 4)\n";
    return 2;
  }
  return foid::server::RunWorkerLoop(kTaskFd, kResultFd);
}
