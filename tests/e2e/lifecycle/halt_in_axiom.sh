#!/usr/bin/env bash
# halt/0 called by the domain (a poss/2 condition) ends the run cleanly: a
# warning in the log, the trace's end record (halted, with the reason and
# the history's length), the device terminated and gone, exit 0. halt(N)
# with N other than 0 exits 1; Prolog's halt reached from a module ends the
# run the same way; halt/0 while loading is a load error (exit 2).
source "$(dirname "$0")/lib/lifecycle.sh"

main=$(with_device_main)
pidfile="$E2E_TMP/sim.pid"
"$INDIGOLOGD" "$main" --program '[tick, tick, stop_now, tick]' --trace "$TRACE" \
  --device "sim=$BUILD_DIR/indigolog-simulator pidfile=$pidfile" >"$E2E_TMP/out" 2>"$LOG" &
daemon=$!
wait_exit "$daemon" 20; code=$EXIT_CODE
expect_eq "exit status after halt/0" 0 "$code"
grep -q 'WARN .*called halt(0): ending the run' "$LOG" || fail "no warning that the domain called halt"
expect_eq "end status" halted "$(end_field status)"
expect_eq "end reason" "halt(0) called by the application" "$(end_field reason)"
expect_eq "history length" 2 "$(end_field history_length)"
expect_eq "actions" "tick tick" "$(trace_terms action "$TRACE")"
grep -q '"kind":"device","term":"sim","event":"terminated"' "$TRACE" \
  || grep -q '"kind":"device","term":"sim","event":"exited"' "$TRACE" \
  || fail "the device's end is not in the trace"
expect_well_formed_trace
[ -s "$pidfile" ] || fail "the simulator did not write its pid"
wait_for 5 "the simulator to be gone" not_alive "$(cat "$pidfile")"

# halt(3): the program ended itself saying it failed.
rm -f "$TRACE"
code=0
timeout 20 "$INDIGOLOGD" "$DOMAIN" --program '[tick, stop_with(3), tick]' --trace "$TRACE" 2>"$LOG" || code=$?
expect_eq "exit status after halt(3)" 1 "$code"
expect_eq "end status after halt(3)" halted "$(end_field status)"
expect_eq "end reason after halt(3)" "halt(3) called by the application" "$(end_field reason)"

# Prolog's own halt, reached from a module: cancelled, the run ends the same way.
rm -f "$TRACE"
code=0
timeout 20 "$INDIGOLOGD" "$DOMAIN" --program '[tick, stop_in_module, tick]' --trace "$TRACE" 2>"$LOG" || code=$?
expect_eq "exit status after a module's halt" 0 "$code"
expect_eq "end status after a module's halt" halted "$(end_field status)"
expect_eq "history length after a module's halt" 1 "$(end_field history_length)"

# While loading there is no run to end: a load error that says so.
printf ':- consult(%s).\n:- halt.\n' "'$DOMAIN'" > "$E2E_TMP/halting_main.pl"
code=0
timeout 20 "$INDIGOLOGD" "$E2E_TMP/halting_main.pl" --trace "$TRACE" >"$E2E_TMP/out" 2>"$LOG" || code=$?
expect_eq "exit status for halt while loading" 2 "$code"
grep -q 'the application called halt(0)' "$LOG" || fail "the load error does not say halt was called"
pass "halt in a domain axiom"
