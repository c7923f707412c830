#!/usr/bin/env bash
# What --http-port costs the cycle (issue 14): the same run of N plain
# actions (tests/bench/soak_domain.pl) without the inspector, with it, and
# with it and a live stream reader attached, best of 3 each. Prints
# `inspector_off_us_per_action`, `inspector_on_us_per_action`,
# `inspector_streamed_us_per_action` and the overhead ratios.
set -euo pipefail
: "${SOURCE_DIR:=$(cd "$(dirname "$0")/../.." && pwd)}"
: "${INDIGOLOGD:=$SOURCE_DIR/build/indigologd}"
N=${INSPECTOR_BENCH_ACTIONS:-20000}
WORK=$(mktemp -d "${TMPDIR:-/tmp}/inspector-bench.XXXXXX")
READER=""
trap '[ -n "$READER" ] && kill "$READER" 2>/dev/null; rm -rf "$WORK"' EXIT

# run_once MODE: seconds for the run (off, on, streamed).
run_once() {
    local args=() start end
    [ "$1" != off ] && args=(--http-port 0)
    start=$EPOCHREALTIME
    if [ "$1" = streamed ]; then
        # A program that waits for `go` first, so that the reader is attached before the actions.
        "$INDIGOLOGD" "$SOURCE_DIR/tests/bench/soak_domain.pl" "${args[@]}" --log-level info \
            --program "[wait, while(count < $N, tick)]" 2>"$WORK/err" &
        local pid=$!
        local port=""
        for _ in $(seq 1 100); do
            port=$(sed -n 's|.*inspector listening on http://127.0.0.1:\([0-9]*\)/.*|\1|p' "$WORK/err")
            [ -n "$port" ] && break
            sleep 0.05
        done
        curl -sN "http://127.0.0.1:$port/api/stream" >/dev/null &
        READER=$!
        sleep 0.3
        start=$EPOCHREALTIME
        curl -s -d go "http://127.0.0.1:$port/api/exog" >/dev/null
        wait "$pid" || true
        end=$EPOCHREALTIME
        kill "$READER" 2>/dev/null || true
        READER=""
    else
        "$INDIGOLOGD" "$SOURCE_DIR/tests/bench/soak_domain.pl" "${args[@]}" --log-level warn \
            --program "while(count < $N, tick)" 2>/dev/null
        end=$EPOCHREALTIME
    fi
    python3 -c "print($end - $start)"
}

best() {  # MODE: the fastest of 3, in microseconds per action
    local b=""
    for _ in 1 2 3; do
        local t
        t=$(run_once "$1")
        if [ -z "$b" ] || python3 -c "import sys; sys.exit(0 if $t < $b else 1)"; then b=$t; fi
    done
    python3 -c "print(f'{$b * 1e6 / $N:.2f}')"
}

off=$(best off)
on=$(best on)
streamed=$(best streamed)
echo "inspector_off_us_per_action: $off us"
echo "inspector_on_us_per_action: $on us"
echo "inspector_streamed_us_per_action: $streamed us"
python3 -c "print(f'inspector_on_ratio: {$on / $off:.3f} ratio'); print(f'inspector_streamed_ratio: {$streamed / $off:.3f} ratio')"
