#!/usr/bin/env bash
# Controller 4 senses each call button with look(N): outcomes come from the
# internal device's --sensing script; without one each sensing action fails
# with a message naming it, and failed(A) and abort enter the history (this
# controller has no system interrupts, so it goes on without the readings).
source "$(dirname "$0")/../lib/common.sh"

script="$E2E_TMP/outcomes.txt"
for n in 1 2 3 4 5 6; do
  if [ "$n" = 4 ]; then echo "look($n) on"; else echo "look($n) off"; fi
done > "$script"
trace="$E2E_TMP/trace.jsonl"
"$INDIGOLOGD" domains/elevator/elevator.pl --controller 4 --sensing "$script" \
  --trace "$trace" 2>"$E2E_TMP/log" || fail "exit $? (log: $(cat "$E2E_TMP/log"))"
actions=$(trace_terms action "$trace")
case "$actions" in
  look\(1\)*) ;;
  *) fail "expected to start by sensing look(1), got [$actions]" ;;
esac
grep -q '"term":"look(4)","device":"internal","n":[0-9]*,"outcome":"on"' "$trace" \
  || fail "look(4) outcome not traced"
echo "$actions" | grep -q 'off(4)' || fail "the sensed call at floor 4 was not served: [$actions]"

set +e
"$INDIGOLOGD" domains/elevator/elevator.pl --controller 4 --trace "$E2E_TMP/t2" 2>"$E2E_TMP/log2"
code=$?
set -e
expect_eq "exit code without outcomes" 0 "$code"
grep -q 'no sensing outcome for look(1)' "$E2E_TMP/log2" || fail "no clear message naming the action"
grep -q '"kind":"exog","term":"failed(look(1))","source":"internal"' "$E2E_TMP/t2" \
  || fail "failed(look(1)) not in the trace"
grep -q '"kind":"exog","term":"abort","source":"internal"' "$E2E_TMP/t2" || fail "abort not in the trace"
pass "sensing controller"
