#!/usr/bin/env bash
# Installs the Debian 12 packages conga needs to build, test, benchmark and render.
#
# - Does nothing (not even `apt-get update`) when every package is already installed.
# - Otherwise runs `apt-get update` once and installs only the missing packages.
# - Uses apt-get directly as root and through sudo otherwise; never asks a question.
#
# Usage: scripts/install-deps.sh            (safe to run any number of times)
#        scripts/install-deps.sh --demo     the same plus what only the main demo uses (ffmpeg:
#                                           91 packages, 150 MB, for the demo's video; the tests
#                                           check the demo's fallback, PNG frames, without it)
#        CONGA_SKIP_DEPS=1 scripts/test.sh  (callers skip this step entirely)
set -euo pipefail

# The list, with the reason for each package (README.md "Dependencies" repeats it for users).
packages=(
  build-essential   # g++ 12 and make
  cmake             # 3.25, the minimum we require
  ninja-build       # the generator of every CMake preset
  pkg-config        # finds OSMesa/EGL for the render component
  libeigen3-dev     # the only dependency of the header-only core
  liburdfdom-dev    # URDF parsing (component conga::urdf)
  libceres-dev      # Ceres solver back-end (component conga::ceres)
  libosmesa6-dev    # off-screen software GL context (component conga::render)
  libegl-dev        # EGL headers for the surfaceless back-end of conga::render
  libegl-mesa0      # Mesa's EGL driver (llvmpipe without a display)
  libgl-dev         # OpenGL headers
  libgbm-dev        # buffer allocation used by Mesa's surfaceless EGL
  libpng-dev        # PNG output of the renderer
  libgtest-dev      # GoogleTest, the unit-test framework
  libgmock-dev      # GoogleMock (matchers used by some tests)
  nlohmann-json3-dev # JSON reader for tests that compare against reference data (tests only)
  libbenchmark-dev  # Google Benchmark, the only place speed is measured
  liborocos-kdl-dev # Orocos KDL, a peer library timed beside ours in benchmarks
  time              # /usr/bin/time -v for scripts/measure_compile_time.sh
  gnuplot-nox       # the plate demo's plots (balance_plate --plots), PNG through pngcairo
  libmujoco-dev     # MuJoCo 2.2.2, the second plant (component conga::mujoco, --plant mujoco)
  clang             # the second compiler: CI builds and runs the suite with clang++ as well
  libclang-rt-14-dev # clang's sanitizer runtimes (ASan, UBSan, TSan); only recommended by clang
  clang-format      # CI's format check against .clang-format
  valgrind          # CI runs the cdts and optim tests under memcheck once
  python3-venv      # the venv of the Python package's build and tests (scripts/test_python.sh)
  python3-dev       # Python.h for the extension module conga._core
)
if [[ "${1:-}" == --demo ]]; then
  packages+=(ffmpeg)  # the plate demo's video (balance_plate --video); PNG frames without it
elif [[ -n "${1:-}" ]]; then
  echo "install-deps: unknown argument '$1' (usage: scripts/install-deps.sh [--demo])" >&2
  exit 2
fi

missing=()
for pkg in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Abbrev}' "$pkg" 2>/dev/null || true)
  # "ii " means installed and configured; anything else (absent, half-installed) needs apt.
  if [[ "$status" != "ii"* ]]; then
    missing+=("$pkg")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} Debian packages are already installed"
  exit 0
fi

if [[ $(id -u) -eq 0 ]]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "install-deps: missing packages: ${missing[*]}" >&2
  echo "install-deps: not root and sudo is not available; install them as root and retry" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
