#!/usr/bin/env bash
# searchc/2 and branch/1 in a 2002-2015 main file (tests/legacy/gen2002/
# Examples/CondPlan): the conditional plan is found offline, then runs
# online on the simulator device; what peek senses picks the branch.
# Expected actions are those of the 2002-2015 system on the same files
# (peek enter / peek knock enter).
source "$(dirname "$0")/../lib/common.sh"

main=tests/legacy/gen2002/Examples/CondPlan/main_swi.pl
simulator="$BUILD_DIR/indigolog-simulator"
for seen in true false; do
  script="$E2E_TMP/sim_$seen.txt"
  printf 'peek %s\n' "$seen" >"$script"
  trace="$E2E_TMP/$seen.jsonl"
  timeout 30 "$INDIGOLOGD" "$main" --device "simulator=$simulator script=$script" --trace "$trace" \
    </dev/null >"$E2E_TMP/out_$seen" 2>"$E2E_TMP/log_$seen" || fail "$seen: exit $? (log: $(cat "$E2E_TMP/log_$seen"))"
  case $seen in
    true) expected="peek enter" ;;
    false) expected="peek knock enter" ;;
  esac
  expect_eq "door open=$seen" "$expected" "$(trace_terms action "$trace")"
  grep -q "\"term\":\"peek\",\"device\":\"simulator\",\"n\":1,\"outcome\":\"$seen\"" "$trace" || fail "$seen: sensing"
  grep -q '"kind":"end",.*"status":"final"' "$trace" || fail "$seen: end: $(tail -1 "$trace")"
done
pass "searchc plan"
