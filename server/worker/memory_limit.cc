#include "server/worker/memory_limit.h"

#include <sys/resource.h>

#include <cerrno>
#include <cstring>
#include <fstream>

extern "C" void dsymv_(const char* uplo, const int* n, const double* alpha, const double* a,
                       const int* lda, const double* x, const int* incx, const double* beta,
                       double* y, const int* incy);

namespace foid::server {

void ReserveBlasWorkBuffer() {
  // OpenBLAS's dsymv takes its buffer for any n ≥ 1 and alpha ≠ 0 (interface/symv.c).
  const int one = 1;
  const double alpha = 1.0, beta = 0.0, a = 1.0, x = 1.0;
  double y = 0.0;
  dsymv_("U", &one, &alpha, &a, &one, &x, &one, &beta, &y, &one);
}

std::size_t AddressSpaceBytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmSize:") {
      std::size_t kib = 0;
      status >> kib;
      return kib << 10;
    }
    status.ignore(1 << 16, '\n');
  }
  return 0;
}

std::string ApplyMemoryLimit(std::size_t limit_mib) {
  const std::size_t limit = limit_mib << 20;
  const std::size_t mapped = AddressSpaceBytes();
  if (mapped > limit) {
    return "the memory limit of " + std::to_string(limit_mib) +
           " MiB is below the worker's start-up footprint of " +
           std::to_string((mapped + (1u << 20) - 1) >> 20) +
           " MiB (its program, libraries and BLAS work buffer)";
  }
  rlimit value{};
  value.rlim_cur = value.rlim_max = static_cast<rlim_t>(limit);
  if (setrlimit(RLIMIT_AS, &value) != 0)
    return std::string("setrlimit(RLIMIT_AS): ") + std::strerror(errno);
  return "";
}

}  // namespace foid::server
