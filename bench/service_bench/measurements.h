#pragma once

// The three measurements of foid_service_bench, each on foidd children of its own.

#include "bench/service_bench/harness.h"

namespace foid::bench {

/// a. Round trips of `health` and `status`, sequential, one client, one worker.
json MeasureLatency(const BenchOptions& options);

/// b. Throughput of small design jobs on 1 and 2 workers, and `foid run` of one design.
json MeasureDesignJobs(const BenchOptions& options);

/// c. One 100-run Monte-Carlo experiment on 1 and 2 workers, next to `foid run` of the same
/// spec once and twice at once (the machine's own 2-process speed-up, the ceiling).
json MeasureExperiments(const BenchOptions& options);

}  // namespace foid::bench
