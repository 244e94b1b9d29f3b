#!/usr/bin/env bash
# Builds conga and runs its whole test suite.
#
#   ./scripts/test.sh            installs missing Debian packages, configures the `release`
#                                preset (build/release), builds with 2 jobs, runs ctest with 2 jobs
#   ./scripts/test.sh asan       the same with another preset from CMakePresets.json
#   CONGA_PRESET=werror ./scripts/test.sh   the same, preset taken from the environment
#
# Environment: CONGA_SKIP_DEPS=1 skips scripts/install-deps.sh; CONGA_JOBS (default 2) sets the
# build and test parallelism; GALLIUM_DRIVER defaults to llvmpipe so render tests draw in software.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo"

preset=${1:-${CONGA_PRESET:-release}}
jobs=${CONGA_JOBS:-2}
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}

if [[ "${CONGA_SKIP_DEPS:-0}" != 1 ]]; then
  bash scripts/install-deps.sh
fi

echo "test.sh: preset '$preset', $jobs jobs"
cmake --preset "$preset"
cmake --build --preset "$preset" --parallel "$jobs"
# The test presets refuse to pass when no test exists (noTestsAction: error).
ctest --preset "$preset" --output-on-failure --parallel "$jobs"
bash scripts/test_python.sh "$preset"  # the Python package: build once, pytest (skipped under sanitizers)
