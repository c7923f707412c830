#!/usr/bin/env bash
# SIGTERM while the database is rolled forward through a large batch of
# events: the roll is abandoned and the run ends at once (rolling 30 000
# events of list_agent.pl takes about a minute: each appends to a list),
# with every event answered `ok` in the history and the trace.
source "$(dirname "$0")/lib/port.sh"

EVENTS=30000
start_daemon "$SOURCE_DIR/tests/e2e/exog/list_agent.pl"
# Paused, the agent takes no event in: they all enter the history at the
# resume, and the wait that follows rolls the database through all of them.
expect_eq "pause" "ok pause" "$(send 'pause\n')"
# Two connections one after the other, each under the port's 20 000
# lines a second.
seq 0 14999 | sed 's/.*/e(&)./' >"$WORK/events.1"
seq 15000 $((EVENTS - 1)) | sed 's/.*/e(&)./' >"$WORK/events.2"
send_file "$WORK/events.1" >"$WORK/replies"
sleep 1.1
send_file "$WORK/events.2" >>"$WORK/replies"
expect_eq "ok replies" "$EVENTS" "$(grep -c '^ok e(' "$WORK/replies" || true)"
expect_eq "resume" "ok resume" "$(send 'resume\n')"
for _ in $(seq 1 100); do  # until the roll has begun
    grep -q 'waiting for an exogenous action' <(tail -n 20 "$WORK/daemon.err") && break
    grep -q "e($((EVENTS - 1))) from port entered the history" "$WORK/daemon.err" && break
    sleep 0.05
done
sleep 0.3

kill -TERM "$DAEMON_PID"
for _ in $(seq 1 100); do
    kill -0 "$DAEMON_PID" 2>/dev/null || break
    sleep 0.1
done
if kill -0 "$DAEMON_PID" 2>/dev/null; then
    fail "the daemon is still running 10 s after SIGTERM (log: $(tail -3 "$WORK/daemon.err"))"
fi
status=0
wait "$DAEMON_PID" || status=$?
expect_eq "exit status" 0 "$status"
grep -q '"kind":"end",.*"status":"halted"' "$WORK/trace.jsonl" || fail "no halted end record"
expect_eq "events in the trace" "$EVENTS" "$(grep -c '"kind":"exog","term":"e(' "$WORK/trace.jsonl" || true)"
echo "PASS sigterm_during_roll: $EVENTS events kept, the run ended at once"
