#include "server/worker/memory_limit.h"

#include <malloc.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <fstream>
#include <new>

extern "C" void dsymv_(const char* uplo, const int* n, const double* alpha, const double* a,
                       const int* lda, const double* x, const int* incx, const double* beta,
                       double* y, const int* incy);

namespace foid::server {
namespace {

// The worker is one thread (its BLAS too): plain statics suffice.
rlimit applied_limit{};        // as ApplyMemoryLimit set it; rlim_max = 0 before
bool headroom_in_use = false;  // the soft limit is raised to the hard one

bool SetSoftLimit(rlim_t soft) {
  const rlimit value{soft, applied_limit.rlim_max};
  return setrlimit(RLIMIT_AS, &value) == 0;
}

// operator new's handler (ApplyMemoryLimit says why).
void OnAllocationFailure() {
  if (std::uncaught_exceptions() > 0 && !headroom_in_use &&
      SetSoftLimit(applied_limit.rlim_max)) {
    headroom_in_use = true;
    return;  // operator new retries
  }
  throw std::bad_alloc();
}

}  // namespace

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
  const rlimit value{static_cast<rlim_t>(limit), 2 * static_cast<rlim_t>(limit)};
  if (setrlimit(RLIMIT_AS, &value) != 0)
    return std::string("setrlimit(RLIMIT_AS): ") + std::strerror(errno);
  applied_limit = value;
  std::set_new_handler(OnAllocationFailure);
  return "";
}

void EndTaskUnderMemoryLimit() {
  if (!headroom_in_use) return;
  malloc_trim(0);
  // Below what is mapped now, if the trim could not return enough: Linux then refuses only
  // new mappings until enough is freed, as it did when the task hit the limit.
  if (SetSoftLimit(applied_limit.rlim_cur)) headroom_in_use = false;
}

}  // namespace foid::server
