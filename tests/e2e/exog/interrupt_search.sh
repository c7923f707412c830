#!/usr/bin/env bash
# An event sent with nc while the agent is deep in a search that would run
# for hours aborts that step; the event enters the history and the next
# action reflects it. Events that do not change the decision (noise) are
# absorbed and the search starts again; the daemon answers status meanwhile.
source "$(dirname "$0")/lib/port.sh"

start_daemon "$SOURCE_DIR/tests/e2e/exog/thinking_agent.pl"
sleep 0.5
status=$(send 'status\n')
case "$status" in
  "ok status"*"computing=true"*) ;;
  *) fail "status while searching: $status" ;;
esac
expect_eq "noise accepted" "ok noise" "$(send 'noise.\n')"
sleep 0.3
kill -0 "$DAEMON_PID" 2>/dev/null || fail "the daemon stopped after noise"
expect_eq "alarm accepted" "ok alarm" "$(send 'alarm\n')"

for _ in $(seq 1 100); do
    kill -0 "$DAEMON_PID" 2>/dev/null || break
    sleep 0.1
done
kill -0 "$DAEMON_PID" 2>/dev/null && fail "the agent kept thinking after the alarm"
wait "$DAEMON_PID" || fail "exit status $? (expected 0: the program finished)"
DAEMON_PID=""

trace="$WORK/trace.jsonl"
expect_eq "actions" "evacuate" "$(sed -n 's/.*"kind":"action","term":"\([^"]*\)".*/\1/p' "$trace" | paste -sd' ' -)"
expect_eq "exogenous, in order" "noise alarm" "$(exog_terms | paste -sd" " -)"
interrupts=$(grep -c '"kind":"interrupt"' "$trace" || true)
[ "$interrupts" -ge 2 ] || fail "expected both events to interrupt the search, saw $interrupts interrupts"
grep -q '"kind":"end",.*"status":"final"' "$trace" || fail "no final end record"
echo "PASS interrupt_search"
