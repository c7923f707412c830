#!/usr/bin/env bash
# Small usage errors say what is wrong: an unknown option is named (with the
# closest one), a --program that is a bare variable is exit 2, and --help
# lists the exit codes and the exogenous port's requests.
source "$(dirname "$0")/../lib/common.sh"
source "$(dirname "$0")/lib/mistakes.sh"

rc=0; "$INDIGOLOGD" "$COFFEE" --contrller one >"$E2E_TMP/out" 2>"$E2E_TMP/err" || rc=$?
expect_eq "exit of an unknown option" 2 "$rc"
grep -q "unknown option --contrller (did you mean --controller?)" "$E2E_TMP/err" || fail "$(cat "$E2E_TMP/err")"
grep -q "File does not exist" "$E2E_TMP/err" && fail "still blames a file: $(cat "$E2E_TMP/err")"

rc=0; "$INDIGOLOGD" "$COFFEE" --program X >"$E2E_TMP/out" 2>"$E2E_TMP/err" || rc=$?
expect_eq "exit of --program X" 2 "$rc"
grep -q "a variable is no program" "$E2E_TMP/err" || fail "$(cat "$E2E_TMP/err")"

"$INDIGOLOGD" --help >"$E2E_TMP/help" || fail "--help: exit $?"
grep -q "Exit codes: 0 .* 1 .* 2 .* 3 runtime fault" "$E2E_TMP/help" || fail "no exit codes in --help"
grep -q "request: halt, abort, pause, resume, debug, status" "$E2E_TMP/help" || fail "no port requests in --help"
grep -q -- "--check" "$E2E_TMP/help" || fail "no --check in --help"
"$INDIGOLOGD" --version >/dev/null || fail "--version: exit $?"
pass "usage errors named"
