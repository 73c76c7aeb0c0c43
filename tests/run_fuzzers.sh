#!/usr/bin/env bash
# Builds foid's libFuzzer targets (clang, ASan + UBSan + libFuzzer; only the sources they use,
# tests/fuzzers.cmake) in build-fuzz and runs each one on a corpus seeded from the hostile
# corpus (tests/hostile) and the examples. Any crash, leak, UB report, uncaught exception or
# a run slower than 10 s fails the script; the input that did it is left in
# build-fuzz/findings/<target>/.
#
#   tests/run_fuzzers.sh                          short setting (CI): 15 s per target
#   FOID_FUZZ_RUNS=1000000 tests/run_fuzzers.sh   long setting: 10^6 executions per target
#   FOID_FUZZ_SECONDS=600 tests/run_fuzzers.sh    any other time per target
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=${FOID_FUZZ_BUILD_DIR:-build-fuzz}
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DFOID_BUILD_FUZZERS=ON -DFOID_BUILD_TESTS=OFF \
  -DFOID_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
cmake --build "$build" -j "$(nproc)" --target fuzzers

if [[ -n ${FOID_FUZZ_RUNS:-} ]]; then
  budget=(-runs="$FOID_FUZZ_RUNS")
else
  budget=(-max_total_time="${FOID_FUZZ_SECONDS:-15}")
fi

# Seeds: fresh each time (the grown corpus of an earlier run is not kept).
seeds=$build/seeds
rm -rf "$seeds"
mkdir -p "$seeds"/{job_spec,request_decoder,csv_data,query_filter,http_request_guard}
cp tests/hostile/specs/*.json examples/*.json "$seeds/job_spec/"
cp tests/hostile/csv/*.csv "$seeds/csv_data/"
printf 't,u,y\n0,1,0\n0.05,-1,0.5\n0.1,1,0.25\n' >"$seeds/csv_data/valid.csv"
# The decoder reads its first byte as the method: 0 submit, 1 status/result/cancel, 2 list,
# 3 query.
n=0
for spec in tests/hostile/specs/*.json examples/*.json; do
  { printf '\x00'; cat "$spec"; } >"$seeds/request_decoder/spec_$((n++))"
done
for body in tests/hostile/bodies/*.json; do
  case $(basename "$body") in
    status_*|cancel_*) method='\x01' ;;
    list_*) method='\x02' ;;
    query_*) method='\x03' ;;
    *) method='\x00' ;;
  esac
  { printf "$method"; cat "$body"; } >"$seeds/request_decoder/body_$((n++))"
done
printf '\x03{"alpha": 0.9, "created_after": "2026-12-01T00:00:00Z", "limit": 5}' \
  >"$seeds/request_decoder/query_valid"
printf 'alpha=0.9\nobjective=A,power_bound>=10\n' >"$seeds/query_filter/a"
printf 'created>=2026-12-01\ncreated<=2026-12-14T12:00\nkind=design,status=done\n' \
  >"$seeds/query_filter/b"
printf 'alpha>=0.8,alpha<=1.0\ndelta=170\n' >"$seeds/query_filter/c"
printf 'GET /metrics HTTP/1.1\r\nHost: x\r\n\r\n' >"$seeds/http_request_guard/get"
printf 'Bearer 0123456789abcdefXYZ' >"$seeds/http_request_guard/bearer"
printf 'Basic bWU6MDEyMzQ1Njc4OWFiY2RlZlhZWg==' >"$seeds/http_request_guard/basic"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for target in job_spec request_decoder csv_data query_filter http_request_guard; do
  corpus=$build/corpus/$target
  findings=$build/findings/$target
  rm -rf "$corpus"
  mkdir -p "$corpus" "$findings"
  log=$build/fuzz_$target.log
  start=$SECONDS
  if "$build/${target}_fuzzer" "${budget[@]}" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" "$seeds/$target" >"$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    echo "${target}_fuzzer: ok, $runs executions in $((SECONDS - start)) s" \
         "($(grep -o 'exec/s: [0-9]*' "$log" | tail -1)), corpus $(ls "$corpus" | wc -l) inputs"
  else
    status=1
    echo "${target}_fuzzer: FAILED (log $root/$log, input in $findings/)" >&2
    tail -40 "$log" >&2
  fi
done
exit $status
