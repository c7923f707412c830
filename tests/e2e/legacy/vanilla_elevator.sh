#!/usr/bin/env bash
# A file written for the vanilla interpreter runs unchanged: it defines
# execute/2 and exog_occurs/1 itself (and uses prim_fluent/1); the daemon
# runs them in the `vanilla` device (prolog/legacy/vanilla_device.pl).
# Its sensing outcome (look(4) -> on) and its exogenous call from floor 1,
# after the fifth action, shape the exact action trace.
source "$(dirname "$0")/../lib/common.sh"

trace="$E2E_TMP/trace.jsonl"
mkfifo "$E2E_TMP/stdin"
exec 3<>"$E2E_TMP/stdin"  # stdin open and silent: nothing may wait on it
timeout 30 "$INDIGOLOGD" tests/legacy/gen2002/Examples/ElevatorVanilla/elevator.pl \
  --trace "$trace" <&3 >"$E2E_TMP/out" 2>"$E2E_TMP/log" || fail "exit $? (log: $(cat "$E2E_TMP/log"))"
expect_eq "actions" \
  "look(4) down open off(2) close down open off(1) close up up up open off(4) close up open off(5) close down down down down open" \
  "$(trace_terms action "$trace")"
grep -q '"term":"look(4)","device":"vanilla","n":1,"outcome":"on"' "$trace" || fail "sensing by execute/2"
expect_eq "exogenous" "on(1)" "$(trace_terms exog "$trace")"
grep -q '"kind":"exog","term":"on(1)","source":"vanilla"' "$trace" || fail "exog_occurs/1 not the source"
grep -q '"kind":"end","term":"\[\]","status":"final","history_length":25' "$trace" || fail "end: $(grep '"end"' "$trace")"
grep -q 'Executing action: look(4)' "$E2E_TMP/out" "$E2E_TMP/log" || fail "the file's own execute/2 did not run"
# The plainest vanilla file delegates execute/2 to the interpreter's own
# ask_execute/2, which prints each action.
trace="$E2E_TMP/ask.jsonl"
timeout 30 "$INDIGOLOGD" tests/legacy/gen2002/Examples/ElevatorVanillaAsk/elevator.pl \
  --trace "$trace" <&3 >"$E2E_TMP/ask.out" 2>"$E2E_TMP/ask.log" || fail "ask: exit $? (log: $(cat "$E2E_TMP/ask.log"))"
expect_eq "ask actions" "up off(3) up off(4) down down down open" "$(trace_terms action "$trace")"
# the interpreter's own ask_execute/2 writes each action on a line, as it did
grep -qx 'off(4)' "$E2E_TMP/ask.out" "$E2E_TMP/ask.log" || fail "ask_execute/2 did not run"
pass "vanilla elevator"
