#!/usr/bin/env bash
# The README's test command: installs the Debian packages, configures, builds everything and runs
# the whole CTest suite. Usage: tools/test.sh [build-dir]   (default: build)
# Environment: AUVPLAN_JOBS (parallel jobs, default: number of cores), AUVPLAN_TEST_SEED (seed of
# the randomised tests), CMAKE_ARGS (extra configure arguments, e.g. -DCMAKE_CXX_COMPILER=clang++).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
jobs="${AUVPLAN_JOBS:-$(nproc)}"

bash "$here/tools/install-deps.sh"
# shellcheck disable=SC2086
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-}
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" -j "$jobs" --output-on-failure --timeout 900
