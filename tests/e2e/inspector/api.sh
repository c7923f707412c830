#!/usr/bin/env bash
# The inspector's API on a running reactive agent (issue 14): an event posted
# to /api/exog makes the agent act, /api/state shows the changed fluents as
# JSON, a refused event gets the port's `error ...` reply, /api/fluents has
# the values before and after, /api/history the records, and /api/control
# pauses, steps, resumes and halts the run.
source "$(dirname "$0")/lib/inspector.sh"

start_daemon "$AGENT"
until_json /api/state 'd["status"]' waiting
expect_eq "fluents before" '{"light(hall)": "off", "light(kitchen)": "off", "pressed(hall)": "false", "pressed(kitchen)": "false", "switched": "0"}' \
    "$(json_get /api/state 'dict(sorted(d["fluents"].items()))')"

# An event: the agent acts on it, the state shows the new values.
reply=$(http POST /api/exog 'press(hall)')
expect_eq "accepted event" $'200\nok press(hall)' "$reply"
until_json /api/state 'd["fluents"]["light(hall)"]' on
expect_eq "switched" 1 "$(json_get /api/state 'd["fluents"]["switched"]')"
expect_eq "pressed reset" false "$(json_get /api/state 'd["fluents"]["pressed(hall)"]')"
expect_eq "history length" 2 "$(json_get /api/state 'd["history_length"]')"
expect_eq "program shown" true "$(json_get /api/state '"prioritized_interrupts" in d["program"] or "interrupt" in d["program"]')"
expect_eq "devices" '[{"name": "internal", "status": "ready", "since": ""}]' "$(json_get /api/state 'd["devices"]')"
expect_eq "think time is a number" true "$(json_get /api/state 'isinstance(d["step"]["elapsed_ms"], (int, float))')"
grep -q '"kind":"action","term":"switch_on(hall)"' "$WORK/trace.jsonl" || fail "no switch_on(hall) in the trace"

# The same refusals as the port, word for word.
for line in 'fly(me)' 'press(garage)' 'press(X)' 'press(hall). press(hall).'; do
    by_port=$(send_port "$line\n")
    reply=$(http POST /api/exog "$line")
    expect_eq "refused $line" $'422\n'"$by_port" "$reply"
    [[ "$by_port" == error* ]] || fail "the port accepted $line: $by_port"
done
expect_eq "two events in one body" $'400\nerror one event per request' "$(http POST /api/exog $'press(hall)\npress(kitchen)')"

# Fluents at a step: before the press (0), after it (1), after the switch (2).
expect_eq "fluents at 0" off "$(json_get '/api/fluents?at=0' 'd["fluents"]["light(hall)"]')"
expect_eq "fluents at 1" "true off" "$(json_get '/api/fluents?at=1' 'd["fluents"]["pressed(hall)"] + " " + d["fluents"]["light(hall)"]')"
expect_eq "fluents at 2" on "$(json_get '/api/fluents?at=2' 'd["fluents"]["light(hall)"]')"
expect_eq "unreachable step" 404 "$(http GET '/api/fluents?at=99' | sed -n 1p)"
expect_eq "bad step" 400 "$(http GET '/api/fluents?at=x' | sed -n 1p)"

# History: every trace record, as in the trace file.
expect_eq "history = trace" "$(python3 -c 'import json,sys; print(json.dumps([json.loads(l) for l in open(sys.argv[1])]))' "$WORK/trace.jsonl")" \
    "$(json_get '/api/history?from=1' 'd["records"]')"
expect_eq "history from 3" 3 "$(json_get '/api/history?from=3' 'd["records"][0]["seq"]')"

# Control: pause, then an event waits; step lets one step happen, then
# pauses again; resume goes on.
expect_eq "pause" $'200\nok pause' "$(http POST /api/control pause)"
until_json /api/state 'd["status"]' paused
expect_eq "event while paused" $'200\nok press(kitchen)' "$(http POST /api/exog 'press(kitchen)')"
sleep 0.5
expect_eq "no action while paused" 0 "$(grep -c 'switch_on(kitchen)' "$WORK/trace.jsonl" || true)"
expect_eq "step" $'200\nok step' "$(http POST /api/control step)"
for _ in $(seq 1 100); do grep -q '"term":"switch_on(kitchen)"' "$WORK/trace.jsonl" && break; sleep 0.1; done
grep -q '"term":"switch_on(kitchen)"' "$WORK/trace.jsonl" || fail "step did not act"
until_json /api/state 'd["status"]' paused
expect_eq "resume" $'200\nok resume' "$(http POST /api/control resume)"
until_json /api/state 'd["status"]' waiting
expect_eq "unknown control" 400 "$(http POST /api/control explode | sed -n 1p)"
expect_eq "wrong method" 405 "$(http GET /api/control | sed -n 1p)"
expect_eq "no such API" 404 "$(http GET /api/nothing | sed -n 1p)"

expect_eq "halt" $'200\nok halt' "$(http POST /api/control halt)"
wait_exit 0 "halt"
grep -q '"kind":"end"' "$WORK/trace.jsonl" || fail "no end record"
grep -q '"ports":{"em":[0-9]*,"exog":[0-9]*,"http":[0-9]*}' "$WORK/trace.jsonl" || fail "the start record lacks the http port"
echo "PASS: inspector API on a reactive agent"
