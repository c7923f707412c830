#!/usr/bin/env bash
# The elevator application's main file runs every action on the building
# simulator (indigolog-elevator), which answers look(N) with its own lit
# buttons (2 and 4): the agent serves exactly those and parks.
source "$(dirname "$0")/../lib/common.sh"

trace="$E2E_TMP/trace.jsonl"
"$INDIGOLOGD" domains/elevator/main_swi.pl --controller 4 --trace "$trace" 2>"$E2E_TMP/log" \
  || fail "exit $? (log: $(cat "$E2E_TMP/log"))"
expect_eq "actions" \
  "look(1) look(2) down open off(2) close look(3) look(4) up up open off(4) close look(5) look(6) down down down open" \
  "$(trace_terms action "$trace")"
grep -q '"term":"look(4)","device":"elevator","n":8,"outcome":"on"' "$trace" || fail "look(4) not sensed on the device"
grep -q '"kind":"device","term":"elevator","event":"connected"' "$trace" || fail "device not connected"
pass "elevator main file against the building simulator"
