#!/usr/bin/env bash
# Checks that every public header compiles on its own (-fsyntax-only, one translation unit per
# header that includes only it): a header must include what it uses. The tests cannot check this
# any more since their third-party headers are precompiled (tests/CMakeLists.txt, CONGA_TEST_PCH).
#
#   scripts/check_headers.sh              clang++ if present, else g++; 2 jobs
#   CXX=g++ CONGA_JOBS=4 scripts/check_headers.sh
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo"
cxx=${CXX:-$(command -v clang++ || command -v g++)}
jobs=${CONGA_JOBS:-2}
export cxx repo

check_one() {
  local header=$1
  if ! printf '#include "%s"\n' "${header#include/}" |
    "$cxx" -std=c++20 -fsyntax-only -Wall -Wextra -Wpedantic -Werror -I"$repo/include" \
      -isystem /usr/include/eigen3 -x c++ - 2>"$repo/build/check_headers.${header//\//_}.log"; then
    echo "check_headers: $header does not compile on its own:"
    cat "$repo/build/check_headers.${header//\//_}.log"
    return 1
  fi
  rm -f "$repo/build/check_headers.${header//\//_}.log"
}
export -f check_one

mkdir -p build
# impl/ and detail/ hold internals that their owning header includes at a fixed point (e.g.
# kinematics/impl/chain_impl.hpp at the end of chain.hpp); they are not included on their own.
headers=$(git ls-files 'include/conga/*.hpp' 'include/conga/**/*.hpp' | grep -v -e '/impl/' -e '/detail/')
# conga/optim/ceres.hpp needs Ceres' headers (Debian: libceres-dev), as its component does.
if [[ ! -f /usr/include/ceres/ceres.h ]]; then
  headers=$(grep -v '^include/conga/optim/ceres.hpp$' <<<"$headers")
fi
count=$(wc -l <<<"$headers")
if xargs -P "$jobs" -I{} bash -c 'check_one "$@"' _ {} <<<"$headers"; then
  echo "check_headers: $count headers compile on their own ($cxx)"
else
  echo "check_headers: some of the $count headers do not compile on their own" >&2
  exit 1
fi
