#!/usr/bin/env bash
# The install command of docs/python.md where nothing was installed by hand: a fresh Debian
# bookworm container (podman; the local base image docker/test.sh makes with debootstrap, no
# registry) gets this checkout's committed tree, runs the documented command exactly as the
# page writes it, and then, from / with an empty environment, imports foid with Debian's
# /usr/bin/python3 and runs a design job. Exits non-zero on any failure.
#   bash python/fresh_install_check.sh    (as root; about 20 min on a fresh 2-core machine)
# FOID_DOCKER_CACHE (default /var/tmp/foid-docker): shared with docker/test.sh (the base image).
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
cache=${FOID_DOCKER_CACHE:-/var/tmp/foid-docker}
base_image=localhost/debian:bookworm
log_tag=python/fresh_install_check.sh
# shellcheck source=docker/podman.sh
source "$repo/docker/podman.sh"

# The first shell block under "## Install" of docs/python.md: the command a user copies.
install_command=$(awk '/^## Install/ { section = 1; next }
                       section && /^```sh/ { block = 1; next }
                       block && /^```/ { exit }
                       block { print }' "$repo/docs/python.md")
[[ -n $install_command ]] || fail "docs/python.md has no sh block under ## Install"

install_packages "${podman_packages[@]}"
blockers=$(container_blockers)
[[ -z $blockers ]] || fail "this machine cannot run containers: ${blockers//$'\n'/; }"
configure_podman "$cache"
make_base_image

work=$(mktemp -d "${TMPDIR:-/tmp}/foid-python-fresh-XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir "$work/src"
git -C "$repo" archive HEAD | tar -x -C "$work/src"

log "running docs/python.md's install command in a fresh $base_image container"
cat >"$work/check.py" <<'PY'
import foid
design = foid.run("/foid/examples/design_alpha_1.0.json")
c = design["result"]["spectrum"]["c"]
print(f"foid {foid.__version__} from {foid.__file__}: design {design['status']}, "
      f"c0 = {c[0]:.6g} (input units)^2, c is {type(c).__name__} {c.dtype} {c.shape}")
PY
podman run --rm --network host -v "$work/src:/src:ro" -v "$work/check.py:/check.py:ro" \
  "$base_image" bash -euc "cp -a /src /foid && cd /foid && $install_command
    cd / && env -i /usr/bin/python3 /check.py"
log "passed"
