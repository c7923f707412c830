#!/usr/bin/env bash
# A 2002-2015 Wumpus main file (eval_know, the standard virtual_wumpus
# device manager with the world of wumpus_config/5) runs unchanged: the
# device gets the configured world, and in a random world the agent never
# walks into danger and ends the game by climbing out.
source "$(dirname "$0")/../lib/common.sh"

for run in 1 2 3; do
  trace="$E2E_TMP/trace$run.jsonl"
  "$INDIGOLOGD" tests/legacy/gen2002/Examples/Wumpus/main_swi.pl --trace "$trace" \
    2>"$E2E_TMP/log$run" </dev/null || fail "run $run: exit $? ($(tail -5 "$E2E_TMP/log$run"))"
  grep -q 'indigolog-wumpus host=127.0.0.1 port=[0-9]* size=6 ppits=10 nogolds=1' "$E2E_TMP/log$run" \
    || fail "run $run: the device was not given the configured world"
  grep -q '"outcome":"failed"' "$trace" && fail "run $run: an action failed (the agent died?)"
  last=$(trace_terms action "$trace" | awk '{print $NF}')
  expect_eq "run $run: last action" climb "$last"
  grep -q '"kind":"end".*"status":"final"' "$trace" || fail "run $run: no final end"
done
pass "2002-2015 Wumpus main file with virtual_wumpus"
