#!/usr/bin/env bash
# Runs every foothold test: installs what is missing, builds, runs the unit and integration
# tests, then runs them again built with AddressSanitizer + UndefinedBehaviorSanitizer, runs each
# libFuzzer target for 30 s (scripts/fuzz.sh) and the multi-threaded tests (*_threads_test.cpp)
# under ThreadSanitizer.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
jobs=$(nproc)

echo "== format (clang-format, .clang-format)"
(cd "$root" && git ls-files '*.cpp' '*.h' | xargs clang-format --dry-run -Werror)

echo "== build (Release)"
# ROS 1 is required here (ON, not AUTO): its tests must run, not vanish with a missing package.
"$root/scripts/build.sh" "$root/build" -DFOOTHOLD_BUILD_ROS=ON
echo "== tests (Release)"
ctest --test-dir "$root/build" --output-on-failure --parallel "$jobs"

echo "== build (AddressSanitizer + UndefinedBehaviorSanitizer)"
"$root/scripts/build.sh" "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DFOOTHOLD_SANITIZE=ON -DFOOTHOLD_BUILD_BENCHMARKS=OFF -DFOOTHOLD_BUILD_ROS=OFF
echo "== tests (AddressSanitizer + UndefinedBehaviorSanitizer)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build-asan" --output-on-failure --parallel "$jobs"

echo "== fuzz (libFuzzer + ASan + UBSan + LeakSanitizer, 30 s per target: scripts/fuzz.sh)"
"$root/scripts/fuzz.sh" 30

echo "== build (ThreadSanitizer: only the tests in *_threads_test.cpp)"
"$root/scripts/build.sh" "$root/build-tsan" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DFOOTHOLD_SANITIZE=thread -DFOOTHOLD_BUILD_BENCHMARKS=OFF -DFOOTHOLD_BUILD_CLI=OFF \
  -DFOOTHOLD_BUILD_VIEWER=OFF -DFOOTHOLD_BUILD_ROS=OFF
echo "== tests (ThreadSanitizer)"
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
  ctest --test-dir "$root/build-tsan" --output-on-failure --parallel "$jobs"
