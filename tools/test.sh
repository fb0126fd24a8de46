#!/usr/bin/env bash
# The README's test command: set up, build, and run the whole CTest suite (non-zero on any failure).
# Extra arguments go to the main ctest, e.g. `tools/test.sh -L unit`. After the main suite, the
# fuzz suite (tests/fuzz, label `fuzz`) is built with clang in its own build directory
# ($ICUB_TWIN_FUZZ_BUILD_DIR or build-fuzz/) and every fuzz target runs for a bounded time.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${ICUB_TWIN_BUILD_DIR:-$root/build}
fuzz_dir=${ICUB_TWIN_FUZZ_BUILD_DIR:-$root/build-fuzz}
"$root/tools/build.sh"
status=0
(cd "$build_dir" && ctest --output-on-failure --parallel "$(nproc)" --timeout 1500 "$@") || status=$?

if [[ ! -f "$fuzz_dir/build.ninja" ]]; then
  cmake -S "$root" -B "$fuzz_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DICUB_TWIN_FUZZ=ON \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >/dev/null
fi
cmake --build "$fuzz_dir" --parallel "$(nproc)"
(cd "$fuzz_dir" && ctest --output-on-failure --parallel "$(nproc)" -L fuzz) || status=$?
exit "$status"
