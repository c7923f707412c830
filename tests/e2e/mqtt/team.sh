#!/usr/bin/env bash
# Issue 16's "done when": two daemons on one broker, talking only through
# it: the asker asks three questions, the answerer answers each, the asker
# ends with all three answers received; a subscriber sees both agents'
# retained status, and every trace record of the asker on its trace topic.
source "$(dirname "$0")/lib/broker.sh"

start_broker
start_agent answerer domains/team/answerer.pl
answerer=$AGENT_PID
# Its retained status says it waits (subscribed: the status follows the subscription).
wait_state answerer waiting

# Follow the asker's trace topic from before it starts.
mosquitto_sub -h 127.0.0.1 -p "$BROKER_PORT" -t 'indigologd/asker/trace' -q 1 >"$WORK/trace-topic.jsonl" 2>/dev/null &
sub=$!
AGENT_PIDS+=("$sub")
sleep 0.5

start_agent asker domains/team/asker.pl
asker=$AGENT_PID
wait_exit "$asker" asker 60
wait_exit "$answerer" answerer 30

expect_eq "asker's actions" "ask(1)
ask(2)
ask(3)
thank" "$(records "$WORK/asker.jsonl" action)"
answers=$(records "$WORK/asker.jsonl" exog | sort -u)
expect_eq "answers received by the asker" "answer(1,1)	mqtt:team/answers
answer(2,4)	mqtt:team/answers
answer(3,9)	mqtt:team/answers" "$answers"
expect_eq "the answerer's replies" "reply(1)
reply(2)
reply(3)" "$(records "$WORK/answerer.jsonl" action | sort -u)"
records "$WORK/answerer.jsonl" exog | grep -q "^thanks	mqtt:team/questions$" || fail "the answerer was not thanked"
grep -q '"device":"mqtt"' "$WORK/asker.jsonl" || fail "the asker's actions did not go to the mqtt device"
pass "three questions, three answers, through the broker only"

# Both agents' retained status, as `mosquitto_sub -t 'indigologd/+/status'` shows a fleet.
statuses=$(mosquitto_sub -h 127.0.0.1 -p "$BROKER_PORT" -t 'indigologd/+/status' -v -C 2 -W 5 | sort)
[[ "$statuses" == *'indigologd/answerer/status {"agent":"answerer","state":"ended"'*'"status":"final"'* ]] \
    || fail "answerer's retained status: $statuses"
[[ "$statuses" == *'indigologd/asker/status {"agent":"asker","state":"ended","history_length":'*'"last_action":"thank"'*'"status":"final"'* ]] \
    || fail "asker's retained status: $statuses"
pass "retained status of both agents"

sleep 0.5
kill "$sub" 2>/dev/null || true
expect_eq "trace records on the trace topic" "$(wc -l <"$WORK/asker.jsonl")" "$(wc -l <"$WORK/trace-topic.jsonl")"
diff <(python3 -c 'import json,sys; [print(json.loads(l)["seq"]) for l in open(sys.argv[1])]' "$WORK/trace-topic.jsonl") \
     <(python3 -c 'import json,sys; [print(json.loads(l)["seq"]) for l in open(sys.argv[1])]' "$WORK/asker.jsonl") \
    || fail "the trace topic's records differ from the trace file's"
pass "every trace record on indigologd/asker/trace"
