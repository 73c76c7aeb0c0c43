#!/usr/bin/env bash
# Every test: install, the container check (docker/smoke_test.sh: podman's chain, a build and
# a run, docker/compose.yaml; about a minute; it skips only on a machine that cannot run
# containers; the full image test is `bash docker/test.sh`), build (RelWithDebInfo, then
# AddressSanitizer + UBSan), run CTest in both builds, then the libFuzzer targets in their
# short setting (tests/run_fuzzers.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

bash .ci/install_dependencies.sh
# First: a broken container chain fails in a minute, not after the builds.
bash docker/smoke_test.sh
# Line tables only (-g1): failures, sanitizer reports and backtraces still name file:line,
# and the two builds take a third less time than with full -g (CI's budget is mostly
# compiling: core/design/fisher_information.cc took 31 s with -O2 -g and 20 s with -O2 -g1,
# 202 s and 135 s under ASan + UBSan).
line_tables=("-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG")
bash .ci/build.sh build -DCMAKE_BUILD_TYPE=RelWithDebInfo "${line_tables[@]}" -DFOID_BUILD_TESTS=ON \
  -DFOID_BUILD_BENCHMARKS=ON
ctest --test-dir build --output-on-failure -j "$(nproc)"

# The sanitizer build at -O1, as the AddressSanitizer documentation advises for usable stack
# traces: core/design/fisher_information.cc compiled in 49-51 s at -O1 against 78-79 s at -O2
# (ASan + UBSan, side by side on one loaded machine), the largest part of CI's time.
sanitize_line_tables=("-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG")
bash .ci/build.sh build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo "${sanitize_line_tables[@]}" -DFOID_SANITIZE=ON \
  -DFOID_BUILD_TESTS=ON -DFOID_BUILD_BENCHMARKS=OFF
# The large-result test at a size that still spans several frames and pages (ASan is slow).
FOID_LARGE_RESULT_SAMPLES=300000 \
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)"

bash tests/run_fuzzers.sh
