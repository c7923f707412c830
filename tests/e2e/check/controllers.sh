#!/usr/bin/env bash
# --controller X for a controller the application does not offer is a usage
# error (exit 2) naming the ones it has; --list-controllers prints them;
# --program and --controller exclude each other.
source "$(dirname "$0")/../lib/common.sh"
source "$(dirname "$0")/lib/mistakes.sh"

rc=0; "$INDIGOLOGD" "$COFFEE" --controller three >"$E2E_TMP/out" 2>"$E2E_TMP/err" || rc=$?
expect_eq "exit of an unknown controller" 2 "$rc"
grep -q "controller three: the application has no such controller; it offers: one, all, sense" "$E2E_TMP/err" \
  || fail "unknown controller: $(cat "$E2E_TMP/err")"
grep -q "action 1" "$E2E_TMP/err" && fail "ran with an unknown controller"

"$INDIGOLOGD" "$COFFEE" --list-controllers >"$E2E_TMP/list" 2>"$E2E_TMP/err" || fail "list: exit $?"
expect_eq "controllers" "one all sense" "$(paste -sd' ' "$E2E_TMP/list")"

"$INDIGOLOGD" "$COFFEE" --controller all --trace "$E2E_TMP/trace" 2>"$E2E_TMP/err" \
  || fail "known controller: exit $? ($(cat "$E2E_TMP/err"))"
expect_eq "actions of controller all" "pick go(office(ann)) give(ann)" "$(trace_terms action "$E2E_TMP/trace")"

rc=0; "$INDIGOLOGD" "$COFFEE" --controller one --program '[pick]' >/dev/null 2>"$E2E_TMP/err" || rc=$?
expect_eq "exit of --program with --controller" 2 "$rc"
grep -q "excludes" "$E2E_TMP/err" || fail "no message: $(cat "$E2E_TMP/err")"

# An application with its own main/0 decides itself: any controller goes on.
{ cat "$COFFEE"; printf 'main :- controller(C), writeln(C).\n'; } >"$E2E_TMP/with_main.pl"
"$INDIGOLOGD" "$E2E_TMP/with_main.pl" --controller whatever --program '[]' >/dev/null 2>&1 \
  && fail "--program with --controller accepted"
rc=0; timeout 60 "$INDIGOLOGD" "$E2E_TMP/with_main.pl" --controller whatever >/dev/null 2>"$E2E_TMP/err" || rc=$?
[ "$rc" != 2 ] || fail "a main/0 application refused --controller whatever: $(cat "$E2E_TMP/err")"
pass "controllers"
