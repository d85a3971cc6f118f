#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang, ASan + UBSan, LeakSanitizer on) in build-fuzz and runs
# each for SECONDS (default 30) on its corpus: the committed seeds of fuzz/corpus/<target>, the
# seeds derived from the real clouds (when ../shared/data/real or $FOOTHOLD_REAL_DATA exists) and
# what earlier runs found (build-fuzz/corpus/<target>). Two targets at a time
# ($FOOTHOLD_FUZZ_JOBS). Fails if any target finds a crash, leak, timeout or out-of-memory; the
# input is saved as build-fuzz/artifacts/<target>-crash-... and the log is printed.
#   scripts/fuzz.sh [SECONDS] [TARGET...]      e.g. scripts/fuzz.sh 600 pcd ply
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-30}
shift || true
build="$root/build-fuzz"
jobs=${FOOTHOLD_FUZZ_JOBS:-2}
targets=("$@")
if ((${#targets[@]} == 0)); then
  for f in "$root"/fuzz/*_fuzzer.cpp; do
    f=$(basename "$f")
    targets+=("${f%_fuzzer.cpp}")
  done
fi

if [[ ! -f "$build/build.ninja" ]]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DFOOTHOLD_FUZZ=ON -DFOOTHOLD_BUILD_TESTS=OFF -DFOOTHOLD_BUILD_BENCHMARKS=OFF \
    -DFOOTHOLD_BUILD_CLI=OFF -DFOOTHOLD_BUILD_VIEWER=OFF -DFOOTHOLD_BUILD_ROS=OFF >/dev/null
fi
cmake --build "$build" --parallel "$(nproc)" --target make_seeds \
  $(for t in "${targets[@]}"; do echo "${t}_fuzzer"; done)

# Seeds derived from the real clouds (never committed: they are pieces of other people's files).
real=${FOOTHOLD_REAL_DATA:-"$root/../shared/data/real"}
derived="$build/seeds-real"
if [[ -d "$real" && ! -d "$derived" ]]; then
  mapfile -t clouds < <(find "$real" -maxdepth 1 -type f \( -name '*.pcd' -o -name '*.ply' \
    -o -name '*.png' \) | sort)
  if ((${#clouds[@]} > 0)); then "$build/fuzz/make_seeds" real "$derived.tmp" "${clouds[@]}"; fi
  mv "$derived.tmp" "$derived" 2>/dev/null || mkdir -p "$derived"
fi

mkdir -p "$build/logs" "$build/artifacts"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

run() {  # run TARGET: fuzz it for $seconds, log to build-fuzz/logs/TARGET.log
  local t=$1
  local corpus=("$build/corpus/$t" "$root/fuzz/corpus/$t")
  [[ -d "$derived/$t" ]] && corpus+=("$derived/$t")
  mkdir -p "$build/corpus/$t"
  "$build/fuzz/${t}_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$t-" "${corpus[@]}" \
    >"$build/logs/$t.log" 2>&1
}

declare -A pid_target=()
failed=()
finish() {  # wait for one target and report it
  local pid
  local status=0
  wait -n -p pid "${!pid_target[@]}" || status=$?
  local t=${pid_target[$pid]}
  unset "pid_target[$pid]"
  local execs
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$build/logs/$t.log" | grep -o '[0-9]*$' ||
    echo "?")
  if ((status == 0)); then
    echo "fuzz: $t ok: $execs runs in ${seconds} s"
  else
    echo "fuzz: $t FAILED (exit $status); log build-fuzz/logs/$t.log:" >&2
    tail -n 60 "$build/logs/$t.log" >&2
    failed+=("$t")
  fi
}
for t in "${targets[@]}"; do
  [[ -x "$build/fuzz/${t}_fuzzer" ]] || { echo "fuzz: no target ${t}_fuzzer" >&2; exit 2; }
  while ((${#pid_target[@]} >= jobs)); do finish; done
  run "$t" &
  pid_target[$!]=$t
done
while ((${#pid_target[@]} > 0)); do finish; done
if ((${#failed[@]} > 0)); then
  echo "fuzz: crashes in ${failed[*]} (inputs in build-fuzz/artifacts/)" >&2
  exit 1
fi
