#!/usr/bin/env bash
# Lines that will not enter the history never interrupt a step (issue 10):
# empty lines, refused lines and control lines that change nothing (status,
# resume while running), sent at 20 a second during a plain six-step
# program, leave no `interrupt` record in the trace; the six actions are all
# done and the run ends final. Before, every such line aborted the step
# being computed, and a steady trickle kept the agent from ever acting.
source "$(dirname "$0")/lib/port.sh"

start_daemon "$SOURCE_DIR/tests/e2e/exog/slow_agent.pl"
# 20 lines a second until the daemon closes the port (60 s at most).
timeout 60 python3 - "$PORT" >"$WORK/replies" 2>"$WORK/client.err" <<'PY' &
import socket, sys, time
lines = [b"", b"fly(me)", b"   ", b"on(", b"status", b"X", b"resume", b"a. b."]
s = socket.create_connection(("127.0.0.1", int(sys.argv[1])))
s.settimeout(0.05)
s.sendall(b"ping\n")  # the program starts thinking once ping is in
replies, i = b"", 0
try:
    while True:
        s.sendall(lines[i % len(lines)] + b"\n")
        i += 1
        end = time.time() + 0.05
        while time.time() < end:
            try:
                chunk = s.recv(65536)
            except socket.timeout:
                continue
            if not chunk:
                raise EOFError
            replies += chunk
except (EOFError, OSError):
    pass
sys.stdout.write(replies.decode())
print("sent", i, file=sys.stderr)
PY
client=$!

for _ in $(seq 1 300); do
    kill -0 "$DAEMON_PID" 2>/dev/null || break
    sleep 0.1
done
kill -0 "$DAEMON_PID" 2>/dev/null && fail "the program did not end within 30 s"
wait "$DAEMON_PID" || fail "exit status $? (expected 0)"
DAEMON_PID=""
wait "$client" || true

trace="$WORK/trace.jsonl"
expect_eq "actions" "step(1) step(2) step(3) step(4) step(5) step(6)" \
    "$(sed -n 's/.*"kind":"action","term":"\([^"]*\)".*/\1/p' "$trace" | paste -sd' ' -)"
# ping may interrupt the first test of the while (it enters the history);
# nothing else may.
others=$(grep '"kind":"interrupt"' "$trace" | grep -vc '"term":"ping"' || true)
expect_eq "interrupt records not caused by ping" 0 "$others"
expect_eq "exogenous events" "ping" "$(exog_terms)"
grep -q '"kind":"end",.*"status":"final"' "$trace" || fail "no final end record"
sent=$(sed -n 's/^sent //p' "$WORK/client.err")
[ "${sent:-0}" -ge 20 ] || fail "the client sent only ${sent:-0} lines: $(cat "$WORK/client.err")"
# Every reply is a refusal or the answer to a control line (a reply lost to
# the end of the run is fine: the line changed nothing).
unexpected=$(grep -v -e '^error ' -e '^ok status ' -e '^ok resume$' -e '^ok ping$' "$WORK/replies" || true)
[ -z "$unexpected" ] || fail "unexpected replies: $(echo "$unexpected" | head -3)"
first=$(grep -m1 '"kind":"exog"' "$trace" | sed 's/.*"time":"\([^"]*\)".*/\1/')
last=$(grep -m1 '"kind":"end"' "$trace" | sed 's/.*"time":"\([^"]*\)".*/\1/')
echo "from ping to the end: $first .. $last, $sent lines sent (six steps of 0.4 s)"
echo "PASS refused_lines_no_interrupt"
