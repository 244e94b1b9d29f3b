#!/usr/bin/env bash
# Builds and runs conga's main demo: experiment D of the paper, two simulated Pandas that lift a
# plate 20 cm and keep it level under a push (examples/balance_plate). It installs missing Debian
# packages first (CONGA_SKIP_DEPS=1 skips that), builds in build/release and writes the CSV log,
# the JSON summary, the plots and the video into build/release/balance_plate/; it prints where.
#
#   ./scripts/demo.sh                 the plate demo (extra arguments go to balance_plate)
#   ./scripts/demo.sh experiments     the four inverse-kinematics experiments (conga_demo)
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo"

preset=release
jobs=${CONGA_JOBS:-2}
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}

if [[ "${CONGA_SKIP_DEPS:-0}" != 1 ]]; then
  bash scripts/install-deps.sh --demo
fi

cmake --preset "$preset" >/dev/null
build_dir="$repo/build/$preset"

if [[ "${1:-}" == experiments ]]; then
  shift
  path_file="$build_dir/conga_demo_path.txt"
  cmake --build --preset "$preset" --target conga_demo --parallel "$jobs"
  demo=$(<"$path_file")
  cd "$build_dir"
  echo "demo.sh: running $demo (in $build_dir)"
  exec "$demo" "$@"
fi

cmake --build --preset "$preset" --target balance_plate --parallel "$jobs"
out="$build_dir/balance_plate"
mkdir -p "$out"
cd "$out"
echo "demo.sh: running balance_plate (output in $out)"
echo
status=0
"$build_dir/examples/balance_plate/balance_plate" --csv run.csv --json run.json --plots plots \
  --video run.mp4 "$@" || status=$?
echo
echo "demo.sh: the log is $out/run.csv, the summary $out/run.json,"
echo "         the plots $out/plots/*.png and the video $out/run.mp4"
exit "$status"
