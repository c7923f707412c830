#!/usr/bin/env bash
# A 2002-2015 Prolog device manager written on env_gen (our own fixture,
# tests/legacy/devices/gen2002/Env/env_beacon.pl) runs unchanged as a device
# of indigologd: the main file starts it the old way (`xterm -e "swipl -t
# start -f ../../Env/env_beacon.pl host=H port=P ..."`), its include of
# env_gen and lib/systemvar are served by devices/prolog/, it gets its own
# key=value arguments in initializeInterfaces/1, answers look(N) through
# execute/4, reports `heat` from inside execute/4 (before the outcome) and
# `cold` from a stream of its own (listen_to/3 + handle_stream/1), and ends
# on the EM's terminate.
source "$(dirname "$0")/../lib/common.sh"

cd tests/legacy/devices/gen2002/Examples/Beacon
trace="$E2E_TMP/trace.jsonl"
timeout 60 "$INDIGOLOGD" main_swi.pl --controller 4 --trace "$trace" </dev/null \
  >"$E2E_TMP/out" 2>"$E2E_TMP/log" || fail "exit $? (log: $(tail -20 "$E2E_TMP/log"))"
log="$E2E_TMP/log"
grep -q 'run_manager.pl -- .*env_beacon.pl host=127.0.0.1 port=[0-9]* mode=strict debug=1' "$log" \
  || fail "the manager was not run under our env_gen ($(grep -m3 starting "$log"))"
grep -q 'Beacon mode: strict' "$log" "$E2E_TMP/out" || fail "initializeInterfaces/1 did not get mode=strict"
for n in 1 2 3 4 5 6; do
  case $n in 2|5) want=on ;; *) want=off ;; esac
  grep -q "\"term\":\"look($n)\",\"device\":\"beacon\",\"n\":[0-9]*,\"outcome\":\"$want\"" "$trace" \
    || fail "look($n) not answered $want by the beacon"
done
grep -q '"kind":"exog","term":"heat","source":"beacon"' "$trace" || fail "heat (from execute/4) missing"
grep -q '"kind":"exog","term":"cold","source":"beacon"' "$trace" || fail "cold (from its own stream) missing"
# heat was thrown while executing look(3): it enters the history before the next step.
order=$(grep -o '"kind":"[a-z]*","term":"[^"]*"' "$trace" | sed 's/.*"term":"//; s/"$//' | paste -sd' ')
case "$order" in *"look(3) heat look(4)"*) ;; *) fail "heat not right after look(3): $order" ;; esac
expect_eq "actions" "look(1) look(2) down open off(2) close look(3) look(4) look(5) up up up open off(5) close look(6) down down down down open" \
  "$(trace_terms action "$trace")"
grep -q '"kind":"end".*"status":"final"' "$trace" || fail "no final end"
grep -q 'Beacon closing' "$log" "$E2E_TMP/out" || fail "finalizeInterfaces/1 did not run (terminate not honoured)"
pass "2002-2015 env_gen device manager runs unchanged"
