#!/usr/bin/env bash
# Runs one libFuzzer target for a fixed time (docs/fuzzing.md "Running"):
#   fuzz/run.sh BUILD_DIR NAME SECONDS [EXTRA_SEED_DIR...]
# The working corpus (new inputs) and the artifacts (crash-*, timeout-*, oom-*) go to
# ${AUVPLAN_FUZZ_WORK:-/tmp/auvplan-fuzz}/NAME/; the committed seeds in fuzz/corpus/NAME/ are read
# but not written. The log ends with libFuzzer's final stats (execs, exec/s, cov/ft in the last
# "#N DONE" / "pulse" line).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$1"; name="$2"; seconds="$3"; shift 3
work="${AUVPLAN_FUZZ_WORK:-/tmp/auvplan-fuzz}/$name"
mkdir -p "$work/corpus" "$work/artifacts"
ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1}" \
UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
nice -n 10 "$build/fuzz/fuzz_$name" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$work/artifacts/" \
  "$work/corpus" "$here/fuzz/corpus/$name" "$@" 2>&1 | tee "$work/fuzz.log" | grep -E "INITED|DONE|pulse|ERROR|SUMMARY|crash|stat::" || true
