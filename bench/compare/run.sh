#!/usr/bin/env bash
# bench/compare/run.sh — foid against the tools a user would pick instead, on identical
# problems, in one run. Prints a table, writes bench/results.md and
# bench/results_design.svg (time against the FIR length m, log-log, fitted growth exponents).
#
#   bash bench/compare/run.sh [--quick] [--build DIR] [--out DIR]
#     --quick   m ∈ {10, 20}, objective A, one repetition, no service bench (about a minute)
#     --build   a configured build directory (default: build); only the targets needed are built
#     --out     where results.md and the SVG go (default: bench/)
#
# Peers, from Debian only (installed here if missing, which needs root): python3-cvxopt,
# python3-scipy, python3-numpy; gnuplot-nox for the plot; time (GNU time, /usr/bin/time, which
# measures each whole process: a minimal Debian has only the shell's keyword). The peers run on
# Debian's /usr/bin/python3.
#
# What is compared (bench/results.md says it again beside the numbers):
# - design: foid_compare_probe builds foid's design SDP and writes it out; sdp_cvxopt.py gives
#   cvxopt that very program (foid's dual is cvxopt's primal), so both solve the same SDP and
#   the optimum must agree to 1e-6 relative. foid's times: DesignInput end to end (default
#   backend, CSDP) and the bare solve of each backend; robust16 is the min-power design robust
#   over 16 scenarios (the repeated-design case: 51 constraints on the Gram block).
# - Table 1: the α = 0.9 experiment (3 designs, 3 × 100 Monte-Carlo runs), `foid run` as a whole
#   process, exact recursion and CVODE, against table1_numpy.py (spectral factor, lfilter,
#   least_squares on foid's designs) as a whole process (interpreter start and imports included).
# - one Monte-Carlo run (500 samples, 2 parameters), exact and CVODE, with CVODE's error.
# - the service (full mode): bench/run_service_bench.sh (ddsperf ping-pong, foid round trips,
#   1 vs 2 workers on design jobs and on one experiment).
# Every time is CPU seconds (user + system) unless it says wall: the machine may be shared,
# and CPU time is what a second program on it disturbs least. OPENBLAS_NUM_THREADS=1 for both
# sides (threaded OpenBLAS only spins on problems this small; the tests and workers run so).
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
quick=0
build_dir=$repo/build
out_dir=$repo/bench
while (($#)); do
  case $1 in
    --quick) quick=1 ;;
    --build) build_dir=$(cd "$2" && pwd); shift ;;
    --out) mkdir -p "$2"; out_dir=$(cd "$2" && pwd); shift ;;
    *) echo "run.sh: unknown option $1 (--quick, --build DIR, --out DIR)" >&2; exit 2 ;;
  esac
  shift
done

python=/usr/bin/python3
if ! "$python" -c 'import cvxopt, scipy, numpy' 2> /dev/null || ! command -v gnuplot > /dev/null ||
   [[ ! -x /usr/bin/time ]]; then
  if ((EUID != 0)); then
    echo "run.sh: needs python3-cvxopt python3-scipy python3-numpy gnuplot-nox time" \
         "(apt-get as root)" >&2
    exit 2
  fi
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
    python3-cvxopt python3-scipy python3-numpy gnuplot-nox time > /dev/null
fi
if [[ ! -f $build_dir/CMakeCache.txt ]]; then
  echo "run.sh: $build_dir is not a configured build directory (cmake -S $repo -B $build_dir -G Ninja" \
       "-DFOID_BUILD_BENCHMARKS=ON first)" >&2
  exit 2
fi
cmake --build "$build_dir" --target foid foid_compare_probe --parallel 2 > /dev/null
probe=$build_dir/bench/foid_compare_probe
foid=$build_dir/client/foid
export OPENBLAS_NUM_THREADS=1

scratch=$(mktemp -d /tmp/foid-compare-XXXXXX)
trap 'rm -rf "$scratch"' EXIT
results=$scratch/results.jsonl
echo "{\"kind\": \"machine\", \"cores\": $(nproc), \"load_start\": \"$(cut -d' ' -f1-3 /proc/loadavg)\"," \
     "\"date\": \"$(date -u +%Y-%m-%dT%H:%M:%SZ)\", \"quick\": $quick}" > "$results"

if ((quick)); then sizes=(10 20); objectives=(A); repeats=1; else
  sizes=(10 20 40 80 160); objectives=(A D E min-power robust16); repeats=3; fi

echo "design SDP: foid vs cvxopt on the identical program" >&2
for objective in "${objectives[@]}"; do
  for m in "${sizes[@]}"; do
    echo "  $objective m = $m" >&2
    foid_line=$("$probe" design "$m" "$objective" "$scratch/sdp.json")
    cvxopt_line=$("$python" "$repo/bench/compare/sdp_cvxopt.py" "$scratch/sdp.json")
    echo "{\"kind\": \"design\", \"foid\": $foid_line, \"cvxopt\": $cvxopt_line}" >> "$results"
  done
done

# Whole-process CPU seconds (user + system), wall seconds and peak RSS of a command; the
# median of $repeats runs by CPU. $1: label, then the command.
measure() {
  local label=$1; shift
  local lines=()
  for ((i = 0; i < repeats; ++i)); do
    /usr/bin/time -f '%U %S %e %M' -o "$scratch/time" "$@" > "$scratch/stdout"
    lines+=("$(awk '{printf "%.4f %.4f %d", $1 + $2, $3, $4}' "$scratch/time")")
  done
  printf '%s\n' "${lines[@]}" | sort -n | sed -n "$(((repeats + 1) / 2))p" |
    awk -v label="$label" '{printf "{\"kind\": \"process\", \"label\": \"%s\", \"cpu_s\": %s, \"wall_s\": %s, \"max_rss_kb\": %s}\n", label, $1, $2, $3}' >> "$results"
}

echo "Table 1 (α = 0.9): foid run, whole process, against the numpy/scipy pipeline" >&2
for method in exact cvode; do
  sed "s/\"method\": \"cvode\"/\"method\": \"$method\"/" \
    "$repo/examples/paper_experiment_alpha_0.9.json" > "$scratch/table1_$method.json"
  measure "foid run, $method" "$foid" run --json "$scratch/table1_$method.json"
  cp "$scratch/stdout" "$scratch/table1_$method.result.json"
done
measure "numpy/scipy pipeline" "$python" "$repo/bench/compare/table1_numpy.py" \
  "$scratch/table1_exact.result.json"
echo "{\"kind\": \"table1_mape\", \"numpy\": $(cat "$scratch/stdout")}" >> "$results"
measure "python3 -c 'import numpy, scipy.signal, scipy.optimize' (the peer's start)" \
  "$python" -c 'import numpy, scipy.signal, scipy.optimize'
measure "foid --version (foid's start)" "$foid" --version

echo "one Monte-Carlo run" >&2
for method in exact cvode; do
  echo "{\"kind\": \"run\", \"foid\": $("$probe" run "$method")}" >> "$results"
done

if ((!quick)); then
  echo "service: bench/run_service_bench.sh (a few minutes)" >&2
  bash "$repo/bench/run_service_bench.sh" "$build_dir" --json > "$scratch/service.txt" 2>&1 || true
  "$python" "$repo/bench/compare/service_summary.py" "$scratch/service.txt" >> "$results" || true
fi

echo "{\"kind\": \"machine_end\", \"load_end\": \"$(cut -d' ' -f1-3 /proc/loadavg)\"}" >> "$results"
cp "$results" "$out_dir/results.jsonl"
"$python" "$repo/bench/compare/report.py" "$results" "$out_dir"
