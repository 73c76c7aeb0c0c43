#!/usr/bin/env bash
# Configures and builds foid into the given directory with extra CMake arguments.
#   .ci/build.sh BUILD_DIR [cmake args…]
set -euo pipefail
build_dir=$1
shift
cmake -S "$(dirname "$0")/.." -B "$build_dir" -G Ninja "$@" >/dev/null
cmake --build "$build_dir" -j "$(nproc)"
