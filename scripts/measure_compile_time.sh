#!/usr/bin/env bash
# Measures how long one typical translation unit takes to compile: it includes
# <conga/algebra.hpp>, composes two motors and moves a point
# (benchmarks/compile_time/motor_compose.cpp). Reports the median wall time and the median peak
# memory (RSS) of the compiler over several runs, as measured by /usr/bin/time -v, and the median
# CPU time (wall time grows when other jobs share the machine; CPU time much less).
#
#   scripts/measure_compile_time.sh                  g++ -std=c++20 -O2, 5 runs
#   CXX=clang++ RUNS=9 scripts/measure_compile_time.sh
#   scripts/measure_compile_time.sh path/to/other.cpp   another translation unit
#
# The issue's goal is at most 1.5 s with g++ -O2 on the 2-core reference machine.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source_file=${1:-$repo/benchmarks/compile_time/motor_compose.cpp}
cxx=${CXX:-g++}
runs=${RUNS:-5}
flags=(-std=c++20 -O2)

if [[ ! -x /usr/bin/time ]]; then
  echo "measure_compile_time: /usr/bin/time is missing (Debian package 'time'; see scripts/install-deps.sh)" >&2
  exit 1
fi
eigen_include=/usr/include/eigen3
work=$(mktemp -d -t conga-compile-time.XXXXXX)
trap 'rm -rf "$work"' EXIT

seconds=()
cpu_seconds=()
kilobytes=()
for ((run = 1; run <= runs; ++run)); do
  /usr/bin/time -v -o "$work/time.txt" \
    "$cxx" "${flags[@]}" -I"$repo/include" -isystem "$eigen_include" -c "$source_file" \
    -o "$work/tu.o"
  # "Elapsed (wall clock) time (h:mm:ss or m:ss): 0:01.23"
  wall=$(sed -n 's/.*Elapsed (wall clock) time.*: //p' "$work/time.txt")
  seconds+=("$(awk -F: '{ s = 0; for (i = 1; i <= NF; ++i) s = s * 60 + $i; printf "%.3f", s }' <<<"$wall")")
  user=$(sed -n 's/.*User time (seconds): //p' "$work/time.txt")
  system=$(sed -n 's/.*System time (seconds): //p' "$work/time.txt")
  cpu_seconds+=("$(awk -v u="$user" -v s="$system" 'BEGIN { printf "%.3f", u + s }')")
  kilobytes+=("$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work/time.txt")")
done

median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
median_seconds=$(median "${seconds[@]}")
median_cpu=$(median "${cpu_seconds[@]}")
median_mib=$(awk -v kb="$(median "${kilobytes[@]}")" 'BEGIN { printf "%.0f", kb / 1024 }')

echo "translation unit: ${source_file#"$repo"/}"
echo "compiler:         $("$cxx" --version | head -n 1)"
echo "flags:            ${flags[*]}"
echo "runs:             $runs (wall seconds: ${seconds[*]})"
echo "median wall time: ${median_seconds} s"
echo "median CPU time:  ${median_cpu} s (user + system; less sensitive to other load than wall time)"
echo "median peak RSS:  ${median_mib} MiB"
echo "machine load:     $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min averages)"
