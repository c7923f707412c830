#!/usr/bin/env bash
# Messages on a subscribed topic are checked as port lines are: a malformed
# payload, one that is no exogenous action of the domain (never called), a
# request to the daemon, are refused and logged; the agent goes on and
# takes the next good one.
source "$(dirname "$0")/lib/broker.sh"

start_broker
start_agent answerer domains/team/answerer.pl
answerer=$AGENT_PID
wait_state answerer waiting

publish() { mosquitto_pub -h 127.0.0.1 -p "$BROKER_PORT" -t team/questions -q 1 -m "$1"; }
publish 'question(1'
publish 'halt(7)'                 # a term the reader takes, never called: not an exogenous action
publish 'question(X)'
publish 'halt'
publish '{"ask":1}'
publish 'question(1). question(2).'
wait_log answerer "refused a message on team/questions: question(1). question(2).: one term per line" 20
kill -0 "$answerer" 2>/dev/null || fail "a bad payload ended the answerer"
expect_eq "refused messages logged" 6 "$(grep -c 'WARN  mqtt: refused a message on team/questions' "$WORK/answerer.err")"
grep -q "refused a message on team/questions: halt(7): not an exogenous action: halt(7)" "$WORK/answerer.err" \
    || fail "unknown payload not refused as such"
grep -q "refused a message on team/questions: halt: .halt. is a request to the daemon" "$WORK/answerer.err" \
    || fail "a request from the broker was not refused"
# Nothing refused entered the history.
expect_eq "exogenous events so far" "" "$(records "$WORK/answerer.jsonl" exog)"

# Topics it did not subscribe to never reach it; the good message does.
mosquitto_pub -h 127.0.0.1 -p "$BROKER_PORT" -t team/other -q 1 -m 'thanks'
publish 'thanks'
wait_exit "$answerer" answerer 30
expect_eq "exogenous events" "thanks	mqtt:team/questions" "$(records "$WORK/answerer.jsonl" exog)"
pass "malformed, unknown and request payloads refused and logged"
