#!/usr/bin/env bash
# A trace that cannot be written ends the run with an error naming the trace
# and exit 3: /dev/full (ENOSPC at the first flush), and stdout piped into
# `head -1` (EPIPE once head has gone; SIGPIPE must not kill the daemon).
source "$(dirname "$0")/lib/lifecycle.sh"

code=0
timeout 20 "$INDIGOLOGD" "$DOMAIN" --program 'count(50)' --trace /dev/full >"$E2E_TMP/out" 2>"$LOG" || code=$?
expect_eq "exit status with --trace /dev/full" 3 "$code"
grep -q 'ERROR trace: cannot write the trace /dev/full: No space left on device' "$LOG" \
  || fail "no error naming /dev/full"
grep -q 'run ended: halted after [0-9]* domain actions' "$LOG" || fail "the run did not end at the trace error"
if grep -q 'action 50:' "$LOG"; then fail "the run went on after the trace error"; fi

# A long run to stdout read by head -1: head exits after the first record.
set +o pipefail
first=$( { timeout 30 "$INDIGOLOGD" "$DOMAIN" --program 'count(100000)' --trace - 2>"$LOG"; echo "$?" >"$E2E_TMP/code"; } | head -1)
set -o pipefail
expect_eq "exit status when stdout is closed" 3 "$(cat "$E2E_TMP/code")"
case "$first" in
  '{"seq":1,'*) ;;
  *) fail "head did not get the first record: [$first]" ;;
esac
grep -q 'ERROR trace: cannot write the trace stdout: Broken pipe' "$LOG" || fail "no error naming stdout"
pass "an unwritable trace ends the run with exit 3"
