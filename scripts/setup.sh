#!/usr/bin/env bash
# Installs every dependency of foothold from Debian 12 packages. Idempotent and quiet: it only
# calls apt-get when a package is missing. Run as root (or with sudo available).
set -euo pipefail

packages=(
  # build
  cmake ninja-build g++ clang clang-format pkg-config
  # library
  libeigen3-dev libnanoflann-dev nlohmann-json3-dev libpng-dev zlib1g-dev libyaml-cpp-dev
  # CLI
  libcli11-dev
  # tests and benchmarks (PCL, Ceres and NLopt are peers to compare against, not dependencies)
  libgtest-dev libgmock-dev libbenchmark-dev libpcl-dev libceres-dev libnlopt-cxx-dev
  libclang-rt-14-dev
  # Python module
  python3-dev python3-numpy python3-pytest pybind11-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi

sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
echo "setup: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
