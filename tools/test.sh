#!/usr/bin/env bash
# The README's test command: set up, build, and run the whole CTest suite (non-zero on any failure).
# Extra arguments go to ctest, e.g. `tools/test.sh -L unit`.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${ICUB_TWIN_BUILD_DIR:-$root/build}
"$root/tools/build.sh"
cd "$build_dir"
ctest --output-on-failure --parallel "$(nproc)" --timeout 1500 "$@"
