#!/usr/bin/env bash
# A run that cannot go on says why, on stderr and in the trace's `end` record
# (`reason`): the blocked element as written and the cause naming the
# offending name — for each mistake of the coffee domain, made on purpose.
source "$(dirname "$0")/../lib/common.sh"
source "$(dirname "$0")/lib/mistakes.sh"

expect_reason() {  # MISTAKE PATTERN
  local file trace="$E2E_TMP/$1.jsonl" err="$E2E_TMP/$1.err" rc=0
  file=$(mistake "$1")
  timeout 60 "$INDIGOLOGD" "$file" --trace "$trace" 2>"$err" || rc=$?
  # failed (1); a term the transition system does not know may be a fault (3)
  [ "$rc" = 1 ] || [ "$rc" = 3 ] || fail "$1: exit $rc ($(cat "$err"))"
  grep -qE "ERROR cycle: .*$2" "$err" || fail "$1: stderr does not say [$2]: $(grep -v Warning "$err")"
  tail -1 "$trace" | grep -q '"kind":"end"' || fail "$1: no end record: $(tail -1 "$trace")"
  tail -1 "$trace" | grep -qE "\"reason\":\"[^\"]*$2" || fail "$1: end record has no reason [$2]: $(tail -1 "$trace")"
  tail -1 "$trace" | grep -q 'follow(' && fail "$1: internal wrapper in the reason"
  return 0
}
expect_reason typo      "giv\(ann\) is neither an action .*did you mean give/1\?"
expect_reason no_poss   "blocked at pick: pick has no precondition: no poss/2 clause for pick/0"
expect_reason no_prim   "pick is not declared as an action: no prim_action/1 clause for pick/0"
expect_reason pos       "no poss/2 clause for pick/0 \(pos/2 is defined: did you mean poss/2\?\)"
expect_reason no_fluent "delivered\(ann\) is not declared as a fluent"

# A false precondition: the condition and the fluent values it read.
rc=0; "$INDIGOLOGD" "$COFFEE" --program '[go(office(bob)), pick]' --trace "$E2E_TMP/poss.jsonl" \
  2>"$E2E_TMP/poss.err" || rc=$?
expect_eq "exit of a false precondition" 1 "$rc"
grep -q 'precondition of pick is false now: poss(pick, and(loc=kitchen,neg(holding))), where loc = office(bob), holding = false' \
  "$E2E_TMP/poss.err" || fail "false precondition: $(cat "$E2E_TMP/poss.err")"

# Inside a search: the program as written, not the search's internal form.
rc=0; "$INDIGOLOGD" "$COFFEE" --program '[search([pick, go(office(ann))]), giv(ann)]' \
  --trace "$E2E_TMP/search.jsonl" 2>"$E2E_TMP/search.err" || rc=$?
[ "$rc" = 1 ] || [ "$rc" = 3 ] || fail "search: exit $rc"
tail -1 "$E2E_TMP/search.jsonl" | grep -q '"reason":"[^"]*blocked at giv(ann)' \
  || fail "search: $(tail -1 "$E2E_TMP/search.jsonl")"

# An interrupt loop nothing ends.
rc=0; "$INDIGOLOGD" "$COFFEE" --program 'interrupt(holding, give(ann))' 2>"$E2E_TMP/loop.err" || rc=$?
expect_eq "exit of an interrupt loop" 1 "$rc"
grep -q "interrupt loop is not final.*stop_interrupts" "$E2E_TMP/loop.err" || fail "loop: $(cat "$E2E_TMP/loop.err")"

# A runtime fault's end record carries its message.
rc=0; "$INDIGOLOGD" "$COFFEE" --program '[pick, ?(delivered(ann))]' --trace "$E2E_TMP/fault.jsonl" \
  2>"$E2E_TMP/fault.err" || rc=$?
expect_eq "exit of a fault" 3 "$rc"
tail -1 "$E2E_TMP/fault.jsonl" | grep -q '"status":"error".*"reason":"[^"]*delivered/1' \
  || fail "fault: $(tail -1 "$E2E_TMP/fault.jsonl")"
pass "failed runs say why"
