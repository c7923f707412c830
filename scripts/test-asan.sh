#!/usr/bin/env bash
# The test suite again, under AddressSanitizer and UndefinedBehaviorSanitizer:
# a second build in build-asan/ (-DINDIGOLOGD_SANITIZE=ON). The plunit tests
# (plain swipl, nothing of ours compiled in), the fuzzer (its own ASan build)
# and the benchmarks are left out. Usage: scripts/test-asan.sh [ctest args...]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
jobs=$(nproc 2>/dev/null || echo 2)

# ASan and SWI-Prolog both want the alternate signal stack: ASan must leave
# it to Prolog (else the daemon aborts at exit). Leaks are reported, except
# the few SWI-Prolog keeps on purpose (tests/sanitizers/lsan.supp).
export ASAN_OPTIONS="use_sigaltstack=0:detect_leaks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
# Sanitized code is slower: the e2e tests' time limits on ending a run widen.
export LIFECYCLE_STOP_LIMIT_MS=${LIFECYCLE_STOP_LIMIT_MS:-3000}

if [ ! -f build-asan/CMakeCache.txt ]; then
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DINDIGOLOGD_SANITIZE=ON
fi
cmake --build build-asan -j"$jobs"
cd build-asan
# Also left out: the RSS soak (ASan's quarantine holds freed memory, so RSS
# says nothing there) and the test that lowers the process's descriptor
# limit (ASan's own runtime needs descriptors under it). Both run in the
# normal suite.
ctest --output-on-failure -j"$jobs" \
  -E '^(prolog\.|e2e\.em/fuzz_framing$|e2e\.soak/|em\.DevicePort\.AcceptBacksOffOutOfDescriptors$)' "$@"
