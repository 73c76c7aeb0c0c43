// What starting a foid-worker costs: fork + exec until exec has succeeded, and until its first
// (trivial) reply, which adds the worker's dynamic loading and library start-up. The pool
// restarts a worker after every crash, time limit and cancellation, so this is the price of
// each. (It was printed by worker_process_test; timing lives here, never in tests.)

#include <chrono>

#include <benchmark/benchmark.h>

#include "server/worker/worker_process.h"

namespace {

using foid::server::TaskEnd;
using foid::server::WorkerProcess;

constexpr auto kGenerous = std::chrono::seconds(120);

void BM_WorkerForkExec(benchmark::State& state) {
  for (auto _ : state) {
    WorkerProcess worker({FOID_WORKER, 0});
    worker.Start();
    state.PauseTiming();  // the stop (SIGTERM, reap) is not part of a start
    worker.Stop();
    state.ResumeTiming();
  }
}
BENCHMARK(BM_WorkerForkExec)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WorkerStartToFirstReply(benchmark::State& state) {
  for (auto _ : state) {
    WorkerProcess worker({FOID_WORKER, 0});
    const auto run = worker.RunTask("{}", std::chrono::steady_clock::now() + kGenerous);
    if (run.end != TaskEnd::kCompleted) {
      state.SkipWithError(("the worker did not reply: " + run.detail).c_str());
      break;
    }
    state.PauseTiming();
    worker.Stop();
    state.ResumeTiming();
  }
}
BENCHMARK(BM_WorkerStartToFirstReply)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
