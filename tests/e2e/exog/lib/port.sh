# Shared by the tests/e2e/exog/*.sh scripts (sourced, not a test itself):
# start indigologd with the exogenous port on a free port, talk to it with
# the real nc, stop it, and fail loudly.
set -euo pipefail

: "${SOURCE_DIR:=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../../.." && pwd)}"
: "${INDIGOLOGD:=$SOURCE_DIR/build/indigologd}"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/e2e-exog.XXXXXX")
DAEMON_PID=""
PORT=""

cleanup() {
    if [ -n "$DAEMON_PID" ] && kill -0 "$DAEMON_PID" 2>/dev/null; then
        kill "$DAEMON_PID" 2>/dev/null || true
        wait "$DAEMON_PID" 2>/dev/null || true
    fi
    rm -rf "$WORK"
}
trap cleanup EXIT

fail() {
    echo "FAIL: $*" >&2
    if [ -f "$WORK/daemon.err" ]; then
        echo "--- daemon stderr (last 30 lines) ---" >&2
        tail -n 30 "$WORK/daemon.err" >&2
    fi
    exit 1
}

# start_daemon DOMAIN [ARGS...]: runs it with --exog-port 0 and a trace in
# $WORK/trace.jsonl; sets PORT from its log line.
start_daemon() {
    command -v nc >/dev/null || fail "nc (netcat-openbsd) is not installed"
    [ -x "$INDIGOLOGD" ] || fail "no daemon at $INDIGOLOGD"
    "$INDIGOLOGD" "$@" --exog-port 0 --trace "$WORK/trace.jsonl" \
        >"$WORK/daemon.out" 2>"$WORK/daemon.err" &
    DAEMON_PID=$!
    for _ in $(seq 1 100); do
        PORT=$(grep -o 'exogenous port listening on 127.0.0.1:[0-9]*' "$WORK/daemon.err" 2>/dev/null \
               | sed 's/.*://' || true)
        [ -n "$PORT" ] && return 0
        kill -0 "$DAEMON_PID" 2>/dev/null || fail "daemon exited before opening the port"
        sleep 0.1
    done
    fail "daemon did not log its exogenous port"
}

# send TEXT: one connection, TEXT as input (printf format), replies on stdout.
# nc -N half-closes after the input; the server answers and closes.
send() {
    printf "$1" | timeout 20 nc -N 127.0.0.1 "$PORT"
}

# send_file FILE: the file as input of one connection, replies on stdout.
send_file() {
    timeout 60 nc -N 127.0.0.1 "$PORT" <"$1"
}

expect_eq() {  # expect_eq WHAT EXPECTED ACTUAL
    [ "$2" = "$3" ] || fail "$1: expected [$2], got [$3]"
}

expect_serving() {
    local reply
    reply=$(send 'ping\n')
    expect_eq "daemon still serving" "ok ping" "$reply"
    kill -0 "$DAEMON_PID" 2>/dev/null || fail "daemon died"
}

# stop_daemon_with_halt: ends the run through the port and waits for it.
stop_daemon_with_halt() {
    local reply
    reply=$(send 'halt.\n')
    expect_eq "halt reply" "ok halt" "$reply"
    for _ in $(seq 1 100); do
        kill -0 "$DAEMON_PID" 2>/dev/null || break
        sleep 0.1
    done
    kill -0 "$DAEMON_PID" 2>/dev/null && fail "daemon still running after halt"
    wait "$DAEMON_PID" || fail "daemon exited with status $? after halt"
    DAEMON_PID=""
}

# exog_terms: the terms of the exogenous events in the trace, in order.
exog_terms() {
    python3 -c '
import json, sys
for line in open(sys.argv[1]):
    record = json.loads(line)
    if record["kind"] == "exog":
        print(record["term"])
' "$WORK/trace.jsonl"
}
