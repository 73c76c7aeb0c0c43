#!/usr/bin/env bash
# Builds the foid image with podman and runs it end to end: foidd in a container on a podman
# network, a design job submitted from a client container that finds the daemon by its name
# through docker/cyclonedds.xml, its result read; then foidd is stopped (SIGTERM), its
# container removed, a new one started on the same volume, and the result read again: it must
# be the same JSON, byte for byte. Exits non-zero on any failure.
#   bash docker/test.sh        (as root; installs podman and its helpers if they are missing)
# No Docker engine or registry is needed (../shared/CONTAINERS.md): the base image
# localhost/debian:bookworm is made with debootstrap from this machine's Debian mirror.
# FOID_DOCKER_CACHE (default /var/tmp/foid-docker) keeps podman's configuration and storage
# (so the image layers) and the debootstrap tarball between runs.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
cache=${FOID_DOCKER_CACHE:-/var/tmp/foid-docker}
base_image=localhost/debian:bookworm
image=localhost/foid:test
run=foid-test-$$
network=$run
volume=$run-data
daemon=$run-foidd
spec=design_alpha_1.0.json
log_tag=docker/test.sh
# shellcheck source=docker/podman.sh
source "$repo/docker/podman.sh"

build_image() {
  log "podman build $image (a changed source tree compiles the three programs; log: $cache/build.log)"
  local build_started=$SECONDS
  # Each line of the log starts with the seconds since the build began.
  if ! nice -n 10 podman build --format docker --build-arg "BASE_IMAGE=$base_image" \
      -f "$repo/docker/Dockerfile" -t "$image" "$repo" 2>&1 |
      while IFS= read -r line; do printf '%5d s  %s\n' $((SECONDS - build_started)) "$line"; done \
        >"$cache/build.log"; then
    tail -n 60 "$cache/build.log"
    fail "podman build failed (full log: $cache/build.log)"
  fi
  grep -E '  (\[[0-9]/[0-9]\] )?STEP |Using cache|Linking CXX executable' \
    "$cache/build.log" | cut -c 1-150 | sed 's/^/    /'
  local bytes
  bytes=$(podman image inspect --format '{{.Size}}' "$image")
  log "image $image built in $((SECONDS - build_started)) s: $((bytes / 1000000)) MB"
}

cleanup() {
  local status=$?
  local container
  for container in $(podman ps --all --quiet --filter "label=foid-test=$run" 2>/dev/null); do
    podman rm --force --time 0 "$container" >/dev/null 2>&1 || true
  done
  podman volume rm --force "$volume" >/dev/null 2>&1 || true
  podman network rm --force "$network" >/dev/null 2>&1 || true
  if ((status)); then log "failed (exit $status)"; else log "passed"; fi
}

start_daemon() {
  # Without systemd podman cannot time the HEALTHCHECK itself: run it by hand below.
  podman run --detach --name "$daemon" --label "foid-test=$run" --network "$network" \
    --network-alias foidd --volume "$volume:/var/lib/foid" --health-interval disable \
    "$image" >/dev/null
  local tries
  for ((tries = 0; tries < 60; tries++)); do
    # The image's HEALTHCHECK (foid health inside the foidd container).
    if podman healthcheck run "$daemon" >/dev/null 2>&1; then
      log "foidd is up in container $daemon (image HEALTHCHECK: healthy)"
      return
    fi
    if [[ $(podman inspect --format '{{.State.Running}}' "$daemon") != true ]]; then
      podman logs "$daemon" || true
      fail "foidd exited"
    fi
    sleep 1
  done
  podman logs "$daemon" || true
  fail "foidd did not become healthy within 60 s"
}

stop_daemon() {
  local stop_started=$SECONDS code
  podman stop --time 30 "$daemon" >/dev/null
  code=$(podman inspect --format '{{.State.ExitCode}}' "$daemon")
  log "foidd stopped by SIGTERM in $((SECONDS - stop_started)) s, exit code $code; its log:"
  podman logs "$daemon" 2>&1 | sed 's/^/    /'
  [[ $code == 0 ]] || fail "foidd did not stop cleanly (exit code $code)"
  podman rm "$daemon" >/dev/null
}

# A client in a container of its own on the network: `foid ARGS…` with the examples mounted.
client() {
  podman run --rm --label "foid-test=$run" --network "$network" --no-healthcheck \
    --volume "$repo/examples:/examples:ro" "$image" foid "$@"
}

# The value of "key" in the object "object" of foid's pretty-printed JSON (keys are sorted,
# so the first such key after the object opens is the object's own).
json_number() {
  awk -v object="\"$2\": {" -v key="\"$3\": " 'index($0, object) { inside = 1 }
    inside && index($0, key) { sub(/.*: /, ""); sub(/,$/, ""); print; exit }' "$1"
}

report() {
  log "$1: spectrum power c0 = $(json_number "$2" spectrum power)," \
    "A objective = $(json_number "$2" objective value)," \
    "realized sample power = $(json_number "$2" signal sample_power)"
}

install_packages "${podman_packages[@]}"
blockers=$(container_blockers)
[[ -z $blockers ]] || fail "this machine cannot run containers: ${blockers//$'\n'/; }"
configure_podman "$cache"
trap cleanup EXIT
trap 'exit 130' INT TERM
make_base_image
build_image

podman network create "$network" >/dev/null
podman volume create "$volume" >/dev/null
log "network $network, volume $volume"
start_daemon
client health | sed 's/^/    /'

log "submitting examples/$spec from a client container"
submission=$(client submit "/examples/$spec" --json)
job=$(sed -n 's/.*"job": *"\([0-9a-f]*\)".*/\1/p' <<<"$submission" | head -n 1)
[[ -n $job ]] || fail "no job id in the submit reply: $submission"
log "job id: $job"
client wait "$job" --max-wait 120 | sed 's/^/    /'
before=$cache/$run-before.json after=$cache/$run-after.json
client result "$job" --json >"$before"
grep -q '"status": "done"' "$before" || fail "job $job did not finish as done: $(head -c 400 "$before")"
report "computed in the container" "$before"
client list | sed 's/^/    /'

log "restart: stopping foidd, removing its container, starting a new one on volume $volume"
stop_daemon
start_daemon
client health | sed 's/^/    /'
client result "$job" --json >"$after"
report "read back after the restart" "$after"
if ! cmp --silent "$before" "$after"; then
  diff "$before" "$after" | head -n 20
  fail "the result read after the restart differs from the one computed before"
fi
log "identical result JSON before and after the restart ($(wc -c <"$after") bytes," \
  "sha256 $(sha256sum "$after" | cut -c 1-16))"
rm -f "$before" "$after"
stop_daemon
