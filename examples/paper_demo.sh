#!/usr/bin/env bash
# The main job: install, build, print the paper's three discrete OE models, simulate the
# α = 0.9 plant and identify its model, then start foidd in the background on a local SQLite
# file, submit the paper's three experiments through the client, print their tables (the
# paper's Tables 1-3) and stop the daemon.
set -euo pipefail
cd "$(dirname "$0")/.."

bash .ci/install_dependencies.sh
bash .ci/build.sh build-release -DCMAKE_BUILD_TYPE=Release -DFOID_BUILD_TESTS=OFF \
  -DFOID_BUILD_BENCHMARKS=OFF >/dev/null

foid=build-release/client/foid
foidd=build-release/server/foidd
declare -A printed=(
  [1.0]="0.0487 q^-1 / (1 - 0.9512 q^-1)                      (eq. 31)"
  [0.9]="(0.0156 + 0.0379 q^-1) / (1 - 0.9397 q^-1)           (eq. 34)"
  [1.1]="(0.0327 - 0.0262 q^-1) / (1 - 1.86 q^-1 + 0.8663 q^-2) (eq. 36; delay implicit)"
)
for alpha in 1.0 0.9 1.1; do
  echo "=== The paper's model for alpha = $alpha (k = 1, T = 1 s, 1 ORA pair on [0.1, 100] rad/s)"
  echo "  paper prints: G0(q) = ${printed[$alpha]}"
  "$foid" model "examples/paper_model_alpha_$alpha.json"
  echo
done

echo "=== Simulate the alpha = 0.9 plant with CVODE (500 samples, white input, noise variance 0.1)"
"$foid" run examples/simulate_alpha_0.9.json --data-out build-release/simulated_alpha_0.9.csv
echo
echo "=== Identify the OE model from those data (numerator free, as in the paper)"
"$foid" run examples/identify_alpha_0.9.json --data build-release/simulated_alpha_0.9.csv
echo
echo "=== Beyond the paper: the same data with no plant at all (ARX -> SRIV -> PEM, orders 2/1/0)"
"$foid" run examples/identify_structure_alpha_0.9.json --data build-release/simulated_alpha_0.9.csv
echo
echo "=== Beyond the paper: fit k, T and alpha directly, on data of a 20-pair plant (9-pair model, then the paper's 1 pair)"
"$foid" run examples/simulate_alpha_0.9_high_fidelity.json \
  --data-out build-release/simulated_alpha_0.9_high_fidelity.csv >/dev/null
"$foid" run examples/identify_order_alpha_0.9.json --data build-release/simulated_alpha_0.9_high_fidelity.csv
"$foid" run examples/identify_order_alpha_0.9_paper_ora.json \
  --data build-release/simulated_alpha_0.9_high_fidelity.csv

# The daemon: loopback DDS (unless CYCLONEDDS_URI says otherwise), a DDS domain of this run's
# own so that no other foidd on the machine answers, a fresh database in build-release/.
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$PWD/examples/cyclonedds-local.xml}"
domain=$((1 + $$ % 230))
database=build-release/paper_demo.sqlite
rm -f "$database" "$database-wal" "$database-shm"
echo
echo "=== Starting foidd (2 workers, DDS domain $domain, database $database)"
"$foidd" --db "$database" --domain "$domain" --workers 2 2>build-release/foidd.log &
daemon=$!
trap 'kill -TERM $daemon 2>/dev/null; wait $daemon 2>/dev/null || true' EXIT
"$foid" health --domain "$domain" --timeout 30

for alpha in 1.0 0.9 1.1; do
  echo
  echo "=== The paper's Table for alpha = $alpha through foidd: A-optimal designs (m = 20) at"
  echo "    delta = 1, 170, 1000, 100 Monte-Carlo runs each (realize -> CVODE -> PEM),"
  echo "    spread over the workers; compare with docs/reproduction.md"
  "$foid" submit "examples/paper_experiment_alpha_$alpha.json" --wait --domain "$domain"
done

echo
echo "=== The stored jobs"
"$foid" list --domain "$domain"
kill -TERM "$daemon"
wait "$daemon"
trap - EXIT
echo "foidd stopped; its log is build-release/foidd.log"
