#!/usr/bin/env bash
# Over a limit of the exogenous port (connections, line rate) a peer gets an
# error reply and its connection closes; the others and the daemon go on.
source "$(dirname "$0")/lib/port.sh"

# A low line rate (--exog-rate) so that the flood below exceeds it however
# loaded the machine is.
start_daemon "$SOURCE_DIR/tests/e2e/exog/waiting_agent.pl" --exog-rate 2000

# 70 connections held open (each nc waits on a FIFO that only this script
# writes): 64 are served, the others are refused at once.
mkfifo "$WORK/hold"
exec 3<>"$WORK/hold"
HOLDERS=()
for i in $(seq 1 70); do
    timeout 40 nc -N 127.0.0.1 "$PORT" <"$WORK/hold" >"$WORK/held.$i" 2>&1 3>&- &
    HOLDERS+=($!)
    sleep 0.01
done
for _ in $(seq 1 50); do
    refused=$(cat "$WORK"/held.* | grep -c '^error too many connections (at most 64)$' || true)
    [ "$refused" -ge 6 ] && break
    sleep 0.1
done
expect_eq "connections refused" 6 "$refused"
expect_eq "a new connection while full" "error too many connections (at most 64)" "$(send 'ping\n')"
# Release them: the FIFO ends, nc half-closes, the server closes.
exec 3>&-
for pid in "${HOLDERS[@]}"; do wait "$pid" 2>/dev/null || true; done
for _ in $(seq 1 50); do
    [ "$(send 'ping\n')" = "ok ping" ] && break
    sleep 0.1
done
expect_serving

# One connection flooding far beyond 2 000 lines/s is cut off after its
# burst; what it had sent before is answered.
python3 -c 'import sys; sys.stdout.write("ping\n" * 200000)' >"$WORK/flood"
send_file "$WORK/flood" >"$WORK/flood.replies" || true
tail -n 1 "$WORK/flood.replies" | grep -Eq '^error line rate exceeded' \
    || fail "flood not cut off: $(tail -n 1 "$WORK/flood.replies")"
ok=$(grep -c '^ok ping$' "$WORK/flood.replies" || true)
[ "$ok" -ge 2000 ] && [ "$ok" -lt 200000 ] || fail "$ok lines served before the cut"
expect_serving

stop_daemon_with_halt
echo "PASS limits"
