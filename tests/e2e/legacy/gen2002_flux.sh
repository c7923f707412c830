#!/usr/bin/env bash
# A 2002-2015 FLUX application written for ECLiPSe (our fixture in the
# Wumpus-FLUX layout: set_flag/2, lib(fd), library(tools_ecl), the FLUX
# interpreter by path, main/0 a Prolog loop executing actions through the
# environment manager's execute_action/5) runs unchanged on a fixed world:
# the exact action sequence, the gold, the climb, final. Exogenous events
# that arrive while the agent thinks enter the history and change nothing;
# halt on the exogenous port ends the run while the agent waits.
source "$(dirname "$0")/../lib/common.sh"
source "$(dirname "$0")/../exog/lib/port.sh"

dir=$SOURCE_DIR/tests/legacy/gen2002/Examples/FluxDigger
device="virtual_wumpus=$BUILD_DIR/indigolog-wumpus rules=legacy world=$dir/digger.world quiet=1"
expected="enter senseBreeze smell senseGold turn turn turn moveFwd senseBreeze smell senseGold \
moveFwd senseBreeze smell senseGold moveFwd senseBreeze smell senseGold turn moveFwd senseBreeze \
smell senseGold moveFwd senseBreeze smell senseGold pickGold turn turn moveFwd moveFwd turn turn \
turn moveFwd moveFwd moveFwd climb"

trace="$E2E_TMP/run.jsonl"
(cd "$dir" && timeout 60 "$INDIGOLOGD" main_ecl.pl --device "$device" --trace "$trace" \
   </dev/null >"$E2E_TMP/run.out" 2>"$E2E_TMP/run.log") \
  || fail "exit $? (log: $(tail -20 "$E2E_TMP/run.log"))"
expect_eq "actions" "$expected" "$(trace_terms action "$trace")"
grep -q '"term":"smell","device":"virtual_wumpus","n":27,"outcome":"1"' "$trace" \
  || fail "the stench at (3,4) is not in the trace"
grep -q '"kind":"end","term":"legacy_prolog_agent(user:main,step(40,climb))","status":"final"' "$trace" \
  || fail "no final end: $(tail -1 "$trace")"
grep -q "gold=1 alive=1 climbed=1" "$E2E_TMP/run.out" "$E2E_TMP/run.log" || fail "result: $(grep 'wumpus result' "$E2E_TMP/run.out")"
grep -q 'digger: done' "$E2E_TMP/run.out" || fail "the agent's main/0 did not end"
if grep -q 'ERROR\|Warning' "$E2E_TMP/run.log"; then fail "errors or warnings: $(grep 'ERROR\|Warning' "$E2E_TMP/run.log")"; fi

# Events while the agent thinks (0.2 s before each action): same actions.
cd "$dir"
DIGGER_THINK=0.2 start_daemon main_ecl.pl --device "$device"
for _ in 1 2 3 4 5 6; do
  sleep 0.3
  expect_eq "ping accepted" "ok ping" "$(send 'ping\n')"
done
for _ in $(seq 1 300); do kill -0 "$DAEMON_PID" 2>/dev/null || break; sleep 0.1; done
wait "$DAEMON_PID" || fail "exit $? with events"
DAEMON_PID=""
expect_eq "actions with events" "$expected" "$(trace_terms action "$WORK/trace.jsonl")"
expect_eq "events" "ping ping ping ping ping ping" "$(exog_terms | paste -sd' ')"
grep -q '"kind":"end",.*"status":"final"' "$WORK/trace.jsonl" || fail "no final end with events"
grep -q "gold=1 alive=1 climbed=1" "$WORK/daemon.out" "$WORK/daemon.err" || fail "result with events"

# halt while the agent thinks: the run ends at once, its thread is stopped.
rm -f "$WORK/trace.jsonl"
DIGGER_THINK=0.5 start_daemon main_ecl.pl --device "$device"
for _ in $(seq 1 100); do grep -q '"kind":"action"' "$WORK/trace.jsonl" 2>/dev/null && break; sleep 0.1; done
stop_daemon_with_halt
grep -q '"kind":"end",.*"status":"halted"' "$WORK/trace.jsonl" || fail "not halted: $(tail -1 "$WORK/trace.jsonl")"
actions=$(trace_terms action "$WORK/trace.jsonl" | wc -w)
[ "$actions" -lt 10 ] || fail "$actions actions before the halt"
pass "2002-2015 FLUX main file (ECLiPSe) on a fixed world"
