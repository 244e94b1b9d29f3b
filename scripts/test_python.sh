#!/usr/bin/env bash
# Builds the Python package `conga` into a virtual environment and runs its tests (tests/python).
#
#   ./scripts/test_python.sh            after `scripts/test.sh` (or on its own): the `release`
#                                       preset's build tree is reused when it exists
#   ./scripts/test_python.sh werror     the preset whose build tree to reuse
#
# - The venv is build/python-venv (PEP 668: Debian's python3 does not take pip packages), with
#   the pinned tools of python/requirements.txt.
# - The extension is built once by `pip install --no-build-isolation .` into the persistent
#   build/python/<wheel tag>/ (scikit-build-core), so a second run only recompiles what changed.
#   When build/<preset>/ already holds the conga::precompiled and conga::urdf archives, the
#   extension links those instead of compiling them again.
# - Under a sanitizer preset (name containing asan or tsan) it only says so and exits 0: the
#   extension would need the sanitizer runtime preloaded into the Python interpreter.
#
# Environment: CONGA_PYTHON (default python3) is the interpreter the venv is made from;
# CONGA_JOBS (default 2) the build parallelism.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo"

preset=${1:-${CONGA_PRESET:-release}}
case "$preset" in
  *asan* | *tsan*)
    echo "test_python.sh: skipped under the sanitizer preset '$preset' (the Python extension is" \
      "tested under the default and werror presets)"
    exit 0
    ;;
esac

venv=build/python-venv
if [[ ! -x "$venv/bin/python" ]]; then
  "${CONGA_PYTHON:-python3}" -m venv "$venv"
fi
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r python/requirements.txt

settings=()
if [[ -f "build/$preset/src/precompiled/libconga_precompiled.a" ]]; then
  settings+=(--config-settings=cmake.define.CONGA_PYTHON_PREBUILT="$repo/build/$preset")
fi
export CMAKE_BUILD_PARALLEL_LEVEL=${CONGA_JOBS:-2}
start=$(date +%s)
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check --no-build-isolation \
  --no-deps "${settings[@]}" .
echo "test_python.sh: extension built and installed in $(($(date +%s) - start)) s"

# Run from the tests' directory so that `import conga` finds the installed package, not the
# source tree's python/conga (which has no compiled extension).
cd tests/python
"$repo/$venv/bin/python" -m pytest -q -p no:cacheprovider .
