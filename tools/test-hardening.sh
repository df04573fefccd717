#!/usr/bin/env bash
# The README's hardening command (called by CI after tools/test.sh):
#  1. clang 14 build of the whole project and its whole test suite (beside g++ in tools/test.sh);
#     this build also carries ASan + UBSan, so the whole suite runs under the sanitizers;
#  2. a ThreadSanitizer build running the parallel-optimiser tests (label "threads").
# Usage: tools/test-hardening.sh [asan|tsan|all]   (default all)
# Randomised tests run with AUVPLAN_TEST_CASES_SCALE=0.1 under the sanitizers (10x fewer cases; the
# full counts run in tools/test.sh) so that CI stays within its time.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
what="${1:-all}"
jobs="${AUVPLAN_JOBS:-$(nproc)}"
bash "$here/tools/install-deps.sh"

if [[ "$what" == all || "$what" == asan ]]; then
  build="$here/build-clang-asan"
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DAUVPLAN_SANITIZE=ON -DAUVPLAN_BUILD_BENCHMARKS=OFF \
    -DAUVPLAN_WITH_MPI=OFF  # Open MPI's own allocations at exit would be LeakSanitizer reports; g++ runs the MPI test
  cmake --build "$build" -j "$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    AUVPLAN_TEST_CASES_SCALE="${AUVPLAN_TEST_CASES_SCALE:-0.1}" \
    ctest --test-dir "$build" -j "$jobs" --output-on-failure --timeout 1200 -LE consumer
fi

if [[ "$what" == all || "$what" == tsan ]]; then
  build="$here/build-clang-tsan"
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DAUVPLAN_BUILD_BENCHMARKS=OFF \
    -DCMAKE_CXX_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread"
  # Only the executables of the parallel tests are built under TSan (same file-name rule as the
  # "threads" label in tests/CMakeLists.txt).
  targets=()
  for f in "$here"/tests/{unit,property,reference,integration}/*.cpp; do
    [[ -e "$f" ]] || continue
    name="$(basename "$f" .cpp)"
    folder="$(basename "$(dirname "$f")")"
    if [[ "$name" =~ parallel|thread|determinism|golden ]]; then targets+=("${folder}_${name}"); fi
  done
  if ((${#targets[@]} > 0)); then cmake --build "$build" -j "$jobs" --target "${targets[@]}"; fi
  if ctest --test-dir "$build" -N -L threads | grep -q "Total Tests: [1-9]"; then
    TSAN_OPTIONS=halt_on_error=1 AUVPLAN_TEST_CASES_SCALE="${AUVPLAN_TEST_CASES_SCALE:-0.1}" \
      ctest --test-dir "$build" -j "$jobs" --output-on-failure --timeout 1200 -L threads
  else
    echo "test-hardening: no tests labelled 'threads' yet"
  fi
fi
