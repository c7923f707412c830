#!/usr/bin/env bash
# Out of file descriptors, the exogenous port does not spin on accept: it
# logs the failure once (rate-limited), retries after a backoff, and serves
# again once descriptors are free. The daemon's real descriptor limit is
# lowered (prlimit on the running process) and real nc clients use it up.
source "$(dirname "$0")/lib/port.sh"
command -v prlimit >/dev/null || fail "prlimit (util-linux) is not installed"

start_daemon "$SOURCE_DIR/tests/e2e/exog/waiting_agent.pl" --exog-max-connections 1000
expect_serving
open_fds=$(ls "/proc/$DAEMON_PID/fd" | wc -l)
limit=$((open_fds + 6))
prlimit --pid "$DAEMON_PID" --nofile="$limit:" || fail "cannot lower the daemon's descriptor limit"

mkfifo "$WORK/hold"
exec 3<>"$WORK/hold"
HOLDERS=()
for i in $(seq 1 20); do
    timeout 40 nc -N 127.0.0.1 "$PORT" <"$WORK/hold" >"$WORK/held.$i" 2>&1 3>&- &
    HOLDERS+=($!)
done
for _ in $(seq 1 50); do
    grep -q 'accept failed' "$WORK/daemon.err" && break
    sleep 0.1
done
grep -q 'accept failed: Too many open files' "$WORK/daemon.err" || fail "the port never ran out of descriptors (limit $limit)"
sleep 3   # out of descriptors all along
failures=$(grep -c 'accept failed' "$WORK/daemon.err")
[ "$failures" -le 5 ] || fail "$failures 'accept failed' lines in 3 s: the accept loop spins"
kill -0 "$DAEMON_PID" 2>/dev/null || fail "daemon died out of descriptors"

# Free them: the held connections end, the waiting ones are served and end.
exec 3>&-
for pid in "${HOLDERS[@]}"; do wait "$pid" 2>/dev/null || true; done
prlimit --pid "$DAEMON_PID" --nofile="$((open_fds + 200)):" || true
for _ in $(seq 1 50); do
    [ "$(send 'ping\n')" = "ok ping" ] && break
    sleep 0.1
done
expect_serving
grep -q 'accepting again after' "$WORK/daemon.err" || fail "recovery not logged"
stop_daemon_with_halt
echo "PASS: accept backs off out of descriptors ($failures log line(s) in 3 s) and recovers"
