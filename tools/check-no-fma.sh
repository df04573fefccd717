#!/usr/bin/env bash
# Checks a build directory's library objects for fused multiply-add instructions: the rounding
# arguments of geometry/ and src/ assume every product and sum is rounded on its own, so with the
# strict floating-point flags (-ffp-contract=off) no FMA may appear even when the compiler may use
# them (-march=x86-64-v3 or -march=native). Usage: tools/check-no-fma.sh BUILD_DIR
set -euo pipefail
build="${1:?usage: tools/check-no-fma.sh BUILD_DIR}"
found=0
checked=0
while IFS= read -r -d '' object; do
  checked=$((checked + 1))
  count=$(objdump -d --no-show-raw-insn "$object" | grep -cE '\svfn?m(add|sub)[0-9a-z]*(sd|ss|pd|ps)\b' || true)
  if ((count > 0)); then
    echo "check-no-fma: $count FMA instructions in $object"
    found=1
  fi
done < <(find "$build/CMakeFiles/auvplan_core.dir" "$build/CMakeFiles/auvplan_geometry.dir" -name '*.o' -print0)
if ((checked == 0)); then
  echo "check-no-fma: no library objects under $build" >&2
  exit 2
fi
if ((found)); then exit 1; fi
echo "check-no-fma: no FMA instruction in $checked library objects"
