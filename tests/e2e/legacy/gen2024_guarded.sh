#!/usr/bin/env bash
# A 2024-25 application (our fixture tests/legacy/gen2024/examples/guarded)
# run unchanged: a fluent with no initial value reads false (closed
# world, a warning once), and gexec/2 has the 2024-25 meaning: its guard
# must hold at every step, the first too, so gexec(ready, ...) with ready
# false takes no step and ends. The expected sequences are those the
# 2024-25 system itself executes on the same files.
source "$(dirname "$0")/../lib/common.sh"

dir=tests/legacy/gen2024/examples/guarded
run() {  # NAME CONTROL
  (cd "$dir" && timeout 60 "$INDIGOLOGD" main.pl --controller "$2" --em-port 0 --trace "$E2E_TMP/$1.jsonl" \
     </dev/null >"$E2E_TMP/$1.out" 2>"$E2E_TMP/$1.log")
}

run guard guard || fail "guard: exit $? (log: $(cat "$E2E_TMP/guard.log"))"
expect_eq "guard actions" "say(not_ready) tick tick stop say(count(2))" "$(trace_terms action "$E2E_TMP/guard.jsonl")"
grep -q '"kind":"end","term":"\[\]","status":"final"' "$E2E_TMP/guard.jsonl" || fail "guard end: $(tail -1 "$E2E_TMP/guard.jsonl")"
expect_eq "one warning for ready" "1" "$(grep -c 'fluent ready has no value' "$E2E_TMP/guard.log")"

# neg(ready) holds; the program then fails at its test, as on the 2024-25 system.
status=0; run closed closed || status=$?
expect_eq "closed exit status" "1" "$status"
expect_eq "closed actions" "tick" "$(trace_terms action "$E2E_TMP/closed.jsonl")"
grep -q '"status":"failed"' "$E2E_TMP/closed.jsonl" || fail "closed end: $(tail -1 "$E2E_TMP/closed.jsonl")"
pass "2024-25 closed world and gexec"
