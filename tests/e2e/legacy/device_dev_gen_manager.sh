#!/usr/bin/env bash
# A 2024-25 Prolog device manager written on dev_gen (our own fixture,
# tests/legacy/devices/gen2024/devices/dev_beacon.pl) runs unchanged as a
# device of indigologd: the main file's load_device/3 starts it as the
# 2024-25 examples do (process_create of `xterm -e swipl -t start FILE
# --host H --port P`); the terminal is left out, its include of dev_gen and
# loads of config.pl / lib/utils.pl are served by devices/prolog/; it
# answers look(N) through execute/3, reports `heat` with report_exog/1
# before the outcome of look(3), and ends on the EM's terminate.
source "$(dirname "$0")/../lib/common.sh"

cd tests/legacy/devices/gen2024/examples/beacon
trace="$E2E_TMP/trace.jsonl"
timeout 60 "$INDIGOLOGD" main.pl --controller 4 --trace "$trace" </dev/null \
  >"$E2E_TMP/out" 2>"$E2E_TMP/log" || fail "exit $? (log: $(tail -20 "$E2E_TMP/log"))"
for n in 1 2 3 4 5 6; do
  case $n in 2|5) want=on ;; *) want=off ;; esac
  grep -q "\"term\":\"look($n)\",\"device\":\"beacon\",\"n\":[0-9]*,\"outcome\":\"$want\"" "$trace" \
    || fail "look($n) not answered $want by the beacon ($(tail -5 "$E2E_TMP/log"))"
done
order=$(grep -o '"kind":"[a-z]*","term":"[^"]*"' "$trace" | sed 's/.*"term":"//; s/"$//' | paste -sd' ')
case "$order" in *"look(3) heat look(4)"*) ;; *) fail "heat not right after look(3): $order" ;; esac
grep -q '"kind":"exog","term":"heat","source":"beacon"' "$trace" || fail "heat not from the beacon"
grep -q '"kind":"end".*"status":"final"' "$trace" || fail "no final end"
grep -q 'Beacon closing' "$E2E_TMP/log" "$E2E_TMP/out" || fail "finalize_interfaces/0 did not run"

# The same manager given with --device: the EM writes it 2002-2015 frames
# (host=H port=P on its command line), and dev_gen answers in those frames.
trace2="$E2E_TMP/trace2.jsonl"
timeout 60 "$INDIGOLOGD" main.pl --controller 4 --trace "$trace2" \
  --device "beacon=swipl $SOURCE_DIR/devices/prolog/run_manager.pl -- ../../devices/dev_beacon.pl" </dev/null \
  >"$E2E_TMP/out2" 2>"$E2E_TMP/log2" || fail "--device: exit $? (log: $(tail -20 "$E2E_TMP/log2"))"
grep -q '"term":"look(5)","device":"beacon","n":[0-9]*,"outcome":"on"' "$trace2" \
  || fail "--device: look(5) not answered on ($(tail -5 "$E2E_TMP/log2"))"
grep -q '"kind":"exog","term":"heat","source":"beacon"' "$trace2" || fail "--device: heat missing"
grep -q '"kind":"end".*"status":"final"' "$trace2" || fail "--device: no final end"
pass "2024-25 dev_gen device manager runs unchanged"
