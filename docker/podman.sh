# shellcheck shell=bash
# Sourced, not run: what docker/test.sh (the full image test) and docker/smoke_test.sh (CI's
# quick container check) share, so that CI exercises the very install and configuration steps
# the full test depends on. The sourcing script sets `log_tag` (its name, for the log lines).
# No Docker engine or registry is needed (../shared/CONTAINERS.md).

started=${started:-$SECONDS}

log() { printf '[%s %4d s] %s\n' "${log_tag:-podman}" $((SECONDS - started)) "$*"; }
fail() {
  log "FAIL: $*"
  exit 1
}

# podman without systemd or syslog: drop its complaints that it cannot set up health-check
# timers (the tests run a HEALTHCHECK by hand) or that aardvark-dns cannot reach syslog.
podman() {
  command podman "$@" 2> >(grep -v -e 'unable to get systemd connection' \
    -e 'failed to connect to syslog' >&2)
}

# What podman needs to build and run a Dockerfile as root on bookworm, installed with
# --no-install-recommends as CI does, so every helper that is only recommended is named:
#   runc                 crun (podman's first choice) refuses a hybrid cgroup layout
#   netavark, iptables   the container network; netavark runs iptables, which it only
#                        recommends: without it the first RUN of a build fails with
#                        "netavark: No such file or directory (os error 2)"
#   aardvark-dns         containers on a network find each other by name (Compose services)
#   buildah, uidmap, fuse-overlayfs, slirp4netns   podman's recommended helpers
#   debootstrap          the local debian:bookworm base image
# shellcheck disable=SC2034  # used by the sourcing scripts
podman_packages=(podman buildah runc uidmap fuse-overlayfs slirp4netns netavark aardvark-dns
                 iptables debootstrap)

# Installs those of the named Debian packages that are missing (as root). A package that
# cannot be installed fails the caller.
install_packages() {
  local missing=() package
  for package in "$@"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  ((${#missing[@]})) || return 0
  [[ $(id -u) -eq 0 ]] || fail "missing packages: ${missing[*]}; run as root"
  log "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null ||
    fail "apt-get install ${missing[*]} failed"
}

# Writes podman's configuration and storage settings under "$1" and exports them: runc and low
# ulimits as ../shared/CONTAINERS.md says; no systemd or journald here, so cgroupfs and plain
# log files; netavark with aardvark-dns so that containers on a network find each other by
# name, as under docker compose.
configure_podman() {
  local cache=$1
  mkdir -p "$cache/networks"
  cat >"$cache/containers.conf" <<EOF
[containers]
default_ulimits = ["nofile=4096:4096", "nproc=4096:4096"]
log_driver = "k8s-file"
[engine]
runtime = "runc"
cgroup_manager = "cgroupfs"
events_logger = "file"
events_logfile_path = "$cache/events.log"
[network]
network_backend = "netavark"
network_config_dir = "$cache/networks"
EOF
  cat >"$cache/storage.conf" <<EOF
[storage]
driver = "overlay"
graphroot = "$cache/storage"
runroot = "$cache/run"
EOF
  export CONTAINERS_CONF=$cache/containers.conf CONTAINERS_STORAGE_CONF=$cache/storage.conf
}

# Why this machine cannot run a container at all, or nothing if it can: the kernel features
# a rootful podman container needs, each probed directly. Prints one reason per line.
container_blockers() {
  if ! unshare --mount --uts --ipc --pid --fork true 2>/dev/null; then
    local why
    why="cannot create mount/UTS/IPC/PID namespaces ($(unshare --mount --pid --fork true 2>&1 | head -n 1))"
    # In a chroot whose directory is no mount point, making / private fails with EINVAL.
    mountpoint -q / || why+="; / is not a mount point (a chroot? bind-mount its directory onto itself)"
    echo "$why"
  fi
  unshare --net true 2>/dev/null ||
    echo "cannot create a network namespace (unshare --net: $(unshare --net true 2>&1 | head -n 1))"
  grep -qw overlay /proc/filesystems 2>/dev/null || modprobe overlay 2>/dev/null ||
    echo "the kernel has no overlay file system (not in /proc/filesystems)"
  [[ -d /sys/fs/cgroup ]] && [[ -n $(ls -A /sys/fs/cgroup 2>/dev/null) ]] ||
    echo "no cgroup file system is mounted at /sys/fs/cgroup"
  return 0
}

# The first bookworm URI of /etc/apt/sources.list or sources.list.d (one-line or deb822 form)
# whose suite is "$1".
apt_uri() {
  local suite=$1
  # shellcheck disable=SC2086  # the globs may match nothing
  {
    # A missing file is no error (a minimal bookworm has no sources.list.d/*.sources, and
    # under pipefail cat's failure would end the script).
    { cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null || true; } |
      awk -v suite="$suite" '$1 == "deb" {
        for (i = 2; i < NF; i++) if ($i ~ /^[a-z+]+:\/\//) { if ($(i + 1) == suite) print $i; break }
      }'
    { cat /etc/apt/sources.list.d/*.sources 2>/dev/null || true; } |
      awk -v suite="$suite" 'BEGIN { RS = "" } {
        uris = ""; matched = 0; n = split($0, lines, "\n")
        for (j = 1; j <= n; j++) {
          if (lines[j] ~ /^URIs:/) { split(lines[j], words, /[ \t]+/); uris = words[2] }
          if (lines[j] ~ /^Suites:/) {
            m = split(lines[j], words, /[ \t]+/)
            for (k = 2; k <= m; k++) if (words[k] == suite) matched = 1
          }
        }
        if (matched && uris != "") print uris
      }'
  } | head -n 1
}

# Imports $base_image (localhost/debian:bookworm), made once by debootstrap from this machine's
# Debian mirror and cached as a tarball in $cache, unless podman holds it already.
make_base_image() {
  if podman image exists "$base_image"; then
    log "base image $base_image: cached"
    return
  fi
  local tarball=$cache/debian-bookworm.tar
  if [[ ! -s $tarball ]]; then
    local mirror security rootfs=$cache/rootfs
    mirror=$(apt_uri bookworm)
    mirror=${mirror:-http://deb.debian.org/debian}
    security=$(apt_uri bookworm-security)
    log "debootstrap bookworm from $mirror (once; cached in $tarball)"
    rm -rf "$rootfs"
    debootstrap --variant=minbase bookworm "$rootfs" "$mirror" >"$cache/debootstrap.log" 2>&1 ||
      { tail -n 20 "$cache/debootstrap.log"; fail "debootstrap failed ($cache/debootstrap.log)"; }
    {
      echo "deb $mirror bookworm main"
      echo "deb $mirror bookworm-updates main"
      [[ -z $security ]] || echo "deb $security bookworm-security main"
    } >"$rootfs/etc/apt/sources.list"
    rm -rf "$rootfs"/var/cache/apt/archives/*.deb "$rootfs"/var/cache/apt/*.bin \
      "$rootfs"/var/lib/apt/lists/*
    tar -C "$rootfs" -cf "$tarball.part" .
    mv "$tarball.part" "$tarball"
    rm -rf "$rootfs"
  fi
  log "importing $tarball as $base_image"
  podman import --quiet "$tarball" "$base_image" >/dev/null
}
