#!/usr/bin/env bash
# Our 2002-2015-style Prolog device manager (tests/unit/em/devices/
# legacy_device.pl) driven unchanged by the daemon: started by a legacy
# load_device/3 command, it answers look(N) with on/off written unquoted, and
# its garbage exogenous line (`Hello World`) costs one logged frame, nothing more.
source "$(dirname "$0")/../lib/common.sh"

cat > "$E2E_TMP/main.pl" <<PL
:- consult('$SOURCE_DIR/domains/elevator/elevator').
load_device(old, Command, [Host, Port]) :-
    atomic_list_concat(['swipl $SOURCE_DIR/tests/unit/em/devices/legacy_device.pl host=', Host, ' port=', Port], Command).
how_to_execute(A, old, A).
PL
trace="$E2E_TMP/trace.jsonl"
"$INDIGOLOGD" "$E2E_TMP/main.pl" --controller 4 --trace "$trace" 2>"$E2E_TMP/log" \
  || fail "exit $? (log: $(cat "$E2E_TMP/log"))"
grep -q '"term":"look(1)","device":"old","n":[0-9]*,"outcome":"on"' "$trace" || fail "look(1) not answered"
grep -q '"term":"look(2)","device":"old","n":[0-9]*,"outcome":"off"' "$trace" || fail "look(2) not answered"
grep -q 'bad frame dropped.*Hello World' "$E2E_TMP/log" || fail "the bad frame was not reported"
grep -q '"kind":"exog","term":"on(7)"' "$trace" && fail "on(7) is not an action of this building (floors 1..6)"
grep -q '"kind":"end"' "$trace" || fail "the run did not end"
pass "legacy Prolog device manager"
