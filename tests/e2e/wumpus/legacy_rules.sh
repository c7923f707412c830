#!/usr/bin/env bash
# The Wumpus device under the rules of the 2002-2015 standard device
# (rules=legacy), driven by a 2002-2015 main file (our fixture
# tests/legacy/devices/gen2002/Examples/WumpusLegacy) that never enters:
#  - the robot starts inside at (1,1) facing right;
#  - the shot that kills the Wumpus makes `scream` reach the agent before
#    it decides its next step (the device reports it before the outcome);
#  - walking into a pit answers 1 (the robot dies), climbing dead is ok.
# The worlds are fixed (world=FILE, through --device); a run with the
# standard name and no override checks the command the legacy layer builds.
source "$(dirname "$0")/../lib/common.sh"

dir=tests/legacy/devices/gen2002/Examples/WumpusLegacy
wumpus="$BUILD_DIR/indigolog-wumpus"
printf 'size 4\nwumpus 3 1\npit 2 3\ngold 4 4\n' >"$E2E_TMP/in_line.txt"
printf 'size 4\nwumpus 1 3\npit 2 1\ngold 4 4\n' >"$E2E_TMP/pit_ahead.txt"

run() {  # NAME WORLD
  (cd "$dir" && timeout 60 "$INDIGOLOGD" main_swi.pl --controller 1 \
     --device "virtual_wumpus=$wumpus rules=legacy world=$2" --trace "$E2E_TMP/$1.jsonl" \
     </dev/null >"$E2E_TMP/$1.out" 2>"$E2E_TMP/$1.log") \
    || fail "$1: exit $? ($(tail -5 "$E2E_TMP/$1.log"))"
}
records() {  # FILE: kind:term[=outcome] of actions and exogenous events, in order
  sed -n 's/.*"kind":"\(action\|exog\)","term":"\([^"]*\)"\(.*"outcome":"\([^"]*\)"\)\{0,1\}.*/\2=\4/p' "$1" \
    | sed 's/=$//' | paste -sd' ' -
}

run in_line "$E2E_TMP/in_line.txt"
expect_eq "Wumpus in line" "smell=0 shootFwd scream moveFwd moveFwd climb" "$(records "$E2E_TMP/in_line.jsonl")"
grep -q '"outcome":"failed"' "$E2E_TMP/in_line.jsonl" && fail "in_line: an action failed"
grep -q '"kind":"end".*"status":"final"' "$E2E_TMP/in_line.jsonl" || fail "in_line: no final end"
grep -q 'wumpus: action 2: shootFwd -> 1' "$E2E_TMP/in_line.log" || fail "in_line: shootFwd did not answer 1"

run pit_ahead "$E2E_TMP/pit_ahead.txt"
expect_eq "pit ahead" "smell=0 shootFwd moveFwd climb" "$(records "$E2E_TMP/pit_ahead.jsonl")"
grep -q '"outcome":"failed"' "$E2E_TMP/pit_ahead.jsonl" && fail "pit_ahead: an action failed"
grep -q 'action 3: moveFwd -> 1' "$E2E_TMP/pit_ahead.log" || fail "pit_ahead: moveFwd into the pit did not answer 1"
grep -q 'action 4: climb -> ok' "$E2E_TMP/pit_ahead.log" || fail "pit_ahead: climbing dead did not answer ok"
grep -q '"kind":"end".*"status":"final"' "$E2E_TMP/pit_ahead.jsonl" || fail "pit_ahead: no final end"

# The standard name alone: the legacy layer starts our device with the
# world of wumpus_config/5 and the legacy rules.
(cd "$dir" && timeout 60 "$INDIGOLOGD" main_swi.pl --controller 1 --trace "$E2E_TMP/std.jsonl" \
   </dev/null >"$E2E_TMP/std.out" 2>"$E2E_TMP/std.log") || fail "standard: exit $?"
grep -q 'indigolog-wumpus host=127.0.0.1 port=[0-9]* size=4 ppits=10 nogolds=1 .*rules=legacy' "$E2E_TMP/std.log" \
  || fail "standard: not started with the legacy rules ($(grep -m1 starting "$E2E_TMP/std.log"))"
first=$(records "$E2E_TMP/std.jsonl" | cut -d' ' -f1-2)
case "$first" in "smell=0 shootFwd"|"smell=1 shootFwd") ;; *) fail "standard: began $first" ;; esac
pass "Wumpus device with the legacy rules"
