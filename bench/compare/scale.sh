#!/usr/bin/env bash
# bench/compare/scale.sh — how foid run grows with the record length N, the Monte-Carlo runs R,
# the ORA pairs and the FIR length m: wall and CPU seconds and peak RSS
# (/usr/bin/time) of `foid run` of one job per size, one at a time, and the log-log slope of CPU
# time against the size.
#
#   bash bench/compare/scale.sh [--build DIR] [--full | --runs-only | --service-only]
#     default: N up to 10^6, R up to 10^4, 20 ORA pairs, m up to 400, then the largest R and N
#              through foidd (several minutes)
#     --full:  m up to 1000 as well (DSDP at m = 1000 takes minutes to hours: bench/results.md, *Scale*)
#     --runs-only: only the per-run table (below), about two minutes
#     --service-only: only the through-foidd table (below), under a minute
#
# The per-run table times one Monte-Carlo run (foid_compare_probe run METHOD N: CPU per run,
# CVODE steps, error against the exact recursion, peak RSS) at N = 500 … 10^6, the exact path
# with the allocator as foid run sets it and with glibc's defaults (FOID_PROBE_DEFAULT_HEAP=1,
# core/job/heap_retention.h says why that matters), CVODE up to N = 32000.
#
# Every case is the α = 0.9 experiment of the paper (A-optimal, δ = 170, b free, exact
# recursion) with one size changed from N = 500, R = 100, m = 20 and a simulated plant of one
# ORA pair (plant_ora on [1e-3, 1e3] rad/s; the identified model stays the paper's one pair:
# an OE model of 20 pairs with a free numerator is not identifiable, its white-input FIM is
# singular); the m cases are design jobs (α = 1, δ = 1).
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build_dir=$repo/build
full=0
runs_only=0
service_only=0
while (($#)); do
  case $1 in
    --build) build_dir=$(cd "$2" && pwd); shift ;;
    --full) full=1 ;;
    --runs-only) runs_only=1 ;;
    --service-only) service_only=1 ;;
    *) echo "scale.sh: unknown option $1 (--build DIR, --full, --runs-only, --service-only)" >&2
       exit 2 ;;
  esac
  shift
done
# GNU time (/usr/bin/time) measures each process; a minimal Debian lacks it.
if [[ ! -x /usr/bin/time ]]; then
  if ((EUID != 0)); then
    echo "scale.sh: needs /usr/bin/time (Debian package time; apt-get as root)" >&2
    exit 2
  fi
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends time > /dev/null
fi
cmake --build "$build_dir" --target foid foidd foid-worker foid_compare_probe --parallel 2 > /dev/null
foid=$build_dir/client/foid
probe=$build_dir/bench/foid_compare_probe
export OPENBLAS_NUM_THREADS=1
scratch=$(mktemp -d /tmp/foid-scale-XXXXXX)
trap 'rm -rf "$scratch"' EXIT

# $1 series, $2 size, $3 spec (JSON text). Prints one table row and keeps "size cpu" for the fit.
run_case() {
  local series=$1 size=$2
  printf '%s\n' "$3" > "$scratch/spec.json"
  if ! /usr/bin/time -f '%e %U %S %M' -o "$scratch/time" "$foid" run --json "$scratch/spec.json" \
       > "$scratch/out.json" 2> "$scratch/err"; then
    echo "| $series | $size | failed: $(head -c 200 "$scratch/err") | | |"
    return
  fi
  read -r wall user system rss_kb < "$scratch/time"
  local cpu
  cpu=$(awk -v u="$user" -v s="$system" 'BEGIN { printf "%.2f", u + s }')
  printf '| %s | %s | %.2f s | %s s | %d MiB |\n' "$series" "$size" "$wall" "$cpu" $((rss_kb / 1024))
  echo "$size $cpu" >> "$scratch/$series.fit"
}

experiment() {  # $1 samples, $2 runs, $3 ORA pairs of the simulated plant (plant_ora)
  printf '{"kind": "experiment", "plant": {"alpha": 0.9}, "plant_ora": {"band": [1e-3, 1e3], "pairs": %s},
  "samples": %s, "noise_variance": 0.1, "model": {"free": "numerator"},
  "design": {"objective": "A", "fir_length": 20}, "simulation": {"method": "exact"},
  "experiment": {"runs": %s, "seed": 1, "power_bounds": [170]}}' "$3" "$1" "$2"
}
design() {  # $1 fir length
  printf '{"kind": "design", "plant": {"alpha": 1.0}, "noise_variance": 0.1,
  "model": {"free": "numerator"}, "design": {"objective": "A", "fir_length": %s, "power_bound": 1}}' "$1"
}

# The through-foidd table: the largest R and N as jobs of one daemon (2 workers, a fresh
# database, a DDS domain of its own), `foid submit --wait` beside `foid run` of the same spec.
# Job time is the daemon's (timing.seconds: started to finished); peak RSS is VmHWM of foidd
# and of its busier worker at the end.
service_table() {
  local domain=$((100 + RANDOM % 100))
  "$build_dir/server/foidd" --db "$scratch/service.sqlite" --domain "$domain" --workers 2 \
    > "$scratch/foidd.log" 2>&1 &
  local foidd_pid=$!
  echo "Through foidd (2 workers, DDS domain $domain), $(date -u +%H:%M) UTC, load average $(cut -d' ' -f1-3 /proc/loadavg)"
  echo
  echo "| job | foid run CPU | foid run wall | foidd job time | units | foidd peak RSS | worker peak RSS |"
  echo "|---|---|---|---|---|---|---|"
  local label spec
  for label in "R = 10^4" "N = 10^6"; do
    if [[ $label == "R = 10^4" ]]; then spec=$(experiment 500 10000 1); else spec=$(experiment 1000000 2 1); fi
    printf '%s\n' "$spec" > "$scratch/service_spec.json"
    /usr/bin/time -f '%e %U %S' -o "$scratch/time" "$foid" run --json "$scratch/service_spec.json" \
      > /dev/null
    read -r wall user system < "$scratch/time"
    "$foid" --domain "$domain" submit --wait --max-wait 600 --json "$scratch/service_spec.json" \
      > "$scratch/service_out.json"
    local worker_kb=0 kb pid
    for pid in $(pgrep -P "$foidd_pid"); do
      kb=$(awk '/VmHWM/ { print $2 }' "/proc/$pid/status")
      ((kb > worker_kb)) && worker_kb=$kb
    done
    python3 -c '
import json, sys
out = json.load(open(sys.argv[1]))
timing = out["timing"]
print("| %s | %.2f s | %.2f s | %.2f s | %d | %d MiB | %d MiB |" % (
    sys.argv[2], float(sys.argv[3]) + float(sys.argv[4]), float(sys.argv[5]), timing["seconds"],
    timing["units"], int(sys.argv[6]) // 1024, int(sys.argv[7]) // 1024))' \
      "$scratch/service_out.json" "$label" "$user" "$system" "$wall" \
      "$(awk '/VmHWM/ { print $2 }' "/proc/$foidd_pid/status")" "$worker_kb"
  done
  kill -TERM "$foidd_pid"
  wait "$foidd_pid" || true
  echo
}

# $1 method, $2 samples, $3 heap label (kept or glibc default). One table row.
run_row() {
  local default_heap=0
  [[ $3 == "glibc default" ]] && default_heap=1
  FOID_PROBE_DEFAULT_HEAP=$default_heap "$probe" run "$1" "$2" | python3 -c '
import json, sys
r = json.load(sys.stdin)
cpu = r["single_run"]["cpu_s"]
print("| %s | %d | %s | %.3g ms | %.0f ns | %d | %.1e | %d MiB |" % (
    sys.argv[1], r["samples"], sys.argv[2], cpu * 1e3, cpu / r["samples"] * 1e9,
    r["cvode_steps"], r["relative_error_vs_exact"], r["peak_rss_kib"] // 1024))' "$1" "$3"
}

if ((service_only)); then service_table; exit 0; fi

echo "One Monte-Carlo run (foid_compare_probe), $(date -u +%H:%M) UTC, load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| method | N | heap | CPU a run | per sample | CVODE steps | max \|y − y_exact\| / max \|y_exact\| | peak RSS |"
echo "|---|---|---|---|---|---|---|---|"
for n in 500 4000 32000 100000 1000000; do
  for heap in "glibc default" kept; do run_row exact "$n" "$heap"; done
done
for n in 500 4000 32000; do run_row cvode "$n" kept; done
((runs_only)) && exit 0
echo

echo "foid run, one job per size, $(date -u +%H:%M) UTC, load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| series | size | wall | CPU | peak RSS |"
echo "|---|---|---|---|---|"
for n in 10000 100000 1000000; do run_case N "$n" "$(experiment "$n" 2 1)"; done
for r in 100 1000 10000; do run_case R "$r" "$(experiment 500 "$r" 1)"; done
for p in 1 5 10 20; do run_case plant_ora_pairs "$p" "$(experiment 500 20 "$p")"; done
sizes=(50 100 200 400)
((full)) && sizes+=(1000)
for m in "${sizes[@]}"; do run_case m "$m" "$(design "$m")"; done
echo
for series in N R plant_ora_pairs m; do
  [[ -f $scratch/$series.fit ]] || continue
  awk -v series="$series" '
    $2 > 0 { x = log($1); y = log($2); n++; sx += x; sy += y; sxx += x * x; sxy += x * y }
    END { if (n > 1) printf "CPU time grows as %s^%.2f (least-squares slope over %d sizes)\n",
                     series, (n * sxy - sx * sy) / (n * sxx - sx * sx), n }' "$scratch/$series.fit"
done
echo
service_table
echo "load average at the end $(cut -d' ' -f1-3 /proc/loadavg)"
