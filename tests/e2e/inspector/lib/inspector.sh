# Shared by tests/e2e/inspector/*.sh (sourced, not a test itself): start
# indigologd with --http-port 0 (and the exogenous port, to compare), talk
# HTTP with python3's standard library, stop it, fail loudly.
set -euo pipefail

: "${SOURCE_DIR:=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../../.." && pwd)}"
: "${BUILD_DIR:=$SOURCE_DIR/build}"
: "${INDIGOLOGD:=$BUILD_DIR/indigologd}"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/e2e-inspector.XXXXXX")
DAEMON_PID=""
HTTP_PORT=""
EXOG_PORT=""
AGENT=$SOURCE_DIR/tests/e2e/inspector/reactive_agent.pl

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

expect_eq() {  # expect_eq WHAT EXPECTED ACTUAL
    [ "$2" = "$3" ] || fail "$1: expected [$2], got [$3]"
}

# start_daemon DOMAIN [ARGS...]: --http-port 0 --exog-port 0, trace in
# $WORK/trace.jsonl; sets HTTP_PORT and EXOG_PORT from the log.
start_daemon() {
    [ -x "$INDIGOLOGD" ] || fail "no daemon at $INDIGOLOGD"
    "$INDIGOLOGD" "$@" --http-port 0 --exog-port 0 --trace "$WORK/trace.jsonl" \
        >"$WORK/daemon.out" 2>"$WORK/daemon.err" &
    DAEMON_PID=$!
    for _ in $(seq 1 100); do
        HTTP_PORT=$(sed -n 's|.*inspector listening on http://127.0.0.1:\([0-9]*\)/.*|\1|p' "$WORK/daemon.err" 2>/dev/null || true)
        EXOG_PORT=$(grep -o 'exogenous port listening on 127.0.0.1:[0-9]*' "$WORK/daemon.err" 2>/dev/null \
                    | sed 's/.*://' || true)
        [ -n "$HTTP_PORT" ] && [ -n "$EXOG_PORT" ] && return 0
        kill -0 "$DAEMON_PID" 2>/dev/null || fail "daemon exited before opening its ports"
        sleep 0.1
    done
    fail "daemon did not log its inspector port"
}

# http METHOD PATH [BODY]: prints the status on the first line, then the body.
http() {
    python3 - "$HTTP_PORT" "$@" <<'PY'
import sys, urllib.request, urllib.error
port, method, path = sys.argv[1], sys.argv[2], sys.argv[3]
body = sys.argv[4].encode() if len(sys.argv) > 4 else None
request = urllib.request.Request(f"http://127.0.0.1:{port}{path}", data=body, method=method)
try:
    with urllib.request.urlopen(request, timeout=20) as reply:
        status, text = reply.status, reply.read().decode()
except urllib.error.HTTPError as error:
    status, text = error.code, error.read().decode()
print(status)
sys.stdout.write(text)
PY
}

# json_get PATH EXPR: GET PATH, print EXPR of its JSON (python, `d` the body).
json_get() {
    python3 - "$HTTP_PORT" "$1" "$2" <<'PY'
import json, sys, urllib.request
port, path, expr = sys.argv[1], sys.argv[2], sys.argv[3]
with urllib.request.urlopen(f"http://127.0.0.1:{port}{path}", timeout=20) as reply:
    d = json.load(reply)
value = eval(expr, {"d": d, "json": json})
print(value if isinstance(value, str) else json.dumps(value))
PY
}

# until_json PATH EXPR EXPECTED: until EXPR of PATH's JSON prints EXPECTED (10 s at most).
until_json() {
    local got=""
    for _ in $(seq 1 100); do
        got=$(json_get "$1" "$2" 2>/dev/null || true)
        [ "$got" = "$3" ] && return 0
        sleep 0.1
    done
    fail "$1: $2 never became [$3] (last: [$got])"
}

# send_port TEXT: one nc connection to the exogenous port.
send_port() {
    printf "$1" | timeout 20 nc -N 127.0.0.1 "$EXOG_PORT"
}

# wait_exit EXPECTED_STATUS WHAT: the daemon ends within 10 s with that status.
wait_exit() {
    local status=0
    for _ in $(seq 1 200); do
        kill -0 "$DAEMON_PID" 2>/dev/null || break
        sleep 0.05
    done
    kill -0 "$DAEMON_PID" 2>/dev/null && fail "$2: the daemon is still running 10 s later"
    wait "$DAEMON_PID" || status=$?
    DAEMON_PID=""
    expect_eq "$2: exit status" "$1" "$status"
}
