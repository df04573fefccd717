#!/usr/bin/env bash
# Checks a build directory's library objects for fused multiply-add instructions in auvplan's own
# functions: the rounding arguments of geometry/ and src/ assume every product and sum is rounded on
# its own, so with the strict floating-point flags (-ffp-contract=off) no FMA may appear in them
# even when the compiler may use FMA (-march=x86-64-v3, -march=native). Third-party template code
# instantiated in our objects (FCL's BVH building calls Eigen's explicit FMA packet operations,
# which no contraction flag governs) is listed but does not fail the check: none of our bounds is
# computed by it. Usage: tools/check-no-fma.sh BUILD_DIR
set -euo pipefail
build="${1:?usage: tools/check-no-fma.sh BUILD_DIR}"
found=0
checked=0
while IFS= read -r -d '' object; do
  checked=$((checked + 1))
  # Per function (demangled), the number of FMA instructions in it.
  report=$(objdump -d --no-show-raw-insn -C "$object" | awk '
    /^[0-9a-f]+ </ { name = $0; sub(/^[0-9a-f]+ </, "", name); sub(/>:$/, "", name); next }
    /[[:space:]]vfn?m(add|sub)[0-9a-z]*(sd|ss|pd|ps)([[:space:]]|$)/ { count[name]++ }
    END { for (n in count) print count[n] "\t" n }')
  [[ -z "$report" ]] && continue
  while IFS=$'\t' read -r count name; do
    if [[ "$name" == *auvplan::* ]]; then
      echo "check-no-fma: $count FMA instructions in $name ($object)"
      found=1
    else
      echo "check-no-fma: note: $count FMA instructions in third-party code $name ($(basename "$object"))"
    fi
  done <<< "$report"
done < <(find "$build/CMakeFiles/auvplan_core.dir" "$build/CMakeFiles/auvplan_geometry.dir" -name '*.o' -print0)
if ((checked == 0)); then
  echo "check-no-fma: no library objects under $build" >&2
  exit 2
fi
if ((found)); then exit 1; fi
echo "check-no-fma: no FMA instruction in auvplan's functions in $checked library objects"
