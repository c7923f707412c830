#!/usr/bin/env bash
# indigologd --check finds each mistake of the coffee domain without running
# anything (no action is executed, no trace is written): a message naming the
# offending name, file:line, exit 1; the clean domain exits 0.
source "$(dirname "$0")/../lib/common.sh"
source "$(dirname "$0")/lib/mistakes.sh"

"$INDIGOLOGD" --check "$COFFEE" >"$E2E_TMP/clean.out" 2>"$E2E_TMP/clean.err" \
  || fail "clean domain: exit $? ($(cat "$E2E_TMP/clean.out" "$E2E_TMP/clean.err"))"
grep -q "^no findings$" "$E2E_TMP/clean.out" || fail "clean: $(cat "$E2E_TMP/clean.out")"
grep -q "^controllers offered: one, all, sense$" "$E2E_TMP/clean.out" || fail "controllers: $(cat "$E2E_TMP/clean.out")"

expect_finding() {  # MISTAKE PATTERN
  local file out rc=0
  file=$(mistake "$1")
  out="$E2E_TMP/$1.out"
  "$INDIGOLOGD" --check "$file" >"$out" 2>"$E2E_TMP/$1.err" || rc=$?
  [ "$rc" = 1 ] || fail "$1: exit $rc, expected 1 ($(cat "$out" "$E2E_TMP/$1.err"))"
  grep -qE "$2" "$out" || fail "$1: no finding matching [$2] in: $(cat "$out")"
  grep -q "action 1" "$E2E_TMP/$1.err" && fail "$1: --check ran the program"
  return 0
}
expect_finding typo      "typo\.pl:[0-9]+: in proc main/0: giv\(ann\) is neither an action .*did you mean give/1\?"
expect_finding no_poss   "no_poss\.pl:[0-9]+: action pick has no precondition: no poss/2 clause for pick/0"
expect_finding no_prim   "no_prim\.pl:[0-9]+: in proc main/0: pick is not declared as an action: no prim_action/1 clause for pick/0"
expect_finding pos       "pos\.pl:[0-9]+: pos/2 is not read by indigologd: did you mean poss/2\?"
expect_finding pos       "action pick has no precondition: no poss/2 clause"
expect_finding no_fluent "no_fluent\.pl:[0-9]+: .*delivered\(ann\) is not declared as a fluent"

# A file that does not load: exit 2.
printf 'prim_action(a.\n' >"$E2E_TMP/broken.pl"
rc=0; "$INDIGOLOGD" --check "$E2E_TMP/broken.pl" >/dev/null 2>&1 || rc=$?
expect_eq "exit of a file that does not load" 2 "$rc"
pass "--check finds the five mistakes"
