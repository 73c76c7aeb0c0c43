// RetainFreedHeapMemory: a record-length buffer freed and allocated again is served from the
// pages the process already has, not faulted in anew. Page faults, not time, are counted: for
// a given glibc and sequence of calls they are deterministic.
#include "core/job/heap_retention.h"

#include <sys/resource.h>

#include <cstddef>
#include <vector>

#include <gtest/gtest.h>

namespace foid {
namespace {

long MinorFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// Allocates, writes (value-initializes) and frees `doubles` doubles; returns the minor page
// faults that took. Returning the sum keeps the buffer's writes from being optimized away.
// Unused under ASan, where the test skips.
[[maybe_unused]] long FaultsOfTouchedBuffer(std::size_t doubles, double& sum) {
  const long before = MinorFaults();
  {
    std::vector<double> buffer(doubles, 1.0);
    sum += buffer[doubles / 2];
  }
  return MinorFaults() - before;
}

TEST(HeapRetention, AFreedRecordIsReusedWithoutPageFaults) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan replaces glibc's malloc, whose settings this tests";
#else
  ASSERT_TRUE(RetainFreedHeapMemory());
  // 10^6 samples (7.6 MiB, 1953 pages): glibc's defaults map such a block and unmap it on
  // free, and after raising its threshold serve the next one from fresh heap pages, so the
  // second allocation faults in every page again (measured: ≈ 1950 faults).
  constexpr std::size_t kSamples = 1'000'000;
  double sum = 0.0;
  const long first = FaultsOfTouchedBuffer(kSamples, sum);
  const long second = FaultsOfTouchedBuffer(kSamples, sum);
  EXPECT_EQ(sum, 2.0);
  EXPECT_GT(first, 1000) << "the first use must fault its pages in (the count works)";
  // Bound: 5 % of the pages, room for the vector's bookkeeping and the allocator's own pages.
  EXPECT_LT(second, 100) << "the freed block was given back to the kernel";
#endif
}

}  // namespace
}  // namespace foid
