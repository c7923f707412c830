#!/usr/bin/env bash
# The elevator agent (controller 4: look at every call button, serve the
# lit ones) against the indigolog-elevator device, started from a legacy
# main file's load_device/3. The device answers look(N) truthfully, so the
# agent serves exactly the floors lit in the building (2 and 4 here, not the
# domain's assumed 2 and 5); the trace shows the device's life.
source "$(dirname "$0")/../lib/common.sh"

trace="$E2E_TMP/trace.jsonl"
ELEVATOR_CMD="$BUILD_DIR/indigolog-elevator floors=6 start=3 lit=2,4" \
  "$INDIGOLOGD" tests/e2e/em/main_elevator_legacy.pl --controller 4 --trace "$trace" \
  2>"$E2E_TMP/log" || fail "exit $? (log: $(cat "$E2E_TMP/log"))"

grep -q '"kind":"device","term":"elevator".*"event":"started"' "$trace" || fail "no device started record"
grep -q '"kind":"device","term":"elevator".*"event":"connected"' "$trace" || fail "no device connected record"
grep -q '"kind":"device","term":"elevator".*"event":"terminated"' "$trace" || fail "device not terminated at the end"
grep -q '"term":"look(4)","device":"elevator","n":[0-9]*,"outcome":"on"' "$trace" || fail "look(4) not answered on"
grep -q '"term":"look(5)","device":"elevator","n":[0-9]*,"outcome":"off"' "$trace" || fail "look(5) not answered off"
actions=$(trace_terms action "$trace")
echo "$actions" | grep -q 'off(4)' || fail "floor 4 not served: [$actions]"
echo "$actions" | grep -q 'off(2)' || fail "floor 2 not served: [$actions]"
echo "$actions" | grep -q 'off(5)' && fail "floor 5 served though not lit: [$actions]"
grep -q '"kind":"end".*"status":"final"' "$trace" || fail "run did not end final: $(tail -1 "$trace")"
grep -q 'elevator: terminated' "$E2E_TMP/log" || fail "the device did not see terminate"
pass "elevator device via legacy load_device/3"
