#!/usr/bin/env bash
# Silent clients cannot lock the port: with --exog-max-connections 4 and
# --exog-idle-timeout 2, four clients that connect and say nothing are told
# `error idle timeout` and closed, and a fifth gets in after 3 s. A client
# that keeps sending lines is not idle.
source "$(dirname "$0")/lib/port.sh"

start_daemon "$SOURCE_DIR/tests/e2e/exog/waiting_agent.pl" --exog-max-connections 4 --exog-idle-timeout 2

mkfifo "$WORK/hold"
exec 3<>"$WORK/hold"
HOLDERS=()
for i in 1 2 3 4; do
    timeout 20 nc 127.0.0.1 "$PORT" <"$WORK/hold" >"$WORK/idle.$i" 2>&1 3>&- &
    HOLDERS+=($!)
done
sleep 0.5
expect_eq "a fifth while four are idle" "error too many connections (at most 4)" "$(send 'ping\n')"
sleep 2.5   # 3 s after they connected
expect_eq "a fifth after 3 s" "ok ping" "$(send 'ping\n')"
for i in 1 2 3 4; do
    grep -q '^error idle timeout' "$WORK/idle.$i" || fail "idle client $i was not told: [$(cat "$WORK/idle.$i")]"
done
grep -q 'no line for 2 s, closing the connection' "$WORK/daemon.err" || fail "idle close not logged"

# Lines every second for 3 s: never idle.
{ for _ in 1 2 3 4; do echo ping; sleep 1; done; } | timeout 20 nc -N 127.0.0.1 "$PORT" >"$WORK/talker" 2>&1
expect_eq "talker" "ok ping ok ping ok ping ok ping" "$(paste -sd' ' "$WORK/talker")"
exec 3>&-
for pid in "${HOLDERS[@]}"; do kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; done
stop_daemon_with_halt
echo "PASS: idle connections are closed after --exog-idle-timeout"
