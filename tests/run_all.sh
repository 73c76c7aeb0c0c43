#!/usr/bin/env bash
# Every test: install, build (RelWithDebInfo, then AddressSanitizer + UBSan), run CTest
# in both builds, then the libFuzzer targets in their short setting (tests/run_fuzzers.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

bash .ci/install_dependencies.sh
bash .ci/build.sh build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFOID_BUILD_TESTS=ON \
  -DFOID_BUILD_BENCHMARKS=ON
ctest --test-dir build --output-on-failure -j "$(nproc)"

bash .ci/build.sh build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFOID_SANITIZE=ON -DFOID_BUILD_TESTS=ON \
  -DFOID_BUILD_BENCHMARKS=OFF
# The large-result test at a size that still spans several frames and pages (ASan is slow).
FOID_LARGE_RESULT_SAMPLES=300000 \
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)"

bash tests/run_fuzzers.sh
