#!/bin/bash
# Interleaved before/after runs of a Google Benchmark program, for a machine whose speed drifts
# between minutes: every benchmark matching FILTER runs ROUNDS times per binary, alternating the
# binaries, and the minimum and every round's CPU time are printed (docs/performance.md#interleaved-runs).
#
#   tools/bench_ab.sh ROUNDS FILTER BINARY...
#   tools/bench_ab.sh 5 'RigorousEvaluation/(5|0)/1$' /tmp/bench_before build/bench/bench_evaluator_bench
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 ROUNDS FILTER BINARY..." >&2
  exit 2
fi
rounds=$1
filter=$2
shift 2
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for _ in $(seq "$rounds"); do
  for binary in "$@"; do
    "$binary" --benchmark_filter="$filter" --benchmark_min_time=0.3 --benchmark_out="$out" \
      --benchmark_out_format=csv >/dev/null 2>&1
    # CSV columns: name, iterations, real_time, cpu_time, ...
    grep '^"BM' "$out" | awk -F, -v b="$binary" '{gsub(/"/, "", $1); print b, $1, $4}'
  done
done | awk '{ key = $1 " " $2; n[key]++; if (!(key in low) || $3 < low[key]) low[key] = $3;
              rounds[key] = rounds[key] " " sprintf("%.2f", $3) }
            END { for (key in n) printf "%s min %.2f rounds%s\n", key, low[key], rounds[key] }' | sort -k2,2 -k1,1
