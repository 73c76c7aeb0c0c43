#include "core/job/heap_retention.h"

#include <malloc.h>

namespace foid {
namespace {

// glibc's ceiling for M_MMAP_THRESHOLD on 64-bit (HEAP_MAX/2): blocks up to 32 MiB, one
// record of 4·10^6 doubles, come from the heap and are reused; larger ones are still mapped.
constexpr int kMmapThresholdBytes = 32 * 1024 * 1024;
// Above a run's whole working set at N = 10^6 (peak RSS 150 MiB), so the heap is not trimmed
// between runs of the longest records the bench measures.
constexpr int kTrimThresholdBytes = 256 * 1024 * 1024;

}  // namespace

bool RetainFreedHeapMemory() {
  // Fixed values also turn off glibc's dynamic adjustment, which raises the thresholds only
  // after a mapped block has been freed, i.e. after the first run has already paid.
  const bool mmap_set = mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes) == 1;
  const bool trim_set = mallopt(M_TRIM_THRESHOLD, kTrimThresholdBytes) == 1;
  return mmap_set && trim_set;
}

}  // namespace foid
