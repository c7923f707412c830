#!/usr/bin/env bash
# Every event the port answers `ok` is in the history (issue 10), also when
# it arrives just before the program ends: pairs of events 1 ms apart are
# sent until the run is over; each `ok` has its exog record, before the end
# record, and a line that came too late is answered `error the run has
# ended` (or finds the port closed), never `ok`. Before, events answered in
# the last moments of a run were dropped.
source "$(dirname "$0")/lib/port.sh"

start_daemon "$SOURCE_DIR/tests/bench/soak_domain.pl" \
    --program '[while(neg(haveExecuted(go)), wait), while(count < 3000, tick)]'
timeout 60 python3 - "$PORT" >"$WORK/replies" 2>"$WORK/client.err" <<'PY'
import socket, sys, time
s = socket.create_connection(("127.0.0.1", int(sys.argv[1])))
s.sendall(b"go\n")
s.settimeout(0.02)
replies = b""
try:
    while True:
        s.sendall(b"ping\n")
        time.sleep(0.001)
        s.sendall(b"ping\n")
        try:
            chunk = s.recv(65536)
            if not chunk:
                break
            replies += chunk
        except socket.timeout:
            pass
except OSError:
    pass
# Whatever is still on its way.
try:
    s.settimeout(2)
    while True:
        chunk = s.recv(65536)
        if not chunk:
            break
        replies += chunk
except OSError:
    pass
sys.stdout.write(replies.decode(errors="replace"))
PY
for _ in $(seq 1 100); do
    kill -0 "$DAEMON_PID" 2>/dev/null || break
    sleep 0.1
done
kill -0 "$DAEMON_PID" 2>/dev/null && fail "the run did not end"
wait "$DAEMON_PID" || fail "exit status $? (expected 0)"
DAEMON_PID=""

trace="$WORK/trace.jsonl"
grep -q '"kind":"end",.*"status":"final"' "$trace" || fail "no final end record"
ok=$(grep -c '^ok ping$' "$WORK/replies" || true)
in_history=$(grep -c '"kind":"exog","term":"ping"' "$trace" || true)
[ "$ok" -gt 0 ] || fail "no event was accepted: $(head -3 "$WORK/replies")"
expect_eq "events answered ok / in the history" "$ok" "$in_history"
# The end record is the last one; no exog record after it.
tail -n 1 "$trace" | grep -q '"kind":"end"' || fail "the end record is not the last one"
late=$(grep -v -e '^ok ping$' -e '^ok go$' "$WORK/replies" | sort | uniq -c || true)
[ -z "$late" ] || [[ "$late" =~ ^\ *[0-9]+\ error\ the\ run\ has\ ended$ ]] || fail "unexpected replies: $late"
echo "accepted $ok events; late replies: ${late:-none}"
echo "PASS ok_means_in_history"
