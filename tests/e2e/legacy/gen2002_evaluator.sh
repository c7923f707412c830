#!/usr/bin/env bash
# What the legacy evaluators gave 2002-2015 applications in `user`, run
# unchanged through the daemon and the standard simulator device: our
# fixtures tests/legacy/gen2002/Examples/EvalLang (evalbat: domain/2,
# getdomain/2, now/1 + holds/2 from a Prolog predicate, currently/2,
# library(libgraph), a fluent with no initial value) and KnowLang
# (eval_know: rejects/5 laws on the value they reject, holds/2 as
# "possibly true"). The expected action sequences are those the legacy
# 2002-2015 system itself executes on the same files.
source "$(dirname "$0")/../lib/common.sh"

simulator="$BUILD_DIR/indigolog-simulator"

run() {  # NAME APP CONTROLLER [ARGS...]
  local name=$1 app=$2 ctl=$3; shift 3
  timeout 60 "$INDIGOLOGD" "tests/legacy/gen2002/Examples/$app/main_swi.pl" --controller "$ctl" \
    --trace "$E2E_TMP/$name.jsonl" "$@" </dev/null >"$E2E_TMP/$name.out" 2>"$E2E_TMP/$name.log" \
    || fail "$name: exit $? (log: $(cat "$E2E_TMP/$name.log"))"
}

run bat1 EvalLang 1
expect_eq "EvalLang controller 1 actions" \
  "note(floors([1,2,3,4])) note(first_above(3)) note(initially(1)) up up note(now_at(3)) note(seen_closed) open note(seen_open) close note(path([a,d])) note(path([a,b,c])) goto(b) note(no_edge_to(b)) note(done)" \
  "$(trace_terms action "$E2E_TMP/bat1.jsonl")"
grep -q '"kind":"end","term":"\[\]","status":"final"' "$E2E_TMP/bat1.jsonl" || fail "EvalLang 1 end: $(tail -1 "$E2E_TMP/bat1.jsonl")"
# The missing initial value is reported once, as a warning, not an error.
expect_eq "one warning for door_open" "1" "$(grep -c 'fluent door_open has no value' "$E2E_TMP/bat1.log")"

run bat2 EvalLang 2
expect_eq "EvalLang controller 2 actions" "note(was_closed) up up down note(done)" \
  "$(trace_terms action "$E2E_TMP/bat2.jsonl")"

script="$E2E_TMP/smell.txt"
printf 'smell 1\nsmell 0\n' >"$script"
run know1 KnowLang 1 --device "simulator=$simulator script=$script"
expect_eq "KnowLang controller 1 actions" \
  "note(initially([1,3,4,5])) smell note(possible([1,3])) right right smell note(possible([1])) note(found(1))" \
  "$(trace_terms action "$E2E_TMP/know1.jsonl")"
grep -q '"kind":"end","term":"\[\]","status":"final"' "$E2E_TMP/know1.jsonl" || fail "KnowLang 1 end: $(tail -1 "$E2E_TMP/know1.jsonl")"
pass "2002-2015 evaluator predicates"
