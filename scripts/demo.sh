#!/usr/bin/env bash
# Builds and runs conga's demo program (target `conga_demo`) in the `release` build tree.
# It installs missing Debian packages first (CONGA_SKIP_DEPS=1 skips that) and runs the demo
# from build/release, so any file it writes lands there; it prints where.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo"

preset=release
jobs=${CONGA_JOBS:-2}
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}

if [[ "${CONGA_SKIP_DEPS:-0}" != 1 ]]; then
  bash scripts/install-deps.sh
fi

cmake --preset "$preset" >/dev/null
build_dir="$repo/build/$preset"
# The top-level CMakeLists.txt writes the demo's path here when the target exists.
path_file="$build_dir/conga_demo_path.txt"
if [[ ! -f "$path_file" ]]; then
  echo "demo.sh: this checkout has no conga_demo target yet (examples/ defines it)" >&2
  exit 1
fi
cmake --build --preset "$preset" --target conga_demo --parallel "$jobs"
demo=$(<"$path_file")
cd "$build_dir"
echo "demo.sh: running $demo (in $build_dir)"
echo
exec "$demo" "$@"
