#!/usr/bin/env bash
# The README's main command: installs the Debian packages, builds auvplan, and plans the embedded
# default scenario (the paper's Map 1) with IMOSBOA, writing result files and figures to out/.
# Extra arguments replace the defaults and go to `auvplan plan`, e.g.
#   tools/run.sh data/scenarios/paria.json --out out-paria --plots
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build"
bash "$here/tools/install-deps.sh"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)" --target auvplan
"$build/auvplan" selftest --quiet
if (($# == 0)); then
  set -- --out "$here/out" --plots
fi
"$build/auvplan" plan "$@"
