#!/usr/bin/env bash
# A 2002-2015 main file that asks for a standard device needing hardware
# (`rcx`, the Lego RCX) runs with indigologd's simulator standing in for it
# (it says so), and its actions are routed by the old EM's rule: the first
# how_to_execute/3 clause whose device runs (open: `internet` is not
# started, the `rcx` clause after it is taken), else the simulator
# (close, off(N)). Fixture: tests/legacy/devices/gen2002/Examples/StandIn.
source "$(dirname "$0")/../lib/common.sh"

cd tests/legacy/devices/gen2002/Examples/StandIn
trace="$E2E_TMP/trace.jsonl"
timeout 60 "$INDIGOLOGD" main_swi.pl --controller 1 --trace "$trace" </dev/null \
  >"$E2E_TMP/out" 2>"$E2E_TMP/log" || fail "exit $? (log: $(tail -20 "$E2E_TMP/log"))"
grep -q 'indigolog-simulator host=127.0.0.1 port=[0-9]* stand_in=rcx name=rcx' "$E2E_TMP/log" \
  || fail "rcx not stood in for ($(grep -m3 starting "$E2E_TMP/log"))"
grep -q 'the real device rcx is not available here' "$E2E_TMP/log" || fail "the stand-in did not say so"
routes=$(sed -n 's/.*"kind":"action","term":"\([^"]*\)","device":"\([^"]*\)".*/\1@\2/p' "$trace" | paste -sd' ')
expect_eq "routes" \
  "down@rcx open@rcx off(2)@simulator close@simulator up@rcx up@rcx up@rcx open@rcx off(5)@simulator close@simulator down@rcx down@rcx down@rcx down@rcx open@rcx" \
  "$routes"
grep -q 'rcx: action [0-9]*: 12' "$E2E_TMP/out" "$E2E_TMP/log" || fail "open not sent to rcx as its code 12"
grep -q '"kind":"end".*"status":"final"' "$trace" || fail "no final end"
pass "stand-in for rcx and the old routing rule"
