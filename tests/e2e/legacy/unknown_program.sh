#!/usr/bin/env bash
# A term that is no construct, no procedure and no action of the domain
# (a misspelt construct here) stops the run with an error naming it, where
# it used to fail its branch silently; the daemon ends as a runtime fault.
source "$(dirname "$0")/../lib/common.sh"

main=tests/legacy/gen2002/Examples/CondPlan/main_swi.pl
simulator="$BUILD_DIR/indigolog-simulator"
printf 'peek true\n' >"$E2E_TMP/sim.txt"
code=0
timeout 30 "$INDIGOLOGD" "$main" --program 'prioritized_interrupts([interrupt(true, serchc(get_in)), interrupt(true, peek)])' \
  --device "simulator=$simulator script=$E2E_TMP/sim.txt" --trace "$E2E_TMP/trace.jsonl" \
  </dev/null >"$E2E_TMP/out" 2>"$E2E_TMP/log" || code=$?
[ "$code" = 3 ] || fail "exit $code, expected 3 (log: $(cat "$E2E_TMP/log"))"
grep -q "program \`serchc(get_in)' does not exist" "$E2E_TMP/log" || fail "error does not name it: $(grep -i error "$E2E_TMP/log")"
expect_eq "no action" "" "$(trace_terms action "$E2E_TMP/trace.jsonl")"
pass "unknown program"
