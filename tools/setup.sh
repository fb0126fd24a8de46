#!/usr/bin/env bash
# Installs the Debian 12 packages icub-twin needs, and only the missing ones.
# Idempotent and silent when everything is already present; needs root (or sudo) to install.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git clang-format
  # the fuzz suite (tests/fuzz): clang and its libFuzzer / sanitizer runtimes
  clang libclang-rt-14-dev
  # libraries (see README "Dependencies")
  libmujoco-dev libosmesa6-dev libopencv-dev libeigen3-dev liburdfdom-dev libvlfeat-dev
  liblinear-dev libgtest-dev libgmock-dev libbenchmark-dev libyaml-cpp-dev nlohmann-json3-dev
  libcli11-dev libspdlog-dev zlib1g-dev
  # libmujoco-dev's CMake config names /usr/include/libqhull_r as an include directory
  libqhull-dev
  # the optional EGL rendering backend (-DICUB_TWIN_GL_BACKEND=EGL): libEGL + glvnd's libOpenGL
  libegl-dev libopengl-dev
  # optimised BLAS (run-time CPU dispatch) for the recognition coders' matrix products
  libopenblas-pthread-dev
  # the Python example recognizer (examples/recognizers/) and the fake recognizers of the tests
  python3 python3-opencv python3-numpy
  # video for scenario reports
  ffmpeg
  # a single-node Slurm for the array-job tests (tools/cluster/slurm-local.sh starts it)
  slurmctld slurmd slurm-client munge
  # icub-twin rehearse: its live view's HTTP/WebSocket server and its prompt
  libcivetweb-dev libedit-dev
  # the live view's browser test: headless Chromium driven by Selenium
  chromium chromium-driver python3-selenium
)

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$package")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}" >&2
as_root=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  as_root=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
# An install can fail on stale package lists (fresh machine, or lists older than the archive):
# refresh them first when they are absent, and once more on failure.
if [[ -z "$(ls -A /var/lib/apt/lists 2>/dev/null | grep -v -e lock -e partial)" ]]; then
  "${as_root[@]}" apt-get update -qq
fi
if ! "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/tmp/icub-twin-setup.log 2>&1; then
  "${as_root[@]}" apt-get update -qq
  "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/tmp/icub-twin-setup.log 2>&1 ||
    { tail -20 /tmp/icub-twin-setup.log >&2; echo "setup: apt-get install failed (log: /tmp/icub-twin-setup.log)" >&2; exit 1; }
fi
echo "setup: done" >&2
