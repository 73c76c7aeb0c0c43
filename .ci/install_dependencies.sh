#!/usr/bin/env bash
# Installs foid's build and test dependencies from Debian bookworm's archive (as root).
# Quick when everything is already there: apt-get runs only for missing packages.
#   bash .ci/install_dependencies.sh                            everything (CI, developers)
#   FOID_INSTALL_TEST_TOOLS=0 bash .ci/install_dependencies.sh  only what compiling foidd,
#       foid-worker and foid needs (-DFOID_BUILD_TESTS=OFF -DFOID_BUILD_BENCHMARKS=OFF): the
#       Docker image's build stage (docker/Dockerfile)
set -euo pipefail

install_test_tools=${FOID_INSTALL_TEST_TOOLS:-1}
[[ $install_test_tools == [01] ]] ||
  { echo "foid: FOID_INSTALL_TEST_TOOLS must be 0 or 1, not '$install_test_tools'" >&2; exit 2; }

# What CMake finds when it configures foid with tests and benchmarks off.
packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libsundials-dev nlohmann-json3-dev libcli11-dev
  cyclonedds-dev cyclonedds-tools libsqlite3-dev libdsdp-dev libsdp-dev liblapack-dev
  # Debian's libblas.so.3 and liblapack.so.3 become OpenBLAS (alternatives, priority 90
  # over the reference BLAS's 10): a design at m = 160 runs 4× faster, at m = 80 2×
  # (bench/results.md, *BLAS*). The serial build: each worker is its own process, running one
  # solve on one core. Where apt also brings the pthread build (a minimal bookworm does, for
  # the -dev packages), that one takes priority (100) and foid runs it with one thread.
  libopenblas0-serial
  libboost-dev                # header-only Boost.Math (core/design, core/experiment, client)
  libmatio-dev                # `foid export --format mat` writes MATLAB v5 files
  libfftw3-dev                # the multisine and binary signals' DFTs (core/simulation)
  libcpp-httplib-dev          # foidd --http: /metrics and the dashboard (server/http; links libcpp-httplib.so)
  libsystemd-dev              # foidd's sd_notify: READY, WATCHDOG, STOPPING (deploy/systemd)
  libzstd-dev                 # stored result documents are zstd frames (server/store)
)
# The test suite, benchmarks and fuzzers, the tools the tests run, and lld.
test_packages=(
  lld  # links the test programs in a third of GNU ld's time (CMakeLists.txt, FOID_USE_LLD)
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-scipy python3-numpy # the export tests read them back with scipy.io.loadmat
  # The Python package (python/, docs/python.md; built with the tests): pybind11 and the
  # headers of Debian's python3, and its pytest suite, with matplotlib for the Table 1 example
  # and mypy's stubtest for the type stubs.
  python3-dev pybind11-dev python3-pytest python3-matplotlib mypy
  openssl  # `foid security` writes the project CA and identities with the openssl command
  clang libclang-rt-14-dev  # the libFuzzer targets (tests/run_fuzzers.sh)
  # SUNDIALS' CMake config asks for OpenMP; under clang that is LLVM's runtime, which a fresh
  # bookworm lacks (the fuzz build's configure fails with "Could NOT find OpenMP_C").
  libomp-14-dev
  gnuplot-nox chromium libpng-dev  # foid plot / foid report, and the report's browser test
  iproute2  # `ip netns`: the remote-host tests' network namespaces (a minimal bookworm lacks it)
  systemd  # `systemd-analyze verify` of deploy/systemd/foidd.service (tests/server/systemd_unit_test)
)

((install_test_tools == 0)) || packages+=("${test_packages[@]}")

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if ((${#missing[@]})); then
  if [[ $(id -u) -ne 0 ]]; then
    echo "foid: missing packages: ${missing[*]}; run as root (or: sudo apt-get install ${missing[*]})" >&2
    exit 1
  fi
  echo "foid: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
