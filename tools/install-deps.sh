#!/usr/bin/env bash
# Installs every Debian 12 package auvplan needs to build, test, benchmark and plot.
# Idempotent: packages already present are skipped by apt-get; the package index is only
# refreshed when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  clang clang-14 libclang-rt-14-dev libfuzzer-14-dev llvm-14
  libcgal-dev libgmp-dev libmpfr-dev libmpfi-dev libboost-dev
  libfcl-dev libccd-dev libeigen3-dev
  libnetcdf-dev netcdf-bin
  nlohmann-json3-dev libcli11-dev libexpected-dev libvalijson-dev
  libproj-dev proj-data libgeographiclib-dev
  libgtest-dev libgmock-dev librapidcheck-dev libbenchmark-dev libpugixml-dev
  libpagmo-dev
  libopenmpi-dev openmpi-bin
  python3 python3-matplotlib python3-numpy libxml2-utils
  gcovr
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
