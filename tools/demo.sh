#!/usr/bin/env bash
# The README's main job: set up, build, and run `icub-twin demo` headless.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/build.sh"
exec "${ICUB_TWIN_BUILD_DIR:-$root/build}/tools/icub-twin" demo "$@"
