#!/usr/bin/env bash
# The largest simulate job the spec parser accepts (10^7 samples, ~690 MB of result JSON),
# through foidd and in-process, compared as the text each prints:
#
#   bench/large_result.sh [BUILD_DIR] [SAMPLES]     (defaults: build, 10000000)
#
# It starts foidd on a fresh database in a temporary folder (loopback-only DDS, domain 201),
# submits the job with `foid submit --wait`, prints `foid result JOB --json` to a file, runs
# `foid run --json` on the same spec, and compares the two files with the lines that must
# differ removed (the job id, the daemon id `foid result` adds, and the "timing" block:
# wall-clock). It prints the wall times, the size of the result as text and as stored, the
# database's, foidd's peak RSS and the number of result pages, and exits 1 if the
# documents differ. Streaming comparison: no process but foid and foidd holds the document.
set -euo pipefail
build=$(realpath "${1:-build}")
samples=${2:-10000000}
here=$(cd "$(dirname "$0")/.." && pwd)
cmake --build "$build" --target foidd foid foid-worker >/dev/null
folder=$(mktemp -d /tmp/foid-large-XXXXXX)
trap 'kill "$daemon" 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$folder"' EXIT
export CYCLONEDDS_URI="file://$here/examples/cyclonedds-local.xml"
python3 - "$here/examples/simulate_alpha_0.9.json" "$samples" >"$folder/spec.json" <<'PY'
import json, sys
spec = json.load(open(sys.argv[1]))
spec["samples"] = int(sys.argv[2])
spec["simulation"] = {"method": "exact"}
json.dump(spec, sys.stdout)
PY
"$build/server/foidd" --db "$folder/foid.sqlite" --domain 201 2>"$folder/foidd.log" &
daemon=$!
foid="$build/client/foid"
seconds() { date +%s.%N; }
t0=$(seconds)
job=$("$foid" submit "$folder/spec.json" --domain 201 --timeout 60)
"$foid" wait "$job" --domain 201 --timeout 60 --json >/dev/null
t1=$(seconds)
"$foid" result "$job" --domain 201 --timeout 60 --json >"$folder/served.json"
t2=$(seconds)
"$foid" run "$folder/spec.json" --json >"$folder/local.json"
t3=$(seconds)
rss_kib=$(awk '/VmHWM/ {print $2}' "/proc/$daemon/status")
# Without the job id and daemon id lines and the timing block (dump(2) puts each on lines of
# their own; `foid result` names the daemon that holds the job, `foid run` has none).
strip() { sed -e '/^  "job": /d' -e '/^  "daemon": /d' -e '/^  "timing": {/,/^  },\?$/d' "$1"; }
if cmp -s <(strip "$folder/served.json") <(strip "$folder/local.json"); then same=yes; else same=no; fi
bytes=$(stat -c %s "$folder/served.json")
# The result's text and what the database holds for it (zstd frames, docs/service.md "Storage"),
# and the database file with its WAL.
read -r stored compressed < <(python3 -c "import sqlite3,sys; print(*sqlite3.connect(sys.argv[1]).execute('SELECT sum(text_bytes), sum(length(bytes)) FROM document_pieces WHERE document = -1').fetchone())" "$folder/foid.sqlite")
database=$(cat "$folder/foid.sqlite" "$folder/foid.sqlite-wal" 2>/dev/null | wc -c)
printf 'samples %s: submit+run+wait %.1f s, foid result %.1f s (%d bytes of text, stored in %d; database %d bytes with its WAL; fetched in about %d pages of <= 4 MiB; %d bytes printed), foid run %.1f s; foidd peak RSS %d MiB; identical apart from job/daemon/timing: %s\n' \
  "$samples" "$(echo "$t1 - $t0" | bc)" "$(echo "$t2 - $t1" | bc)" "$stored" "$compressed" "$database" \
  "$(( stored / (3 << 20) + 1 ))" "$bytes" "$(echo "$t3 - $t2" | bc)" "$(( rss_kib / 1024 ))" "$same"
[ "$same" = yes ]
