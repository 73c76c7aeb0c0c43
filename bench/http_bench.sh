#!/usr/bin/env bash
# foidd --http: what a scrape and the dashboard's calls take, and whether HTTP load slows the
# DDS side. One foidd on a fresh database (loopback DDS), JOBS small design jobs in it.
#
#   bench/http_bench.sh [BUILD_DIR] [JOBS] [CALLS]      (defaults: build, 100, 50)
#
# Prints p50/p99 wall time (curl's time_total) of /metrics, /api/jobs and /api/health; a job's
# report drawn (gnuplot) and then served from the cache; and the wall time of `foid health`
# (a whole client process: start, discovery, one request) p50/p99, first alone, then while two
# loops of curl fetch /metrics and the report without pause, each with the mean time foidd
# itself took per health request (foid_request_duration_seconds{method="health"}: from the
# request loop taking it to its reply sent), which shows whether the request loop waited.
set -euo pipefail
build=$(realpath "${1:-build}")
jobs=${2:-100}
calls=${3:-50}
here=$(cd "$(dirname "$0")/.." && pwd)
cmake --build "$build" --target foidd foid foid-worker >/dev/null
folder=$(mktemp -d /tmp/foid-http-XXXXXX)
loaders=()
trap 'kill "${loaders[@]}" "$daemon" 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$folder"' EXIT
export CYCLONEDDS_URI="file://$here/examples/cyclonedds-local.xml"
domain=203
"$build/server/foidd" --db "$folder/foid.sqlite" --domain $domain --http 127.0.0.1:0 2>"$folder/foidd.log" &
daemon=$!
foid="$build/client/foid"
until "$foid" health --domain $domain --timeout 2 >/dev/null 2>&1; do sleep 0.2; done
url=$(grep -o 'http://127.0.0.1:[0-9]*/' "$folder/foidd.log")
for job in $(seq 1 "$jobs"); do
  "$foid" submit "$here/examples/design_alpha_1.0.json" --domain $domain --timeout 30 >/dev/null 2>&1
done
last=$("$foid" submit "$here/examples/design_alpha_1.0.json" --domain $domain --wait --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["job"])')
percentiles() { sort -n | awk '{ v[NR] = $1 } END { printf "p50 %.1f ms, p99 %.1f ms (%d calls)\n", v[int(NR * 0.5 + 0.5)], v[int(NR * 0.99 + 0.5)], NR }'; }
timed_get() { for _ in $(seq 1 "$calls"); do curl -s -o /dev/null -w '%{time_total}\n' "$url$1" | awk '{ print $1 * 1000 }'; done; }
echo "http: $((jobs + 1)) jobs; load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "/metrics     $(timed_get metrics | percentiles)"
echo "/api/jobs    $(timed_get api/jobs | percentiles)"
echo "/api/health  $(timed_get api/health | percentiles)"
echo "report drawn $(curl -s -o /dev/null -w '%{time_total}' "${url}jobs/$last/report" | awk '{ printf "%.0f ms", $1 * 1000 }'), cached: $(timed_get "jobs/$last/report" | percentiles)"
in_daemon() { curl -s "${url}metrics" | awk -F'[ ]' '/^foid_request_duration_seconds_(sum|count)\{method="health"\}/ { print $2 }' | paste -sd' '; }
health() {
  local before after
  before=$(in_daemon)
  for _ in $(seq 1 "$calls"); do
    t0=$(date +%s%N)
    "$foid" health --domain $domain --timeout 10 >/dev/null
    echo $(( ($(date +%s%N) - t0) / 1000 )) | awk '{ print $1 / 1000 }'
  done | percentiles | tr -d '\n'
  after=$(in_daemon)
  echo " $before $after" | awk '{ printf "; in foidd %.2f ms a request\n", ($3 - $1) / ($4 - $2) * 1000 }'
}
echo "foid health, HTTP idle:  $(health)"
for target in metrics "jobs/$last/report"; do
  (while true; do curl -s -o /dev/null "$url$target"; done) &
  loaders+=($!)
done
echo "foid health, HTTP busy:  $(health)"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
