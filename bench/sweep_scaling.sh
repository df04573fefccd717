#!/usr/bin/env bash
# Scaling of `auvplan sweep` over MPI ranks (docs/performance.md section 6, docs/sweep.md).
# Runs one sweep with 1, 2, ... ranks into fresh folders, checks that every run wrote the same
# result set, and prints the wall times and the speed-up against 1 rank measured in the same run.
#
#   bash bench/sweep_scaling.sh [BUILD_DIR] [SWEEP_FILE] [MAX_RANKS]
#   defaults: build, data/sweeps/table7-replan-small.json, 2
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
sweep="${2:-$here/data/sweeps/table7-replan-small.json}"
max_ranks="${3:-2}"
cli="$build/auvplan"
[[ -x "$cli" ]] || { echo "sweep_scaling: $cli not built" >&2; exit 2; }
command -v mpirun > /dev/null || { echo "sweep_scaling: mpirun not found (apt-get install openmpi-bin)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
base=""
for ((np = 1; np <= max_ranks; ++np)); do
  start=$(date +%s.%N)
  mpirun --allow-run-as-root --oversubscribe -np "$np" "$cli" sweep "$sweep" --out "$work/np$np" --quiet > /dev/null
  end=$(date +%s.%N)
  wall=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }')
  [[ -z "$base" ]] && base="$wall"
  if ! cmp -s "$work/np1/sweep_result.json" "$work/np$np/sweep_result.json"; then
    echo "sweep_scaling: $np ranks wrote a different result set than 1 rank" >&2
    exit 1
  fi
  awk -v n="$np" -v w="$wall" -v b="$base" 'BEGIN { printf "ranks=%d wall_s=%.2f speedup=%.2f\n", n, w, b / w }'
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "result sets identical for 1..$max_ranks ranks"
