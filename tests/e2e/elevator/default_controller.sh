#!/usr/bin/env bash
# The README's example: the elevator agent with the embedded default device
# serves the lit floors and parks, and the trace records every action.
source "$(dirname "$0")/../lib/common.sh"

trace="$E2E_TMP/trace.jsonl"
"$INDIGOLOGD" domains/elevator/elevator.pl --trace "$trace" 2>"$E2E_TMP/log" \
  || fail "exit $? (log: $(cat "$E2E_TMP/log"))"

expect_eq "actions" \
  "down open off(2) close up up up open off(5) close down down down down open" \
  "$(trace_terms action "$trace")"
grep -q '"kind":"end","term":"\[\]","status":"final","history_length":15' "$trace" \
  || fail "no final end record: $(tail -1 "$trace")"
# seq numbers are 1..N with no gap (the start record, 15 actions, the end)
seqs=$(sed -n 's/^{"seq":\([0-9]*\),.*/\1/p' "$trace" | paste -sd' ' -)
expect_eq "seq" "$(seq -s' ' 1 17)" "$seqs"
grep -q 'action 15: open \[internal\]' "$E2E_TMP/log" || fail "actions not logged"
pass "default elevator controller"
