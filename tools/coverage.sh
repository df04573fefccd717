#!/usr/bin/env bash
# Line and branch coverage of geometry/ and src/ with gcov (docs/coverage.md):
#   g++ --coverage build in build-coverage/ (separate from the normal build), the whole test suite
#   (without the consumer test), then gcovr reports for geometry/ and src/ (text summary, per-file
#   tables and an HTML page in build-coverage/coverage/).
# Usage: tools/coverage.sh [--hostile-fp] [--no-build]
#   --hostile-fp  also links fuzz/hostile_fp_environment.cpp into every executable and runs the
#                 suite a second time with AUVPLAN_HOSTILE_FP=1 (FTZ + DAZ + rounding upward at the
#                 start of every test process); its result goes to build-coverage/hostile-fp.log.
#   --no-build    reuse the existing build (only rerun the tests and the reports).
# -O1 keeps the suite's run time near the Release one; line attribution stays reliable at -O1.
# -fprofile-update=atomic: the optimiser and the Monte Carlo sampler count from several threads;
# plain counter updates race and gcov then reports negative counts, which gcovr 5.2 cannot parse.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build-coverage"
jobs="${AUVPLAN_JOBS:-$(nproc)}"
hostile=0
rebuild=1
for arg in "$@"; do
  case "$arg" in
    --hostile-fp) hostile=1 ;;
    --no-build) rebuild=0 ;;
    *) echo "usage: $0 [--hostile-fp] [--no-build]" >&2; exit 2 ;;
  esac
done
mkdir -p "$build"
# ccache (when installed) makes a re-run after a small change cheap; it caches the .gcno notes too.
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# The hostile-FP object goes onto the link line of every C++ executable (not into the C compiler
# checks, which link without libstdc++).
extra_libraries=""
if ((hostile)); then
  g++ -std=c++20 -O1 -c "$here/fuzz/hostile_fp_environment.cpp" -o "$build/hostile_fp_environment.o"
  extra_libraries="$build/hostile_fp_environment.o"
fi
if ((rebuild)); then
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Coverage \
    -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
    -DCMAKE_CXX_FLAGS_COVERAGE="-O1 --coverage -fprofile-update=atomic -DNDEBUG" \
    -DCMAKE_C_FLAGS_COVERAGE="-O1 --coverage -fprofile-update=atomic -DNDEBUG" \
    -DCMAKE_EXE_LINKER_FLAGS="--coverage" -DCMAKE_SHARED_LINKER_FLAGS="--coverage" \
    -DCMAKE_CXX_STANDARD_LIBRARIES="$extra_libraries" \
    -DAUVPLAN_BUILD_BENCHMARKS=OFF -DAUVPLAN_SHARED_DATA_DIR="${AUVPLAN_SHARED_DATA_DIR:-$here/../shared/data}" \
    "${launcher[@]}"
  cmake --build "$build" -j "$jobs"
fi
find "$build" -name '*.gcda' -delete
status=0
ctest --test-dir "$build" -j "$jobs" --timeout 1200 -LE consumer > "$build/ctest.log" 2>&1 || status=$?
tail -n 15 "$build/ctest.log"
mkdir -p "$build/coverage"
for part in geometry src; do
  gcovr --root "$here" --object-directory "$build" --filter "$here/$part/" \
    --exclude-unreachable-branches --exclude-throw-branches \
    --txt "$build/coverage/$part.txt" --print-summary \
    > "$build/coverage/$part-summary.txt"
  gcovr --root "$here" --object-directory "$build" --filter "$here/$part/" \
    --exclude-unreachable-branches --exclude-throw-branches --branches \
    --txt "$build/coverage/$part-branches.txt" > /dev/null
  echo "== $part/"; tail -n 3 "$build/coverage/$part-summary.txt"
done
gcovr --root "$here" --object-directory "$build" --filter "$here/geometry/" --filter "$here/src/" \
  --exclude-unreachable-branches --exclude-throw-branches --html-details "$build/coverage/index.html" > /dev/null
if ((hostile)); then
  hstatus=0
  AUVPLAN_HOSTILE_FP=1 ctest --test-dir "$build" -j "$jobs" --timeout 1200 -LE consumer \
    > "$build/hostile-fp.log" 2>&1 || hstatus=$?
  echo "== hostile FP run (AUVPLAN_HOSTILE_FP=1):"; tail -n 15 "$build/hostile-fp.log"
  ((hstatus == 0)) || status=$hstatus
fi
exit "$status"
