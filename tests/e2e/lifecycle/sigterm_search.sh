#!/usr/bin/env bash
# SIGTERM while the agent is deep in a search that would run for hours:
# the step is aborted, the run ends at once with an end record (halted,
# reason SIGTERM) and exit 0; the device is terminated and gone.
source "$(dirname "$0")/lib/lifecycle.sh"

# The limit the brief sets (1 s), wider under the sanitizers (slower code).
limit_ms=${LIFECYCLE_STOP_LIMIT_MS:-1000}
main=$(with_device_main)
pidfile="$E2E_TMP/sim.pid"
"$INDIGOLOGD" "$main" --program think --trace "$TRACE" \
  --device "sim=$BUILD_DIR/indigolog-simulator pidfile=$pidfile" >"$E2E_TMP/out" 2>"$LOG" &
daemon=$!
wait_for 20 "the first action" grep -q '"kind":"action","term":"tick"' "$TRACE"
sleep 0.5   # well into the search
alive "$daemon" || fail "the daemon ended before the signal"
start=$(date +%s%N)
kill -TERM "$daemon"
wait_exit "$daemon" 20; code=$EXIT_CODE
elapsed_ms=$(( ($(date +%s%N) - start) / 1000000 ))
echo "SIGTERM to exit: ${elapsed_ms} ms"
expect_eq "exit status after SIGTERM" 0 "$code"
[ "$elapsed_ms" -le "$limit_ms" ] || fail "the run took ${elapsed_ms} ms to end after SIGTERM (limit ${limit_ms} ms)"
expect_eq "end status" halted "$(end_field status)"
expect_eq "end reason" SIGTERM "$(end_field reason)"
expect_eq "history length" 1 "$(end_field history_length)"
expect_well_formed_trace
wait_for 5 "the simulator to be gone" not_alive "$(cat "$pidfile")"
pass "SIGTERM during a long search"
