#!/usr/bin/env bash
# bench/big_experiment.sh — one big Monte-Carlo experiment end to end through a real foidd,
# against what its runs cost in one process:
#
#   bash bench/big_experiment.sh [--build DIR] [--workers W] [--runs R] [--samples N]
#                                [--methods "cvode exact"] [--runs-per-unit U] [--out FILE]
#     defaults: build, 2 workers, R = 10^4 runs, N = 10^4 samples, CVODE then exact; --runs
#     applies to every method, METHOD:R in --methods (e.g. "cvode:500 exact") to one;
#     --runs-per-unit is passed to foidd (default: foidd's own unit sizing).
#
# Per method: a fresh foidd (W workers, fresh database, loopback DDS domain of its own) runs
# the paper's α = 0.9 experiment (A-optimal, δ = 170, m = 20, one power bound) with R runs of
# N samples: wall time from `foid submit` to the job done (`foid wait`), foidd's own job time,
# the time to fetch the result (`foid result --json`) and its size, and the peak RSS (VmHWM) of
# foidd and of its busier worker. Beside it, the same spec in one process (`foid run`) at a
# small R0 and 2·R0: the marginal CPU of one run, (CPU(2·R0) − CPU(R0)) / R0, so that the ideal
# service time is R × (one run) / W; and W `foid run` processes of R / W runs each side by side,
# the same work with no service under the same load: the wall overhead is the service's wall
# against theirs, the CPU overhead the CPU of foidd and its workers against R × one run. The load average
# is printed beside every number: on a shared machine the ideal assumes W idle cores, which a
# busy machine does not have. Writes a Markdown table to --out (default: stdout) and keeps
# stdin closed for its children. R = 10^4 × N = 10^4 with CVODE is ≈ 1700 CPU-s of runs.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=$repo/build
workers=2
runs=10000
samples=10000
methods="cvode exact"
out=/dev/stdout
unit_option=()
while (($#)); do
  case $1 in
    --build) build_dir=$(cd "$2" && pwd); shift ;;
    --workers) workers=$2; shift ;;
    --runs) runs=$2; shift ;;
    --samples) samples=$2; shift ;;
    --methods) methods=$2; shift ;;
    --out) out=$2; shift ;;
    --runs-per-unit) unit_option=(--runs-per-unit "$2"); shift ;;
    *) echo "big_experiment.sh: unknown option $1 (--build, --workers, --runs, --samples," \
            "--methods, --out)" >&2; exit 2 ;;
  esac
  shift
done
if [[ ! -x /usr/bin/time ]]; then
  echo "big_experiment.sh: needs GNU time (/usr/bin/time; Debian package time)" >&2
  exit 2
fi
cmake --build "$build_dir" --target foid foidd foid-worker --parallel 2 > /dev/null
foid=$build_dir/client/foid
foidd=$build_dir/server/foidd
export OPENBLAS_NUM_THREADS=1
export CYCLONEDDS_URI="file://$repo/examples/cyclonedds-local.xml"
scratch=$(mktemp -d /tmp/foid-big-XXXXXX)
daemon=
trap '[[ -n $daemon ]] && kill -TERM "$daemon" 2> /dev/null; wait 2> /dev/null; rm -rf "$scratch"' EXIT

load() { cut -d' ' -f1-3 /proc/loadavg; }
now() { date +%s.%N; }
spec() {  # $1 method, $2 runs
  printf '{"kind": "experiment", "plant": {"alpha": 0.9}, "samples": %s, "noise_variance": 0.1,
  "model": {"free": "numerator"}, "design": {"objective": "A", "fir_length": 20},
  "simulation": {"method": "%s"}, "experiment": {"runs": %s, "seed": 1, "power_bounds": [170]}}\n' \
    "$samples" "$1" "$2"
}
# CPU seconds (user + system) of `foid run` of spec($1, $2).
run_cpu() {
  spec "$1" "$2" > "$scratch/small.json"
  /usr/bin/time -f '%U %S' -o "$scratch/time" "$foid" run --json "$scratch/small.json" \
    > /dev/null < /dev/null
  awk '{ printf "%.3f", $1 + $2 }' "$scratch/time"
}
hwm_kib() { awk '/VmHWM/ { print $2 }' "/proc/$1/status" 2> /dev/null || echo 0; }
# CPU seconds (user + system) a live process has used: fields 14 and 15 of /proc/PID/stat.
cpu_s() { awk -v hz="$(getconf CLK_TCK)" '{ sub(/^.*\) /, ""); printf "%.2f", ($12 + $13) / hz }' "/proc/$1/stat" 2> /dev/null || echo 0; }

{
  echo "bench/big_experiment.sh: $(date -u +%Y-%m-%dT%H:%M:%SZ), $(nproc) cores, $workers workers${unit_option[*]:+, foidd ${unit_option[*]}}," \
       "N = $samples samples, load average at the start $(load)"
  echo
  echo "| method | R | one run in-process (CPU, load) | ideal R × run / $workers | $workers × \`foid run\` of R / $workers side by side (wall) | submit → done (wall ± 1 s, load at the end) | wall overhead against the side-by-side processes | CPU of foidd + workers (against R × one run) | foidd job time | units | foidd peak RSS | busier worker peak RSS | result size | fetch (\`foid result --json\`) |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
} > "$out"

for entry in $methods; do
  method=${entry%%:*}
  job_runs=$runs
  [[ $entry == *:* ]] && job_runs=${entry#*:}
  # R0 so that the in-process sample takes a few seconds: CVODE ≈ 17 µs a sample, exact ≈ 0.1.
  if [[ $method == exact ]]; then r0=400; else r0=10; fi
  load_run=$(load)
  cpu1=$(run_cpu "$method" "$r0")
  cpu2=$(run_cpu "$method" $((2 * r0)))
  one_run=$(awk -v a="$cpu1" -v b="$cpu2" -v r="$r0" 'BEGIN { printf "%.6f", (b - a) / r }')

  # The same runs as $workers processes side by side, each R / $workers runs: what the workers
  # would take with no service around them, under the same load.
  spec "$method" $((job_runs / workers)) > "$scratch/share.json"
  side_start=$(now)
  for ((w = 0; w < workers; ++w)); do
    "$foid" run --json "$scratch/share.json" > /dev/null < /dev/null &
  done
  wait
  side_wall=$(awk -v a="$side_start" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }')

  domain=$((150 + RANDOM % 50))
  rm -f "$scratch/foid.sqlite"*
  "$foidd" --db "$scratch/foid.sqlite" --domain "$domain" --workers "$workers" \
    "${unit_option[@]}" > "$scratch/foidd.log" 2>&1 < /dev/null &
  daemon=$!
  spec "$method" "$job_runs" > "$scratch/big.json"
  t0=$(now)
  job=$("$foid" submit "$scratch/big.json" --domain "$domain" --timeout 60 2> /dev/null < /dev/null)
  # Sample the workers' VmHWM while they live (they are foidd's children).
  worker_kib=0
  while ! "$foid" status "$job" --domain "$domain" --timeout 60 --json < /dev/null 2> /dev/null |
        grep -q '"state": *"\(done\|failed\|cancelled\)"'; do
    for pid in $(pgrep -P "$daemon" || true); do
      kib=$(hwm_kib "$pid")
      ((kib > worker_kib)) && worker_kib=$kib
    done
    sleep 1
  done
  "$foid" wait "$job" --domain "$domain" --timeout 60 --json > /dev/null < /dev/null
  t1=$(now)
  load_done=$(load)
  "$foid" result "$job" --domain "$domain" --timeout 120 --json > "$scratch/result.json" < /dev/null
  t2=$(now)
  foidd_kib=$(hwm_kib "$daemon")
  service_cpu=$(cpu_s "$daemon")
  for pid in $(pgrep -P "$daemon" || true); do
    kib=$(hwm_kib "$pid")
    ((kib > worker_kib)) && worker_kib=$kib
    service_cpu=$(awk -v a="$service_cpu" -v b="$(cpu_s "$pid")" 'BEGIN { printf "%.2f", a + b }')
  done
  kill -TERM "$daemon"
  wait "$daemon" || true
  daemon=
  python3 - "$scratch/result.json" "$method" "$job_runs" "$one_run" "$workers" "$t0" "$t1" "$t2" \
    "$foidd_kib" "$worker_kib" "$load_run" "$load_done" "$r0" "$service_cpu" "$side_wall" >> "$out" <<'PY'
import json, os, sys
path, method, runs, one_run, workers, t0, t1, t2, foidd_kib, worker_kib, load_run, load_done, r0, service_cpu, side_wall = sys.argv[1:]
result = json.load(open(path))
timing = result.get("timing", {})
runs, workers, one_run = int(runs), int(workers), float(one_run)
wall, fetch = float(t1) - float(t0), float(t2) - float(t1)
ideal = runs * one_run / workers
size = os.path.getsize(path)
cpu_ideal = runs * one_run
print("| %s | %d | %.2f ms (R0 = %s, load %s) | %.1f s | %.1f s | %.1f s (load %s) | %+.1f %% | %.1f s (%+.1f %%) | %.1f s | %s | %d MiB | %d MiB | %.1f MB | %.2f s |" % (
    method, runs, one_run * 1e3, r0, load_run, ideal, float(side_wall), wall, load_done,
    100 * (wall - float(side_wall)) / float(side_wall), float(service_cpu),
    100 * (float(service_cpu) - cpu_ideal) / cpu_ideal,
    float(timing.get("seconds", float("nan"))), timing.get("units", "?"), int(foidd_kib) // 1024,
    int(worker_kib) // 1024, size / 1e6, fetch))
PY
done
echo >> "$out"
echo "load average at the end $(load)" >> "$out"
