#!/usr/bin/env bash
# Measures what a user's translation unit costs to compile: each TU is compiled RUNS times and
# the median CPU time (user + system, what the compiler really spent; wall time grows when other
# jobs share the machine), the median wall time and the median peak memory (RSS) are printed as
# a Markdown table (docs/benchmarks.md keeps it).
#
#   scripts/measure_compile_time.sh             the table of docs/benchmarks.md: <conga/conga.hpp>
#                                               with an empty main, the three user programs of
#                                               tests/install/compile_time/ and the umbrella test
#   scripts/measure_compile_time.sh FILE...     other translation units
#   CXX=clang++ RUNS=5 CONGA_PREFIX=/opt/conga scripts/measure_compile_time.sh
#
# CONGA_PREFIX: compile against an installed conga (its include/), as a user would; default the
# repository's include/ (the same headers). Flags: -std=c++20 -O2, as a Release build.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cxx=${CXX:-g++}
runs=${RUNS:-3}
include_dir=${CONGA_PREFIX:+$CONGA_PREFIX/include}
include_dir=${include_dir:-$repo/include}
flags=(-std=c++20 -O2 -I"$include_dir" -isystem /usr/include/eigen3)

if [[ ! -x /usr/bin/time ]]; then
  echo "measure_compile_time: /usr/bin/time is missing (Debian package 'time'; see scripts/install-deps.sh)" >&2
  exit 1
fi
work=$(mktemp -d -t conga-compile-time.XXXXXX)
trap 'rm -rf "$work"' EXIT

if (($# == 0)); then
  printf '#include <conga/conga.hpp>\nint main() {}\n' >"$work/umbrella_header.cpp"
  set -- "$work/umbrella_header.cpp" \
    "$repo/tests/install/compile_time/urdf_fk.cpp" \
    "$repo/tests/install/compile_time/panda_dynamics.cpp" \
    "$repo/tests/install/compile_time/dual_arm_solve.cpp" \
    "$repo/tests/umbrella/umbrella_test.cpp"
fi

median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

echo "compiler: $("$cxx" --version | head -n 1); flags: -std=c++20 -O2; runs: $runs"
echo "headers:  $include_dir"
echo "load:     $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min averages) at the start"
echo
echo "| translation unit | median CPU [s] | median wall [s] | peak RSS [MiB] |"
echo "|---|---|---|---|"
for source_file in "$@"; do
  seconds=() cpu_seconds=() kilobytes=()
  for ((run = 1; run <= runs; ++run)); do
    /usr/bin/time -v -o "$work/time.txt" "$cxx" "${flags[@]}" -I"$repo/tests" \
      -DCONGA_TEST_DATA_DIR=\"\" -DCONGA_ROBOTS_DIR=\"\" -c "$source_file" -o "$work/tu.o"
    # "Elapsed (wall clock) time (h:mm:ss or m:ss): 0:01.23"
    wall=$(sed -n 's/.*Elapsed (wall clock) time.*: //p' "$work/time.txt")
    seconds+=("$(awk -F: '{ s = 0; for (i = 1; i <= NF; ++i) s = s * 60 + $i; printf "%.2f", s }' <<<"$wall")")
    user=$(sed -n 's/.*User time (seconds): //p' "$work/time.txt")
    system=$(sed -n 's/.*System time (seconds): //p' "$work/time.txt")
    cpu_seconds+=("$(awk -v u="$user" -v s="$system" 'BEGIN { printf "%.2f", u + s }')")
    kilobytes+=("$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work/time.txt")")
  done
  name=${source_file#"$repo"/}
  [[ "$source_file" == "$work/umbrella_header.cpp" ]] && name='`#include <conga/conga.hpp>`, empty main'
  mib=$(awk -v kb="$(median "${kilobytes[@]}")" 'BEGIN { printf "%.0f", kb / 1024 }')
  echo "| $name | $(median "${cpu_seconds[@]}") | $(median "${seconds[@]}") | $mib |"
done
echo
echo "load:     $(cut -d' ' -f1-3 /proc/loadavg) at the end"
