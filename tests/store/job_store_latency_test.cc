// Latency of the store's hot calls on a real file with synchronous=FULL (one fsync of the WAL
// per commit). Printed for the record; asserted only loosely, since disks differ.
#include <algorithm>
#include <chrono>
#include <iostream>

#include <gtest/gtest.h>

#include "server/store/job_store.h"
#include "tests/store/store_test_support.h"

namespace foid::store {
namespace {

using testing::DesignJob;
using testing::TempDirectory;

template <typename Call>
double MedianMs(int repetitions, Call call) {
  std::vector<double> times;
  for (int repetition = 0; repetition < repetitions; ++repetition) {
    const auto start = std::chrono::steady_clock::now();
    call(repetition);
    times.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
  }
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  return times[times.size() / 2];
}

TEST(JobStoreLatency, SubmitClaimCompleteFinish) {
  TempDirectory directory;
  JobStore store = JobStore::Open(directory.File("jobs.sqlite"));
  constexpr int kJobs = 200;
  std::vector<UnitRecord> claimed;
  const double submit_ms =
      MedianMs(kJobs, [&](int job) { store.Submit(DesignJob("r" + std::to_string(job))); });
  const double claim_ms = MedianMs(kJobs, [&](int) { claimed.push_back(*store.ClaimNextUnit()); });
  const double complete_ms = MedianMs(kJobs, [&](int job) {
    store.CompleteUnit(claimed[job].job_id, claimed[job].index, R"({"r":1})");
  });
  const double finish_ms = MedianMs(kJobs, [&](int job) {
    store.Finish(claimed[job].job_id, JobState::kDone, R"({"result":1})", "");
  });
  const double find_ms = MedianMs(kJobs, [&](int job) { store.Find(claimed[job].job_id); });
  const double list_ms = MedianMs(kJobs, [&](int) { store.Query({.kind = "design"}); });
  std::cout << "median of " << kJobs << " (ms): submit " << submit_ms << ", claim " << claim_ms
            << ", complete " << complete_ms << ", finish " << finish_ms << ", find " << find_ms
            << ", list 20 " << list_ms << "\n";
  ::testing::Test::RecordProperty("submit_median_ms", std::to_string(submit_ms));
  ::testing::Test::RecordProperty("claim_median_ms", std::to_string(claim_ms));
  EXPECT_LT(submit_ms, 1000.0);
  EXPECT_EQ(store.Counts().done, kJobs);
}

}  // namespace
}  // namespace foid::store
