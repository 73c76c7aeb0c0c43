#pragma once

namespace foid {

/// Configures glibc's allocator of this process to keep freed memory for reuse instead of
/// returning it to the kernel after every large free. Call it once, first thing in main(),
/// in a program that runs jobs (foid run, foid-worker); it changes process-wide state, which
/// is why no core function calls it.
///
/// Why: a Monte-Carlo run allocates and frees some 20 record-length buffers (input, noise,
/// output, predictor, sensitivities, decompositions). By default glibc trims the top of the
/// heap once more than 128 KiB are free there and serves blocks above a dynamic threshold
/// with mmap, so from N ≈ 4000 samples on every run gave its pages back and faulted them in
/// again (≈ 100 faults a run at N = 4000, 35 µs each on a loaded 2-core VM): measured 4.8 ms a
/// run at N = 4000 against 0.41 ms with the pages kept (bench/results.md, "Scale"). The peak
/// resident memory is unchanged; what changes is that up to `kTrimThresholdBytes` of freed
/// memory stay resident between runs and jobs.
///
/// Returns false if glibc refused a setting (the process then runs with glibc's defaults, only
/// slower).
bool RetainFreedHeapMemory();

}  // namespace foid
