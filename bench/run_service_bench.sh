#!/usr/bin/env bash
# Runs Cyclone DDS's own ddsperf ping-pong and then foid_service_bench on this machine, in one
# go, over the same loopback-only Cyclone configuration (tests/cyclonedds-loopback.xml), so
# that the DDS floor and what foid's request-reply costs on top of it sit side by side.
#
#   bench/run_service_bench.sh [BUILD_DIR] [foid_service_bench options…]
#     BUILD_DIR: an existing, configured build directory (default: build); only
#     `cmake --build BUILD_DIR --target foid_service_bench` is run in it.
#     Further options go to foid_service_bench (--jobs K, --calls N, --skip-experiment, --json…).
#
# How to read the numbers
# - ddsperf ping/pong: two processes; ping writes one sample, pong writes it back, ping takes
#   the next turn as soon as the answer is in. Every second ping prints one line per peer:
#     <t> <peer> size <bytes> mean … min … 50% … 90% … 99% … max … cnt <round trips>
#   i.e. the round-trip latency of that second. Two runs: the default (a listener, called on
#   Cyclone's receive thread, 12-byte samples), the lowest latency Cyclone offers; and a waitset
#   (the receiving thread is woken, as foid's client and foidd are) with 512-byte samples, about
#   the size of a foid health request and reply. The "median of the per-second lines" summary is
#   the median over the seconds of each column (max: the largest).
# - foid_service_bench, round trips: RequestClient::Call, one at a time, to a foidd child;
#   health runs a COUNT query on SQLite, status one job lookup; both serialise JSON. The
#   difference to ddsperf's waitset line is foid's own cost per request (the request-id UUID,
#   the content-filtered reply reader, JSON, SQLite, the daemon's request loop).
# - design jobs: K small designs submitted back to back, then waited for; "wall" runs from the
#   first submit to the health poll (every 20 ms) that sees them all done. The submit
#   percentiles include the durable commit (synchronous=FULL: one fsync per submit), so they
#   depend on the file system of the temporary folder (printed in the header). "mean job" is
#   the daemon's started-to-finished time per job, "mean solver" the SDP solver's own time,
#   "foid run of one design" the same job without the service; "CPU used" is what foidd and
#   its workers used (wait4 of foidd, which waits for its workers) and, over the wall time,
#   how many cores that came to.
# - experiment: one 100-run Monte-Carlo experiment, submit to done, on 1 and 2 workers (with
#   the times at which its units were seen done), and `foid run` of the same spec in one
#   process (process wall time, RunJob's own time). "2 × foid run at once" is the control: two
#   independent processes, no foid service; its speed-up is what this machine gives a second
#   process right now, the ceiling for the 2-worker speed-ups above.
# - The machine may be shared: the load average is printed before and after; compare runs only
#   at similar loads.
set -euo pipefail

build_dir=${1:-build}
if (($# > 0)); then shift; fi
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

if [[ ! -f $build_dir/CMakeCache.txt ]]; then
  echo "run_service_bench.sh: $build_dir is not a configured build directory" \
       "(cmake -S $repo -B $build_dir -G Ninja first)" >&2
  exit 2
fi
if ! command -v ddsperf > /dev/null; then
  echo "run_service_bench.sh: ddsperf not found (Debian: cyclonedds-tools)" >&2
  exit 2
fi

nice -n 10 cmake --build "$build_dir" --target foid_service_bench --parallel 2
bench=$(find "$build_dir" -name foid_service_bench -type f -perm -u+x | head -n 1)
if [[ -z $bench ]]; then
  echo "run_service_bench.sh: no foid_service_bench in $build_dir" >&2
  exit 2
fi

export CYCLONEDDS_URI="file://$repo/tests/cyclonedds-loopback.xml"
# Domains of this run's own (the tests use 1 + pid % 230 too); the two never coincide.
ddsperf_domain=$((1 + ($$ + 115) % 230))
bench_domain=$((1 + $$ % 230))

scratch=$(mktemp -d /tmp/run-service-bench-XXXXXX)
pong_pid=
cleanup() {
  if [[ -n $pong_pid ]]; then kill "$pong_pid" 2> /dev/null || true; wait "$pong_pid" 2> /dev/null || true; fi
  rm -rf "$scratch"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# One ping-pong pair; prints ping's per-second round-trip lines and their medians.
# $1: label, $2: trigger mode (listener|waitset), $3: payload size in bytes.
run_ddsperf() {
  local label=$1 mode=$2 size=$3
  timeout 30 ddsperf -i "$ddsperf_domain" -D 11 pong "$mode" > "$scratch/pong.log" 2>&1 &
  pong_pid=$!
  # -Qminmatch:1 -Qinitwait:10: wait for pong (at most 10 s), then ping for 10 s.
  if ! timeout 40 ddsperf -i "$ddsperf_domain" -D 10 -Qminmatch:1 -Qinitwait:10 \
       ping size "$size" "$mode" > "$scratch/ping.log" 2>&1; then
    echo "ddsperf ping failed or timed out:" >&2
    cat "$scratch/ping.log" "$scratch/pong.log" >&2
    return 1
  fi
  wait "$pong_pid" || true
  pong_pid=
  echo "ddsperf ping-pong, $label (domain $ddsperf_domain, $(date -u +%H:%M:%S) UTC," \
       "load average $(cut -d' ' -f1-3 /proc/loadavg)):"
  grep -E ' size [0-9]+ mean ' "$scratch/ping.log" | sed 's/^/  /'
  grep -E ' size [0-9]+ mean ' "$scratch/ping.log" | awk '
    # Plain awk (Debian has mawk): an insertion sort, then the middle.
    function median(a, n,    i, j, v) {
      for (i = 2; i <= n; ++i) {
        v = a[i] + 0
        for (j = i - 1; j >= 1 && a[j] + 0 > v; --j) a[j + 1] = a[j]
        a[j + 1] = v
      }
      return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
    }
    {
      for (i = 1; i < NF; ++i) {
        v = $(i + 1); sub(/us$/, "", v)
        if ($i == "50%") p50[++n] = v
        else if ($i == "90%") p90[n] = v
        else if ($i == "99%") p99[n] = v
        else if ($i == "max" && v + 0 > max) max = v + 0
        else if ($i == "cnt") count += v
      }
    }
    END {
      if (n == 0) { print "  (no round trips reported)"; exit 1 }
      printf "  median of the %d per-second lines: p50 %.1f µs, p90 %.1f µs, p99 %.1f µs;" \
             " max %.1f µs; %d round trips\n", n, median(p50, n), median(p90, n), median(p99, n),
             max, count
    }'
  echo
}

echo "== $(date -u +%Y-%m-%dT%H:%M:%SZ) on $(hostname), $(nproc) cores," \
     "load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "== CYCLONEDDS_URI=$CYCLONEDDS_URI"
echo
run_ddsperf "listener, 12 B samples (ddsperf's default)" listener 12 ||
  echo "(this ddsperf run failed; foid_service_bench runs all the same)"
run_ddsperf "waitset, 512 B samples (foid's pattern and message size)" waitset 512 ||
  echo "(this ddsperf run failed; foid_service_bench runs all the same)"

echo "foid_service_bench --domain $bench_domain $*:"
# The bench has a timeout on every wait of its own; this one only guards against the
# unforeseen. SIGTERM lets it stop its foidd children and remove its temporary folders.
timeout --signal=TERM --kill-after=60 7200 "$bench" --domain "$bench_domain" "$@"
echo
echo "== load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
