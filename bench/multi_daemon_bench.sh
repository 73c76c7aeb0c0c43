#!/usr/bin/env bash
# Throughput with 1, 2 and 3 foidd on one DDS domain (loopback), side by side in one run.
#
#   bench/multi_daemon_bench.sh [BUILD_DIR] [JOBS] [WORKERS_PER_DAEMON]   (defaults: build, 24, 1)
#
# For each daemon count N: N daemons on fresh databases, each with WORKERS_PER_DAEMON workers
# (so N daemons have N times the workers, as scaling out adds machines); JOBS experiments
# (exact recursion, 400 Monte-Carlo runs over 2 power bounds, --runs-per-unit 25: 16 units)
# submitted by 4 concurrent `foid submit` loops, each going to the least loaded daemon; then
# waits until every job is done. Prints jobs/s from the first submit to the last job done, and
# how many jobs each daemon ran. On a machine with C cores, daemons × workers beyond C cannot
# go faster: the numbers are what this machine measured, not a scaling law.
#
# Then, on the same daemons, one large experiment submitted with --spread to d1 (SPREAD_RUNS
# Monte-Carlo runs over 2 power bounds, default 2000: 160 units), timed from submit to its
# merged result; its table is checked to be the same on 1, 2 and 3 daemons.
set -euo pipefail
build=$(realpath "${1:-build}")
jobs=${2:-24}
workers=${3:-1}
here=$(cd "$(dirname "$0")/.." && pwd)
cmake --build "$build" --target foidd foid foid-worker >/dev/null
folder=$(mktemp -d /tmp/foid-multi-XXXXXX)
pids=()
stop_daemons() { for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done; wait 2>/dev/null || true; pids=(); }
trap 'stop_daemons; rm -rf "$folder"' EXIT
export CYCLONEDDS_URI="file://$here/tests/cyclonedds-loopback.xml"
foid="$build/client/foid"
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); s['simulation']['method']='exact'; s['experiment']={'runs':400,'seed':7,'power_bounds':[10,1000]}; json.dump(s,open(sys.argv[2],'w'))" \
  "$here/examples/paper_experiment_alpha_0.9.json" "$folder/spec.json"
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); s['experiment']['runs']=int(sys.argv[3]); s['experiment']['seed']=11; json.dump(s,open(sys.argv[2],'w'))" \
  "$folder/spec.json" "$folder/large.json" "${SPREAD_RUNS:-2000}"
spread_rows=()
echo "multi-daemon throughput: $jobs jobs, $workers worker(s) per daemon, $(nproc) cores; load average $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-8s  %-8s  %-10s  %s\n' daemons workers "jobs/s" "jobs per daemon"
for daemons in 1 2 3; do
  domain=$((210 + daemons))
  for d in $(seq 1 "$daemons"); do
    "$build/server/foidd" --db "$folder/n$daemons-d$d.sqlite" --daemon-id "d$d" --domain $domain \
      --workers "$workers" 2>"$folder/n$daemons-d$d.log" &
    pids+=($!)
  done
  until [ "$("$foid" health --domain $domain --timeout 2 --json 2>/dev/null |
             python3 -c 'import json,sys; print(len(json.load(sys.stdin)["daemons"]))' 2>/dev/null)" = "$daemons" ]; do
    sleep 0.2
  done
  start=$(date +%s%N)
  submitters=()
  for client in 1 2 3 4; do
    (for job in $(seq "$client" 4 "$jobs"); do
       "$foid" submit "$folder/spec.json" --domain $domain --timeout 30 >/dev/null 2>&1 || echo "submit failed" >&2
     done) &
    submitters+=($!)
  done
  wait "${submitters[@]}"
  until [ "$("$foid" list --status done --limit 1 --domain $domain --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["total"])')" = "$jobs" ]; do
    sleep 0.1
  done
  end=$(date +%s%N)
  spread=$("$foid" list --limit $jobs --domain $domain --json |
           python3 -c 'import json,sys,collections; c=collections.Counter(r["daemon"] for r in json.load(sys.stdin)["jobs"]); print(" ".join(f"{k}:{v}" for k,v in sorted(c.items())))')
  printf '%-8s  %-8s  %-10s  %s\n' "$daemons" $((daemons * workers)) \
    "$(python3 -c "print(f'{$jobs / (($end - $start) / 1e9):.2f}')")" "$spread"
  count_by_daemon() {
    "$foid" list --kind experiment --limit 1000 --domain $domain --json |
      python3 -c 'import json,sys,collections; print(json.dumps(collections.Counter(r["daemon"] for r in json.load(sys.stdin)["jobs"])))'
  }
  before=$(count_by_daemon)
  start=$(date +%s%N)
  "$foid" submit "$folder/large.json" --spread --daemon d1 --wait --max-wait 3600 --domain $domain \
    --timeout 30 --json >"$folder/large-$daemons.json"
  end=$(date +%s%N)
  parts=$(python3 -c 'import json,sys; a=json.loads(sys.argv[1]); b=json.loads(sys.argv[2]); print(" ".join(f"{k}:{b[k]-a.get(k,0)}" for k in sorted(b)))' \
          "$before" "$(count_by_daemon)")
  spread_rows+=("$(printf '%-8s  %-8s  %-10s  %s' "$daemons" $((daemons * workers)) \
    "$(python3 -c "print(f'{($end - $start) / 1e9:.1f}')")" "$parts")")
  stop_daemons
done
echo
echo "one spread experiment of ${SPREAD_RUNS:-2000} runs × 2 bounds (submit --spread to d1, until merged):"
printf '%-8s  %-8s  %-10s  %s\n' daemons workers seconds "jobs it made per daemon (d1 the parent, others a part)"
printf '%s\n' "${spread_rows[@]}"
python3 - "$folder" <<'PY'
import json, sys
def table(n):
    r = json.load(open(f"{sys.argv[1]}/large-{n}.json"))
    rows = r["result"]["monte_carlo"]["table"]
    for row in rows:
        row["design"]["solver"].pop("seconds", None)
        for a in row["design"]["solver"].get("attempts", []): a.pop("seconds", None)
    return rows
same = table(1) == table(2) == table(3)
print("merged tables identical on 1, 2 and 3 daemons:", "yes" if same else "NO")
PY
