#!/usr/bin/env bash
# How fast foidd's pipeline runs many small jobs on 1 and on 2 workers when no client shares
# the cores.
#
#   bench/queued_jobs_throughput.sh [BUILD_DIR] [--jobs N] [--rounds R] [--spec FILE]
#                                    [--baseline DIR] [--json]
#
# --baseline DIR: a directory holding another build's foidd and foid-worker (copies of an
# earlier commit's, say); each round then drains with it too, beside this build's, alternating.
#
# Submitting K jobs from `foid submit` processes costs a client process per job (≈ 25 ms of CPU
# each, bench/results.md), on the same two cores the workers need, so a throughput measured
# while the client submits mixes the client's share into the service's. This bench separates the
# two in time:
#   1. fill: a foidd whose workers never answer (a stand-in executable that sleeps) accepts the
#      N jobs from `foid submit` loops; nothing runs;
#   2. SIGTERM: foidd kills its workers, re-queues their units and closes the database, so
#      every job is queued in the file;
#   3. drain: copies of that file are opened by a foidd with 1 and with 2 real workers, in
#      turn (R rounds, alternating, so both see the same machine); no client runs while the
#      queue drains (the bench polls the file with sqlite3 every 0.2 s, a read-only
#      connection). Throughput = (jobs − 1) / (last finished_at − first finished_at), both
#      written by foidd into the jobs rows. (Not from the first started_at: the jobs the fill's
#      workers took keep the started_at of the fill, so a span from it counted the time since
#      the fill, which grew from round to round; that made every rate before 2026-12-25 too
#      low.) CPU = what foidd and its workers used (GNU time's user + system of foidd, which
#      waits for its workers), foidd's start and stop included.
# The ratio of the two throughputs is the service's own 2-worker speed-up for this job mix;
# the machine's ceiling is printed beside it (two `foid run` processes of one job each, at once,
# against one: what a second core gives a second process right now).
#
# Needs: a configured build directory (its foidd, foid-worker and foid are built here), sqlite3
# and GNU time (Debian: sqlite3, time).
set -euo pipefail

build_dir=build
jobs=200
rounds=3
baseline=
json=false
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
spec=$repo/examples/design_alpha_1.0.json
while (($# > 0)); do
  case $1 in
    --jobs) jobs=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;;
    --spec) spec=$2; shift 2 ;;
    --baseline) baseline=$2; shift 2 ;;
    --json) json=true; shift ;;
    -*) echo "queued_jobs_throughput.sh: unknown option $1" >&2; exit 2 ;;
    *) build_dir=$1; shift ;;
  esac
done
for tool in sqlite3 /usr/bin/time; do
  command -v "$tool" > /dev/null || { echo "queued_jobs_throughput.sh: $tool not found (Debian: sqlite3, time)" >&2; exit 2; }
done
if [[ ! -f $build_dir/CMakeCache.txt ]]; then
  echo "queued_jobs_throughput.sh: $build_dir is not a configured build directory" >&2
  exit 2
fi
if [[ -n $baseline && ! -x $baseline/foidd ]]; then
  echo "queued_jobs_throughput.sh: --baseline $baseline holds no foidd" >&2
  exit 2
fi
nice -n 10 cmake --build "$build_dir" --target foidd foid-worker foid --parallel 2 > /dev/null
foidd=$build_dir/server/foidd
foid=$build_dir/client/foid

export CYCLONEDDS_URI="file://$repo/tests/cyclonedds-loopback.xml"
domain=$((1 + $$ % 230))
scratch=$(mktemp -d "${TMPDIR:-/tmp}/queued-jobs-XXXXXX")
daemon_pid=  # foidd's pid
waited_pid=  # the process to wait for: foidd, or GNU time around it
cleanup() {
  if [[ -n $daemon_pid ]]; then kill "$daemon_pid" 2> /dev/null || true; fi
  if [[ -n $waited_pid ]]; then wait "$waited_pid" 2> /dev/null || true; fi
  rm -rf "$scratch"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# A worker that never answers: foidd hands it units, which stay running until the SIGTERM
# re-queues them.
printf '#!/bin/sh\nexec sleep 3600\n' > "$scratch/silent-worker"
chmod +x "$scratch/silent-worker"

wait_for_health() {
  local deadline=$((SECONDS + 60))
  until "$foid" --domain "$domain" --timeout 2 health > /dev/null 2>&1; do
    ((SECONDS < deadline)) || { echo "queued_jobs_throughput.sh: foidd did not answer within 60 s" >&2; exit 1; }
    sleep 0.2
  done
}

# 1. fill
"$foidd" --db "$scratch/filled.sqlite" --domain "$domain" --workers 2 --peer-discovery 0 \
  --worker-executable "$scratch/silent-worker" 2> "$scratch/fill.log" &
daemon_pid=$!
waited_pid=$daemon_pid
wait_for_health
for ((i = 0; i < jobs; i++)); do
  "$foid" --domain "$domain" submit "$spec" > /dev/null 2>&1
done
# 2. SIGTERM: every job queued in the file
kill -TERM "$daemon_pid"
wait "$daemon_pid"
daemon_pid= waited_pid=
queued=$(sqlite3 "$scratch/filled.sqlite" "SELECT count(*) FROM jobs WHERE state = 0")
if ((queued != jobs)); then
  echo "queued_jobs_throughput.sh: $queued of $jobs jobs queued after the fill" >&2
  exit 1
fi

# 3. drain: one copy of the file on $1 workers by the foidd $2; writes "jobs_per_s
# cpu_ms_per_job" to $scratch/rate-$1 (run in this shell, not a subshell, so that cleanup sees
# the daemon).
drain() {
  local workers=$1 daemon=$2 db=$scratch/drain-$1.sqlite
  cp "$scratch/filled.sqlite" "$db"
  /usr/bin/time -f '%U %S' -o "$scratch/time-$workers" \
    "$daemon" --db "$db" --domain "$domain" --workers "$workers" --peer-discovery 0 \
    2> "$scratch/drain-$workers.log" &
  waited_pid=$!
  # GNU time's child is foidd: the SIGTERM goes to it, and time reports it with its workers.
  until daemon_pid=$(pgrep -P "$waited_pid" -x foidd); do sleep 0.05; done
  local deadline=$((SECONDS + 600))
  until [[ $(sqlite3 -readonly "$db" "SELECT count(*) FROM jobs WHERE state IN (0, 1)" 2> /dev/null || echo busy) == 0 ]]; do
    ((SECONDS < deadline)) || { echo "queued_jobs_throughput.sh: the queue did not drain within 600 s" >&2; exit 1; }
    sleep 0.2
  done
  kill -TERM "$daemon_pid"
  wait "$waited_pid"
  daemon_pid= waited_pid=
  local failed
  failed=$(sqlite3 "$db" "SELECT count(*) FROM jobs WHERE state <> 2")
  if ((failed != 0)); then
    echo "queued_jobs_throughput.sh: $failed jobs did not end done (log: $scratch/drain-$workers.log)" >&2
    exit 1
  fi
  local span
  span=$(sqlite3 "$db" "SELECT max(finished_at) - min(finished_at) FROM jobs")
  read -r user system < "$scratch/time-$workers"
  awk -v n="$jobs" -v span="$span" -v user="$user" -v sys="$system" \
    'BEGIN { printf "%.2f %.2f\n", (n - 1) / span, 1000 * (user + sys) / n }' > "$scratch/rate-$workers"
}

# The machine's ceiling: one `foid run` against two at once (CPU-bound, no service).
ceiling() {
  local start end one two
  start=$(date +%s.%N); "$foid" run "$spec" > /dev/null; end=$(date +%s.%N)
  one=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')
  start=$(date +%s.%N)
  "$foid" run "$spec" > /dev/null & "$foid" run "$spec" > /dev/null; wait
  end=$(date +%s.%N)
  two=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')
  awk -v one="$one" -v two="$two" 'BEGIN { printf "%.2f\n", 2 * one / two }'
}

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
results=()
for ((round = 1; round <= rounds; round++)); do
  for build in ${baseline:+baseline} this; do
    daemon=$foidd
    [[ $build == baseline ]] && daemon=$baseline/foidd
    drain 1 "$daemon"; read -r rate1 cpu1 < "$scratch/rate-1"
    drain 2 "$daemon"; read -r rate2 cpu2 < "$scratch/rate-2"
    results+=("$round $build $rate1 $cpu1 $rate2 $cpu2")
  done
  machine=$(ceiling)
  results+=("$round machine $machine")
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

if $json; then
  printf '{"jobs": %d, "spec": "%s", "load_before": "%s", "load_after": "%s", "rounds": [' \
    "$jobs" "$(basename "$spec")" "$load_before" "$load_after"
  separator=
  for row in "${results[@]}"; do
    read -r round build rate1 cpu1 rate2 cpu2 <<< "$row"
    if [[ $build == machine ]]; then
      printf '%s{"round": %d, "two_processes_speedup": %s}' "$separator" "$round" "$rate1"
    else
      printf '%s{"round": %d, "build": "%s", "one_worker_jobs_per_s": %s, "one_worker_cpu_ms_per_job": %s, "two_workers_jobs_per_s": %s, "two_workers_cpu_ms_per_job": %s}' \
        "$separator" "$round" "$build" "$rate1" "$cpu1" "$rate2" "$cpu2"
    fi
    separator=', '
  done
  printf ']}\n'
else
  echo "queued jobs: $jobs × $(basename "$spec"), no client while they run; load average $load_before before, $load_after after"
  printf '%-6s %-9s %-16s %-13s %-17s %-13s %-7s\n' round build "1 worker jobs/s" "CPU ms a job" "2 workers jobs/s" "CPU ms a job" "2 / 1"
  for row in "${results[@]}"; do
    read -r round build rate1 cpu1 rate2 cpu2 <<< "$row"
    if [[ $build == machine ]]; then
      printf '%-6s 2 `foid run` processes at once against one: %s×\n' "$round" "$rate1"
    else
      printf '%-6s %-9s %-16s %-13s %-17s %-13s %-7s\n' "$round" "$build" "$rate1" "$cpu1" "$rate2" "$cpu2" \
        "$(awk -v a="$rate1" -v b="$rate2" 'BEGIN { printf "%.2f×", b / a }')"
    fi
  done
fi
