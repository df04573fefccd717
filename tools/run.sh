#!/usr/bin/env bash
# The README's main command: installs the Debian packages, builds auvplan and runs its default job
# on the embedded default. Extra arguments are passed to the auvplan tool.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build"
bash "$here/tools/install-deps.sh"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)" --target auvplan
exec "$build/auvplan" "$@"
