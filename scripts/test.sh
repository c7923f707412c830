#!/usr/bin/env bash
# Runs every test suite: GoogleTest units, plunit, end-to-end (ctest).
# Builds first if needed. Usage: scripts/test.sh [--asan] [ctest args...]
# --asan: the same suite built in build-asan/ under AddressSanitizer and
# UndefinedBehaviorSanitizer instead (scripts/test-asan.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--asan" ]; then
  shift
  exec scripts/test-asan.sh "$@"
fi
jobs=$(nproc 2>/dev/null || echo 2)
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
cmake --build build -j"$jobs"
cd build
ctest --output-on-failure -j"$jobs" "$@"
