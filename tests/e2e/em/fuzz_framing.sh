#!/usr/bin/env bash
# Fuzzes the device framing with libFuzzer (clang) for a bounded time:
# builds tests/e2e/em/fuzz/fuzz_framing.cpp with the framing sources under
# ASan+UBSan (rebuilt only when a source is newer) and runs it from the seed
# corpus. Skipped (exit 0 with a note) when clang++ is not installed.
set -euo pipefail
SOURCE_DIR=${SOURCE_DIR:-$(pwd)}
BUILD_DIR=${BUILD_DIR:-$SOURCE_DIR/build}
SECONDS_TO_FUZZ=${FUZZ_SECONDS:-10}
CLANG=$(command -v clang++ || true)
if [ -z "$CLANG" ]; then
  echo "fuzz_framing: clang++ not found, skipped"
  exit 0
fi
wire=$SOURCE_DIR/daemon/wire
sources=("$wire/term_text.cpp" "$wire/framing.cpp" "$wire/json_text.cpp" "$wire/frame_decoder.cpp" "$SOURCE_DIR/tests/e2e/em/fuzz/fuzz_framing.cpp")
out=$BUILD_DIR/fuzz/fuzz_framing
mkdir -p "$BUILD_DIR/fuzz/corpus"
rebuild=0
[ -x "$out" ] || rebuild=1
for f in "${sources[@]}" "$wire"/term_text.hpp "$wire"/framing.hpp "$wire"/frame_decoder.hpp "$wire"/json_text.hpp; do
  [ "$f" -nt "$out" ] && rebuild=1
done
if [ $rebuild = 1 ]; then
  "$CLANG" -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -I"$SOURCE_DIR/daemon" "${sources[@]}" -o "$out"
fi
# Findings land in the build tree, never in the source tree.
cd "$BUILD_DIR/fuzz"
"$out" -max_total_time="$SECONDS_TO_FUZZ" -max_len=2048 -timeout=5 -rss_limit_mb=1024 \
  -print_final_stats=1 "$BUILD_DIR/fuzz/corpus" "$SOURCE_DIR/tests/e2e/em/fuzz/corpus" 2>&1 | tail -40
exit "${PIPESTATUS[0]}"
