// The job store's hot calls on a real SQLite file with synchronous=FULL: every commit waits
// for one fsync of the WAL, so these numbers are mostly the disk's (compare a quiet machine
// with a loaded one before drawing conclusions).

#include <stdlib.h>

#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "server/store/job_store.h"

namespace {

using foid::store::JobState;
using foid::store::JobStore;
using foid::store::NewJob;

class TemporaryDatabase {
 public:
  TemporaryDatabase() {
    std::string pattern = (std::filesystem::temp_directory_path() / "foid-store-bench-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    folder_ = pattern;
  }
  ~TemporaryDatabase() {
    std::error_code ignored;
    std::filesystem::remove_all(folder_, ignored);
  }
  std::string path() const { return (folder_ / "jobs.sqlite").string(); }

 private:
  std::filesystem::path folder_;
};

NewJob DesignJob(long serial) {
  NewJob job;
  job.request_id = "request-" + std::to_string(serial);
  job.client_id = "bench";
  job.kind = foid::JobKind::kDesign;
  job.spec_json = R"({"kind":"design","plant":{"alpha":0.9}})";
  job.alpha = 0.9;
  job.objective = std::string(1, 'A');  // not = "A": GCC 12's false -Wrestrict (PR 105329)
  job.power_bound_min = job.power_bound_max = 1000.0;
  job.units = {R"({"bound_index":0,"first_run":0,"run_count":0})"};
  return job;
}

void BM_Submit(benchmark::State& state) {
  TemporaryDatabase database;
  JobStore store = JobStore::Open(database.path());
  long serial = 0;
  for (auto _ : state) benchmark::DoNotOptimize(store.jobs().Submit(DesignJob(serial++)));
}
BENCHMARK(BM_Submit)->Unit(benchmark::kMillisecond);

// What the scheduler does per single-unit job: claim, record the output, finish.
void BM_ClaimCompleteFinish(benchmark::State& state) {
  TemporaryDatabase database;
  JobStore store = JobStore::Open(database.path());
  long serial = 0;
  for (auto _ : state) {
    state.PauseTiming();
    store.jobs().Submit(DesignJob(serial++));
    state.ResumeTiming();
    const auto unit = store.units().ClaimNext();
    store.units().Complete(unit->job_id, unit->index, R"({"kind":"design","status":"done"})");
    store.jobs().Finish(unit->job_id, JobState::kDone, R"({"status":"done"})", "");
  }
}
BENCHMARK(BM_ClaimCompleteFinish)->Unit(benchmark::kMillisecond);

void BM_FindAndList(benchmark::State& state) {
  TemporaryDatabase database;
  JobStore store = JobStore::Open(database.path());
  std::string last;
  for (long serial = 0; serial < 1000; ++serial) last = store.jobs().Submit(DesignJob(serial)).job.id;
  for (auto _ : state) {
    benchmark::DoNotOptimize(store.jobs().Find(last));
    benchmark::DoNotOptimize(store.jobs().Query({.kind = foid::JobKind::kDesign}));
  }
}
BENCHMARK(BM_FindAndList)->Unit(benchmark::kMicrosecond);

}  // namespace
