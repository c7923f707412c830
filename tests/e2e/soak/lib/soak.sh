# Shared by tests/e2e/soak/*.sh and tests/bench/soak_rss.sh (sourced): the
# exogenous-port helpers of tests/e2e/exog/lib/port.sh, plus a daemon started
# with a quiet log (a long run would log a line per action), its RSS, and
# waiting until the agent waits.
: "${SOURCE_DIR:=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../../.." && pwd)}"
source "$SOURCE_DIR/tests/e2e/exog/lib/port.sh"

SOAK_DOMAIN=$SOURCE_DIR/tests/bench/soak_domain.pl

# start_quiet DOMAIN [ARGS...]: start_daemon for a quiet log level (the
# port's number is not logged then): a free port is picked here. Another
# process may take it before the daemon binds it (tests run in parallel,
# and any client's connection may get it as its local port): then the
# daemon is started again on another port.
start_quiet() {
    command -v nc >/dev/null || fail "nc (netcat-openbsd) is not installed"
    [ -x "$INDIGOLOGD" ] || fail "no daemon at $INDIGOLOGD"
    local attempt
    for attempt in 1 2 3 4 5; do
        PORT=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
        "$INDIGOLOGD" "$@" --exog-port "$PORT" --trace "$WORK/trace.jsonl" \
            >"$WORK/daemon.out" 2>"$WORK/daemon.err" &
        DAEMON_PID=$!
        for _ in $(seq 1 200); do
            [[ "$(send 'status\n' 2>/dev/null || true)" == "ok status"* ]] && return 0
            kill -0 "$DAEMON_PID" 2>/dev/null || break
            sleep 0.1
        done
        if kill -0 "$DAEMON_PID" 2>/dev/null; then
            fail "the daemon's port does not answer"
        fi
        wait "$DAEMON_PID" 2>/dev/null || true
        DAEMON_PID=""
        grep -q "cannot listen on port $PORT.*Address already in use" "$WORK/daemon.err" \
            || fail "daemon exited before opening the port"
        echo "port $PORT was taken before the daemon bound it (attempt $attempt); another one" >&2
    done
    fail "no free port for the daemon in 5 attempts"
}

rss_kb() { awk '/^VmRSS:/ { print $2 }' "/proc/$DAEMON_PID/status"; }

# wait_for_wait N [SECONDS]: until the agent waits for an event with at
# least N actions in its history (status reply); fails after SECONDS
# (default 600).
wait_for_wait() {
    local reply deadline=$((SECONDS + ${2:-600}))
    while [ "$SECONDS" -lt "$deadline" ]; do
        kill -0 "$DAEMON_PID" 2>/dev/null || fail "daemon died before $1 actions"
        reply=$(send 'status\n' || true)
        if [[ "$reply" =~ history=([0-9]+).*waiting=true ]] && [ "${BASH_REMATCH[1]}" -ge "$1" ]; then
            return 0
        fi
        sleep 0.3
    done
    fail "no wait after $1 actions within ${2:-600} s"
}

# wait_for_exit: returns the daemon's exit status; fails after 60 s.
wait_for_exit() {
    for _ in $(seq 1 600); do
        kill -0 "$DAEMON_PID" 2>/dev/null || break
        sleep 0.1
    done
    kill -0 "$DAEMON_PID" 2>/dev/null && fail "daemon still running"
    local status=0
    wait "$DAEMON_PID" || status=$?
    DAEMON_PID=""
    return "$status"
}

# end_status: the status of the trace's end record (its last line).
end_status() { tail -n 1 "$WORK/trace.jsonl" | sed -n 's/.*"kind":"end".*"status":"\([a-z]*\)".*/\1/p'; }
