#!/usr/bin/env bash
# Installs foothold's dependencies from Debian 12 packages, and three.js (for the HTML viewer)
# from npm into build/npm: scripts/setup.sh [--all | --demo]
#   --all (the default)  everything: what the library and CLI need, plus the tests, benchmarks,
#                        fuzzers, sanitizers, the Python module and the viewer's browser test
#                        (scripts/test.sh);
#   --demo               only what the library and CLI need, and python3 for the demo's summary
#                        (scripts/demo.sh).
# Idempotent and quiet: it only calls apt-get or npm when something is missing. Run as root (or
# with sudo available).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mode=${1:---all}

packages=(
  # build
  cmake ninja-build g++ pkg-config
  # library
  libeigen3-dev libnanoflann-dev nlohmann-json3-dev libpng-dev zlib1g-dev libyaml-cpp-dev
  # CLI
  libcli11-dev
)
case "$mode" in
  --demo)
    packages+=(
      # the demo's summary of the map it wrote
      python3
    )
    ;;
  --all)
    packages+=(
      # formatting, fuzzing (libFuzzer) and the sanitizer builds
      clang clang-format libclang-rt-14-dev
      # tests and benchmarks (PCL, Ceres and NLopt are peers to compare against, not
      # dependencies)
      libgtest-dev libgmock-dev libbenchmark-dev libpcl-dev libceres-dev libnlopt-cxx-dev
      # Python module, and its Dask path's test (a local cluster: foothold.dask)
      python3-dev python3-numpy python3-pytest pybind11-dev python3-dask python3-distributed
      # HTML viewer: its end-to-end test screenshots pages with headless Chromium
      chromium
      # ROS 1 (Debian's own packages): bags in the CLI (src/ros/) and their tests, which write
      # bags with rosbag; pluginlib-dev for rosbag's headers, which Debian's package omits
      librosbag-storage-dev pluginlib-dev libtf2-dev libtf2-msgs-dev libsensor-msgs-dev
      libstd-msgs-dev libgeometry-msgs-dev
      # foothold_node (apps/foothold_node/), and its end-to-end test: a master, roslaunch,
      # rosbag play and a rospy listener (rospy needs netifaces, which its package omits)
      libroscpp-dev libtf2-ros-dev libvisualization-msgs-dev python3-rosmaster python3-roslaunch
      python3-rosbag python3-rospy python3-netifaces python3-visualization-msgs python3-tf2-msgs
    )
    ;;
  *)
    echo "usage: scripts/setup.sh [--all | --demo]" >&2
    exit 2
    ;;
esac
# npm installs three.js for the viewer (below); a Node.js from elsewhere may already bring it.
command -v npm >/dev/null || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} > 0)); then
  sudo=""
  if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# three.js for the HTML viewer, inlined into the library at build time (CMakeLists.txt).
three="$root/build/npm/node_modules/three"
if ! grep -q '"version": "0.147.0"' "$three/package.json" 2>/dev/null; then
  echo "setup: installing three@0.147.0 into $root/build/npm" >&2
  npm install --prefix "$root/build/npm" --no-save --no-package-lock --no-audit --no-fund \
    --loglevel=error three@0.147.0 >/dev/null
fi
