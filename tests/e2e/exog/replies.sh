#!/usr/bin/env bash
# The exogenous port answers one reply per line as docs/exog-port.md shows, the
# accepted events (and only those) enter the history in order, system
# requests work, and `halt.` ends the run cleanly (it is never called).
source "$(dirname "$0")/lib/port.sh"

start_daemon "$SOURCE_DIR/tests/e2e/exog/waiting_agent.pl"

replies=$(send 'on(3).\nheat\nfly(me).\n{"exog":"on(4)"}\non(9)\ne(1, 2)\n')
expected='ok on(3)
ok heat
error not an exogenous action: fly(me)
ok on(4)
error not an exogenous action: on(9)
ok e(1,2)'
expect_eq "replies" "$expected" "$replies"

# status: history length, pending events, whether a step is computed, last actions.
status=$(send 'status\n')
[[ "$status" =~ ^ok\ status\ history=[0-9]+\ pending=[0-9]+\ computing=(true|false)\ paused=false\ waiting=(true|false)\ last=\[.*\]$ ]] \
    || fail "status reply: $status"
[[ "$status" == *"e(1,2)"* ]] || fail "status does not show the last action: $status"

# pause and resume reach the cycle; events sent while paused are kept.
expect_eq "pause" "ok pause" "$(send 'pause.\n')"
[[ "$(send 'status\n')" == *"paused=true"* ]] || fail "status after pause"
expect_eq "event while paused" "ok ping" "$(send 'ping\n')"
expect_eq "resume" "ok resume" "$(send 'resume.\n')"
[[ "$(send 'status\n')" == *"paused=false"* ]] || fail "status after resume"

# Several lines without a final newline on the last one.
expect_eq "last line without newline" "ok heat" "$(send 'heat')"

# A port already taken is a start-up error (exit status 2), not a silent run.
set +e
timeout 10 "$INDIGOLOGD" "$SOURCE_DIR/tests/e2e/exog/waiting_agent.pl" --exog-port "$PORT" \
    >/dev/null 2>"$WORK/second.err"
status=$?
set -e
expect_eq "exit status with the port taken" 2 "$status"
grep -q "ERROR exog: cannot listen on port $PORT" "$WORK/second.err" || fail "no error line: $(cat "$WORK/second.err")"

stop_daemon_with_halt

# Without --exog-port there is no port at all.
"$INDIGOLOGD" "$SOURCE_DIR/tests/e2e/exog/waiting_agent.pl" >/dev/null 2>"$WORK/noport.err" &
noport=$!
for _ in $(seq 1 300); do   # until it waits (a sanitized build loads slowly), 30 s at most
    grep -q "waiting for an exogenous action" "$WORK/noport.err" && break
    sleep 0.1
done
kill "$noport"
wait "$noport" 2>/dev/null || true
grep -q "exogenous port" "$WORK/noport.err" && fail "a port was opened without --exog-port"
grep -q "waiting for an exogenous action" "$WORK/noport.err" || fail "the daemon did not run: $(cat "$WORK/noport.err")"

terms=$(exog_terms)
expected_terms='on(3)
heat
on(4)
e(1,2)
ping
heat
halt'
expect_eq "exogenous events in the trace" "$expected_terms" "$terms"
grep -q '"kind":"end"' "$WORK/trace.jsonl" || fail "no end record in the trace"
grep -q '"term":"halt_exec"' "$WORK/trace.jsonl" || fail "halt did not reach the program's system interrupt"
echo "PASS replies"
