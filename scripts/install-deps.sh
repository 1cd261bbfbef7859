#!/usr/bin/env bash
# Installs the Debian packages brace needs, only those missing, without prompting.
# Used by `make run` / `make test` and by CI (.ci/run). Needs root (or sudo).
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libspectra-dev libopenblas-dev liblapack-dev liblapacke-dev
  libcli11-dev libyaml-cpp-dev nlohmann-json3-dev libfmt-dev libboost-math-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib python3-pytest python3-setuptools python3-pip pybind11-dev
  libopenmpi-dev openmpi-bin
  calculix-ccx
  libceres-dev
  libhwy-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} Debian packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q </dev/null
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" </dev/null
