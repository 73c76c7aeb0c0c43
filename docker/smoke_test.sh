#!/usr/bin/env bash
# CI's container check (tests/run_all.sh runs it first), about a minute: what docker/test.sh
# needs from the machine, without compiling foid in an image (that is docker/test.sh, 30 min
# on a fresh, busy 2-core machine; docs/service.md, Deploy with Docker).
#   1. podman's chain installed by the same function docker/test.sh uses (docker/podman.sh),
#      with --no-install-recommends: a package missing from that list fails here (without
#      iptables: "netavark: No such file or directory" at the first RUN of a build);
#   2. a base image from Debian's busybox-static (no registry), a `podman build` whose RUN needs
#      the container network, and a `podman run` of the result on a bridge network;
#   3. docker/compose.yaml through Debian's docker-compose on podman's Docker API: `config`,
#      then `up` (the client profile must stay down), `run -d` of the client service, which
#      waits for foidd to be healthy, resolves the service name foidd and reaches it over TCP;
#      the named volume foid-data and the examples mount checked; `down`. No `docker` program
#      is needed (docker-compose's attached run and exec would need one).
#      The services run busybox commands instead of foidd (an override file names the image
#      and commands); everything else — profiles, volumes, network, names — is the file's own.
# A machine that cannot run containers at all (no namespaces, no overlay, no cgroups) prints
# "SKIP: …" with the reason and exits 0; anything else that goes wrong exits non-zero.
#   bash docker/smoke_test.sh    (as root)
# FOID_DOCKER_SMOKE_CACHE (default /var/tmp/foid-docker-smoke): podman's configuration and
# storage, apart from docker/test.sh's so that neither removes the other's images.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
cache=${FOID_DOCKER_SMOKE_CACHE:-/var/tmp/foid-docker-smoke}
run=foid-smoke-$$
log_tag=docker/smoke_test.sh
# shellcheck source=docker/podman.sh
source "$repo/docker/podman.sh"

install_packages "${podman_packages[@]}" docker-compose busybox-static
blockers=$(container_blockers)
if [[ -n $blockers ]]; then
  log "SKIP: this machine cannot run containers: ${blockers//$'\n'/; }"
  exit 0
fi
configure_podman "$cache"

work=$(mktemp -d "${TMPDIR:-/tmp}/$run-XXXXXX")
base=localhost/foid-smoke-base:$run
image=localhost/foid-smoke:$run
compose=(docker-compose --project-name "$run" -f "$repo/docker/compose.yaml"
         -f "$work/override.yaml")
service=  # podman's Docker API service, once started

cleanup() {
  local status=$?
  [[ -z $service ]] || "${compose[@]}" --profile client down --volumes >/dev/null 2>&1 || true
  local container
  for container in $(podman ps --all --quiet --filter "label=foid-smoke=$run" 2>/dev/null); do
    podman rm --force --time 0 "$container" >/dev/null 2>&1 || true
  done
  podman network rm --force "$run" >/dev/null 2>&1 || true
  podman rmi --force "$image" "$base" >/dev/null 2>&1 || true
  if [[ -n $service ]]; then kill "$service" 2>/dev/null || true; wait "$service" 2>/dev/null || true; fi
  rm -rf "$work"
  if ((status)); then log "failed (exit $status)"; else log "passed"; fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# 1. The base image: a rootfs of busybox alone, from the Debian package.
mkdir -p "$work/rootfs/bin" "$work/context"
cp /bin/busybox "$work/rootfs/bin/busybox"
ln -s busybox "$work/rootfs/bin/sh"
tar -C "$work/rootfs" -cf "$work/busybox.tar" .
podman import --quiet "$work/busybox.tar" "$base" >/dev/null
log "imported $base from busybox-static ($(stat -c %s "$work/busybox.tar") bytes)"

# 2. A build with a RUN: podman gives each RUN a network namespace through netavark.
cat >"$work/context/Containerfile" <<EOF
FROM $base
RUN /bin/busybox --install -s /bin && mkdir -p /etc /var/lib/foid && echo built >/etc/foid-smoke
EOF
podman build --quiet --format docker -t "$image" "$work/context" >/dev/null ||
  fail "podman build (a RUN on the container network) failed"
log "podman build with a RUN: $image"

podman network create "$run" >/dev/null
addresses=$(podman run --rm --label "foid-smoke=$run" --network "$run" "$image" \
  sh -c 'cat /etc/foid-smoke && ip -o -4 addr show')
grep -q '^built$' <<<"$addresses" || fail "the built image lacks the RUN's file: $addresses"
address=$(awk '$2 != "lo" && $3 == "inet" { print $2 ": " $4; exit }' <<<"$addresses")
[[ -n $address ]] || fail "the container on bridge network $run has no IPv4 address: $addresses"
log "podman run on bridge network $run: $address"

# 3. docker/compose.yaml through Debian's docker-compose (1.29: the Compose file schema, with
#    profiles) talking to podman's Docker API. Bookworm's podman-compose (1.0.3) has no
#    `config` and ignores profiles, so it could not check them. The services run the small
#    image: an override file names it and their commands; the rest is the file's own.
# foidd's stand-in keeps what a client sends it on the named volume and is healthy once it
# listens; the client's resolves the service name (aardvark-dns), sends a line over TCP and
# checks the examples mount.
cat >"$work/override.yaml" <<EOF
services:
  foidd:
    image: $image
    command: ["sh", "-c", "trap 'exit 0' TERM; touch /var/lib/foid/listening; nc -l -p 7400 >/var/lib/foid/received; sleep 600 & wait"]
    healthcheck:
      test: ["CMD", "test", "-e", "/var/lib/foid/listening"]
  client:
    image: $image
    command: ["sh", "-c", "nslookup foidd >/dev/null && test -s /examples/design_alpha_1.0.json && echo from-client | nc -w 5 foidd 7400"]
EOF
"${compose[@]}" config --quiet || fail "docker-compose config rejects docker/compose.yaml"
[[ $("${compose[@]}" config --profiles) == client ]] ||
  fail "docker/compose.yaml should have exactly the profile client"
log "docker-compose config: docker/compose.yaml is valid, profile client"

# `command`: the podman function would put a subshell between $! and the service, and the
# cleanup's kill would leave the service running.
command podman system service --time 0 "unix://$work/podman.sock" >"$work/service.log" 2>&1 &
service=$!
export DOCKER_HOST=unix://$work/podman.sock
for _ in $(seq 50); do [[ -S $work/podman.sock ]] && break; sleep 0.1; done

"${compose[@]}" up -d --no-build >"$work/up.log" 2>&1 ||
  { cat "$work/up.log"; fail "docker-compose up failed"; }
running=$(podman ps --filter "label=com.docker.compose.project=$run" \
  --format '{{index .Labels "com.docker.compose.service"}}')
grep -qx foidd <<<"$running" || fail "docker-compose up did not start foidd (running: $running)"
! grep -qx client <<<"$running" || fail "docker-compose up started the client despite its profile"
log "docker-compose up: foidd only (the client service stays in its profile)"

# Without systemd podman cannot time the HEALTHCHECK: run it by hand until foidd is healthy,
# which the client's depends_on (condition: service_healthy) waits for.
daemon=$(podman ps --filter "label=com.docker.compose.project=$run" \
  --filter "label=com.docker.compose.service=foidd" --format '{{.Names}}')
healthy=false
for _ in $(seq 20); do
  podman healthcheck run "$daemon" >"$work/health.log" 2>&1 && { healthy=true; break; }
  sleep 0.5
done
$healthy || {
  cat "$work/health.log"
  podman ps --all --filter "label=com.docker.compose.project=$run"
  podman logs "$daemon"
  fail "foidd's stand-in ($daemon) did not become healthy"
}
# Detached: an attached `run` needs the `docker` program (or an attach that podman 4.3's Docker
# API does not give docker-compose 1.29); the client's exit code comes from `podman wait`.
client=$(timeout 60 "${compose[@]}" --profile client run -d client 2>"$work/run.log" | tail -n 1) ||
  { cat "$work/run.log"; fail "docker-compose run client failed to start it"; }
[[ -n $client ]] || { cat "$work/run.log"; fail "docker-compose run -d printed no container"; }
code=$(timeout 60 podman wait "$client") || fail "the client container $client did not end"
if [[ $code != 0 ]]; then
  podman logs "$client" || true
  fail "the client service failed (exit $code: name foidd, TCP, /examples)"
fi
podman rm "$client" >/dev/null
received=
for _ in $(seq 10); do
  received=$(podman exec "$daemon" cat /var/lib/foid/received 2>/dev/null || true)
  [[ $received == from-client ]] && break
  sleep 0.5
done
[[ $received == from-client ]] ||
  fail "foidd's volume does not hold what the client sent (got '$received')"
log "docker-compose run client: waited for foidd healthy, resolved the name, sent over TCP"
"${compose[@]}" down --volumes >/dev/null 2>&1 || fail "docker-compose down failed"
log "docker-compose down"
