#!/usr/bin/env bash
# SIGHUP reopens the trace file (logrotate: the old file was moved away, the
# trace goes on in a new file of the same name); SIGUSR1 writes a status
# snapshot to the log and the trace. Neither ends the run nor loses an event:
# the event sent after them wakes the waiting agent, which finishes, and the
# run ends with an end record in the new file.
source "$(dirname "$0")/lib/lifecycle.sh"
command -v nc >/dev/null || fail "nc (netcat-openbsd) is not installed"

"$INDIGOLOGD" "$DOMAIN" --program '[tick, wait, tick]' --exog-port 0 --trace "$TRACE" \
  >"$E2E_TMP/out" 2>"$LOG" &
daemon=$!
wait_for 20 "the agent to wait" grep -q 'waiting for an exogenous action' "$LOG"
port=$(grep -o 'exogenous port listening on 127.0.0.1:[0-9]*' "$LOG" | sed 's/.*://')
[ -n "$port" ] || fail "no exogenous port in the log"

mv "$TRACE" "$E2E_TMP/trace.1"
kill -HUP "$daemon"
wait_for 10 "the reopen to be logged" grep -q 'received SIGHUP: reopened the trace' "$LOG"
[ -f "$TRACE" ] || fail "SIGHUP did not open a new trace file"
alive "$daemon" || fail "the daemon died of SIGHUP"

kill -USR1 "$daemon"
wait_for 10 "the status record" grep -q '"kind":"status"' "$TRACE"
grep -q 'INFO  status: 1 actions in the history, 0 events pending, waiting for an exogenous action; last: tick' "$LOG" \
  || fail "no status line in the log"
grep -q '"kind":"status","term":"status","history_length":1,.*"waiting":true' "$TRACE" \
  || fail "the status record is not what the agent is doing: $(grep status "$TRACE")"
kill -USR1 "$daemon"
# (counted anew at each try: the trace writes records within its flush interval)
status_records_at_least() { [ "$(grep -c '"kind":"status"' "$TRACE")" -ge "$1" ]; }
wait_for 10 "a second status record" status_records_at_least 2
alive "$daemon" || fail "the daemon died of SIGUSR1"

reply=$(printf 'nudge\n' | timeout 20 nc -N 127.0.0.1 "$port")
expect_eq "nudge accepted" "ok nudge" "$reply"
wait_exit "$daemon" 20; code=$EXIT_CODE
expect_eq "exit status" 0 "$code"
expect_eq "end status" final "$(end_field status)"
expect_eq "old file: the first action only" "tick" "$(trace_terms action "$E2E_TMP/trace.1")"
grep -q '"kind":"end"' "$E2E_TMP/trace.1" && fail "the end record went to the old file"
expect_eq "new file: the event and the last action" "nudge tick" \
  "$(trace_terms exog "$TRACE") $(trace_terms action "$TRACE")"
expect_well_formed_trace

# A run ended by SIGHUP's neighbour SIGINT still leaves its end record.
rm -f "$TRACE"
"$INDIGOLOGD" "$DOMAIN" --program '[tick, wait, tick]' --trace "$TRACE" >"$E2E_TMP/out" 2>"$LOG" &
daemon=$!
wait_for 20 "the agent to wait" grep -q 'waiting for an exogenous action' "$LOG"
kill -HUP "$daemon"
kill -USR1 "$daemon"
wait_for 10 "the status record" grep -q '"kind":"status"' "$TRACE"
kill -INT "$daemon"
wait_exit "$daemon" 10; code=$EXIT_CODE
expect_eq "exit status after SIGINT" 0 "$code"
expect_eq "end status after SIGINT" halted "$(end_field status)"
expect_eq "end reason after SIGINT" SIGINT "$(end_field reason)"
pass "SIGHUP reopens the trace, SIGUSR1 writes a status snapshot"
