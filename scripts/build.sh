#!/usr/bin/env bash
# Configures and builds foothold into a build folder: scripts/build.sh [BUILD_DIR] [cmake args...]
# A new folder is configured as a Ninja Release build. Given cmake args, the folder is configured
# again with them every time (cheap, and idempotent), so that a new flag on an old folder takes
# effect; without args an existing folder keeps its configuration.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-"$root/build"}
shift || true
if [[ ! -f "$dir/build.ninja" ]]; then
  cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
elif (($# > 0)); then
  cmake -S "$root" -B "$dir" "$@" >/dev/null
fi
cmake --build "$dir" --parallel "$(nproc)"
