#!/usr/bin/env bash
# Set-up and incremental Release build, shared by the two README commands.
# Usage: tools/build.sh [extra cmake -D options]   (build directory: $ICUB_TWIN_BUILD_DIR or build/)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${ICUB_TWIN_BUILD_DIR:-$root/build}

"$root/tools/setup.sh"
if [[ ! -f "$build_dir/build.ninja" ]]; then
  cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
elif [[ $# -gt 0 ]]; then
  cmake "$build_dir" "$@" >/dev/null
fi
cmake --build "$build_dir" --parallel "$(nproc)"
