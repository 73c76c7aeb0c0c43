#include "core/invariant.h"

#include <cstdio>
#include <cstdlib>

namespace foid {

void InvariantFailed(const char* file, int line, const char* what) {
  // stdio, not iostream: nothing here may allocate or depend on static initialization order.
  std::fprintf(stderr, "foid: invariant failed at %s:%d: %s\n", file, line, what);
  std::fflush(stderr);
  std::abort();
}

}  // namespace foid
