#!/usr/bin/env bash
# Load: CLIENTS clients × JOBS jobs submitted at once through `foid submit` (one client process
# per submit, as a script would), against one foidd on a fresh database (loopback DDS).
#
#   bench/load_bench.sh [BUILD_DIR] [CLIENTS] [JOBS]      (defaults: build, 4, 250)
#
# Prints: every submit answered or not; submit latency p50/p99 (process start, discovery of
# the daemon, the durable commit; what a user's script sees); throughput (jobs done per second
# from the first submit to the last job done); foidd's RSS before the load, after it, and its
# peak (the event writer keeps only the latest 256 job events, proto/qos.h kJobEventHistory,
# so what a daemon holds does not grow with the jobs it has finished). Each job is a small simulation (500 samples, exact
# recursion) with its own noise seed.
set -euo pipefail
build=$(realpath "${1:-build}")
clients=${2:-4}
jobs=${3:-250}
here=$(cd "$(dirname "$0")/.." && pwd)
cmake --build "$build" --target foidd foid foid-worker >/dev/null
folder=$(mktemp -d /tmp/foid-load-XXXXXX)
trap 'kill "$daemon" 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$folder"' EXIT
export CYCLONEDDS_URI="file://$here/examples/cyclonedds-local.xml"
domain=202
"$build/server/foidd" --db "$folder/foid.sqlite" --domain $domain 2>"$folder/foidd.log" &
daemon=$!
foid="$build/client/foid"
until "$foid" health --domain $domain --timeout 2 >/dev/null 2>&1; do sleep 0.2; done
rss() { awk "/$1/ {print int(\$2 / 1024)}" "/proc/$daemon/status"; }
rss_before=$(rss VmRSS)
echo "load: $clients clients x $jobs jobs; load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
start=$(date +%s%N)
for client in $(seq 1 "$clients"); do
  (
    for job in $(seq 1 "$jobs"); do
      spec="$folder/spec-$client-$job.json"
      python3 -c "import json,sys; s=json.load(open(sys.argv[1])); s['noise_seed']=int(sys.argv[2]); s['simulation']={'method':'exact'}; json.dump(s,open(sys.argv[3],'w'))" \
        "$here/examples/simulate_alpha_0.9.json" $((client * 100000 + job)) "$spec"
      t0=$(date +%s%N)
      if "$foid" submit "$spec" --domain $domain --timeout 30 >/dev/null 2>&1; then ok=1; else ok=0; fi
      t1=$(date +%s%N)
      echo "$(( (t1 - t0) / 1000000 )) $ok"
    done >"$folder/latency-$client"
  ) &
done
wait $(jobs -p | grep -v "^$daemon$") 2>/dev/null || true
total=$((clients * jobs))
while true; do
  done_count=$("$foid" health --domain $domain --json | python3 -c "import json,sys; print(json.load(sys.stdin)['jobs']['done'])")
  [ "$done_count" -ge "$total" ] && break
  sleep 0.2
done
end=$(date +%s%N)
cat "$folder"/latency-* >"$folder/all"
answered=$(awk '$2 == 1' "$folder/all" | wc -l)
sort -n "$folder/all" | awk '{print $1}' >"$folder/sorted"
p50=$(awk -v n="$(wc -l <"$folder/sorted")" 'NR == int(n * 0.50 + 0.5) {print}' "$folder/sorted")
p99=$(awk -v n="$(wc -l <"$folder/sorted")" 'NR == int(n * 0.99 + 0.5) {print}' "$folder/sorted")
seconds=$(echo "($end - $start) / 1000000000" | bc -l)
printf 'submits answered: %d of %d; submit latency p50 %d ms, p99 %d ms; %d jobs done in %.1f s: %.1f jobs/s\n' \
  "$answered" "$total" "$p50" "$p99" "$total" "$seconds" "$(echo "$total / $seconds" | bc -l)"
printf 'foidd RSS: %d MiB before, %d MiB after, peak %d MiB; load average after: %s\n' \
  "$rss_before" "$(rss VmRSS)" "$(rss VmHWM)" "$(cut -d' ' -f1-3 /proc/loadavg)"
