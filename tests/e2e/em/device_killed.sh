#!/usr/bin/env bash
# A device killed (kill -9) in the middle of an action: the action fails,
# the death is logged and traced, later actions for it fail fast, and the
# daemon keeps running to the end of the program.
source "$(dirname "$0")/../lib/common.sh"

pidfile="$E2E_TMP/sim.pid"
trace="$E2E_TMP/trace.jsonl"
cat > "$E2E_TMP/main.pl" <<PL
:- consult('$SOURCE_DIR/domains/elevator/elevator').
how_to_execute(A, sim, A).
PL
"$INDIGOLOGD" "$E2E_TMP/main.pl" --trace "$trace" --action-timeout 20 \
  --device "sim=$BUILD_DIR/indigolog-simulator delay_ms=400 pidfile=$pidfile" 2>"$E2E_TMP/log" &
daemon=$!
for _ in $(seq 100); do [ -s "$pidfile" ] && grep -q '"kind":"device".*"connected"' "$trace" 2>/dev/null && break; sleep 0.05; done
[ -s "$pidfile" ] || fail "the simulator did not start (log: $(cat "$E2E_TMP/log"))"
sleep 0.6   # the first action (400 ms) is done, the second is in flight
kill -9 "$(cat "$pidfile")"
start=$(date +%s%N)
wait "$daemon" || fail "daemon exit $? (log: $(cat "$E2E_TMP/log"))"
elapsed_ms=$(( ($(date +%s%N) - start) / 1000000 ))
[ "$elapsed_ms" -lt 5000 ] || fail "the rest of the run took ${elapsed_ms} ms: later actions did not fail fast"

grep -q '"kind":"device","term":"sim".*"event":"died"' "$trace" || fail "death not traced"
grep -q 'device sim died' "$E2E_TMP/log" || fail "death not logged"
grep -q 'failed(' "$trace" || fail "no failed(A) in the history (trace: $(cat "$trace"))"
grep -q '"kind":"end"' "$trace" || fail "the run did not end cleanly"
pass "device killed mid-action"
