#!/usr/bin/env bash
# The README's hardening command (called by CI after tools/test.sh):
#  1. clang 14 build of the whole project and its whole test suite (beside g++ in tools/test.sh);
#     this build also carries ASan + UBSan, so the whole suite runs under the sanitizers;
#  2. a ThreadSanitizer build running the parallel-optimiser tests (label "threads");
#  3. "hostile-fp": the whole suite (g++ Release) with FTZ + DAZ on and rounding upward in every test
#     process (fuzz/hostile_fp_environment.cpp linked into every executable, AUVPLAN_HOSTILE_FP=1;
#     docs/testing.md). Its build directory is the second argument (CI passes build-ci: the objects
#     are reused and only the executables are relinked), default build-hostile-fp.
#  4. "march-v3": the library and the property tests built for x86-64-v3 (AVX2 and FMA available
#     to the compiler, as with -march=native on a current machine): no FMA instruction may appear in
#     auvplan's functions (every library translation unit carries -ffp-contract=off) and the enclosure and
#     property tests must pass there. Skipped with a message on a processor without AVX2 and FMA.
# Usage: tools/test-hardening.sh [asan|tsan|hostile-fp|march-v3|all] [hostile-fp build dir]   (default all)
# Randomised tests run with AUVPLAN_TEST_CASES_SCALE=0.1 under the sanitizers (10x fewer cases; the
# full counts run in tools/test.sh) so that CI stays within its time.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
what="${1:-all}"
jobs="${AUVPLAN_JOBS:-$(nproc)}"
# ccache (when installed) makes a re-run on the same tree cheap; it changes nothing else.
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
bash "$here/tools/install-deps.sh"

if [[ "$what" == all || "$what" == asan ]]; then
  build="$here/build-clang-asan"
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DAUVPLAN_SANITIZE=ON -DAUVPLAN_BUILD_BENCHMARKS=OFF \
    "${launcher[@]}" -DAUVPLAN_WITH_MPI=OFF  # Open MPI's own allocations at exit would be LeakSanitizer reports; g++ runs the MPI test
  cmake --build "$build" -j "$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    AUVPLAN_TEST_CASES_SCALE="${AUVPLAN_TEST_CASES_SCALE:-0.1}" \
    ctest --test-dir "$build" -j "$jobs" --output-on-failure --timeout 1200 -LE consumer
fi

if [[ "$what" == all || "$what" == tsan ]]; then
  build="$here/build-clang-tsan"
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DAUVPLAN_BUILD_BENCHMARKS=OFF \
    -DCMAKE_CXX_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" "${launcher[@]}"
  # Only the executables of the parallel tests are built under TSan (same file-name rule as the
  # "threads" label in tests/CMakeLists.txt).
  targets=()
  for f in "$here"/tests/{unit,property,reference,integration}/*.cpp; do
    [[ -e "$f" ]] || continue
    name="$(basename "$f" .cpp)"
    folder="$(basename "$(dirname "$f")")"
    if [[ "$name" =~ parallel|thread|determinism|golden|monte_carlo ]]; then targets+=("${folder}_${name}"); fi
  done
  if ((${#targets[@]} > 0)); then cmake --build "$build" -j "$jobs" --target "${targets[@]}"; fi
  # (ctest's listing is captured first: `grep -q` closing the pipe early fails it under pipefail.)
  listing="$(ctest --test-dir "$build" -N -L threads)"
  if grep -q "Total Tests: [1-9]" <<< "$listing"; then
    TSAN_OPTIONS=halt_on_error=1 AUVPLAN_TEST_CASES_SCALE="${AUVPLAN_TEST_CASES_SCALE:-0.1}" \
      ctest --test-dir "$build" -j "$jobs" --output-on-failure --timeout 1200 -L threads
  else
    echo "test-hardening: no tests labelled 'threads' yet"
  fi
fi

if [[ "$what" == all || "$what" == hostile-fp ]]; then
  build="${2:-$here/build-hostile-fp}"
  mkdir -p "$build"
  # The hook object goes onto the link line of every C++ executable (CMake's standard-library slot,
  # so no CMake file knows about it; the C compiler checks stay without it: it needs libm and the
  # build has no C executable); it does nothing unless AUVPLAN_HOSTILE_FP=1.
  # (No compiler launcher here: adding one to an existing build directory would change every
  # compile command and rebuild everything; the hook's path is absolute, links run in the build dir.)
  hook="$(cd "$build" && pwd)/hostile_fp_environment.o"
  g++ -std=c++20 -O2 -c "$here/fuzz/hostile_fp_environment.cpp" -o "$hook"
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_STANDARD_LIBRARIES="$hook"
  cmake --build "$build" -j "$jobs"
  # The consumer test builds a separate project without the hook: left out.
  AUVPLAN_HOSTILE_FP=1 ctest --test-dir "$build" -j "$jobs" --output-on-failure --timeout 900 -LE consumer
fi

if [[ "$what" == all || "$what" == march-v3 ]]; then
  if ! grep -qw avx2 /proc/cpuinfo || ! grep -qw fma /proc/cpuinfo; then
    echo "test-hardening: march-v3 skipped: this processor has no AVX2/FMA to run x86-64-v3 code"
  else
    build="$here/build-march-v3"
    cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="-march=x86-64-v3" \
      -DAUVPLAN_BUILD_BENCHMARKS=OFF "${launcher[@]}"
    targets=(auvplan_core)
    for f in "$here"/tests/property/*.cpp "$here"/tests/unit/evaluator_test.cpp; do
      targets+=("$(basename "$(dirname "$f")")_$(basename "$f" .cpp)")
    done
    cmake --build "$build" -j "$jobs" --target "${targets[@]}"
    bash "$here/tools/check-no-fma.sh" "$build"
    AUVPLAN_TEST_CASES_SCALE="${AUVPLAN_TEST_CASES_SCALE:-0.1}" \
      ctest --test-dir "$build" -j "$jobs" --output-on-failure --timeout 1200 -L property
    ctest --test-dir "$build" -j "$jobs" --output-on-failure --timeout 1200 -R '^Evaluator\.'
  fi
fi
