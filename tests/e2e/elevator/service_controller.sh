#!/usr/bin/env bash
# The README's nc example: controller 6 serves, parks, then waits for
# exogenous actions typed into nc; a call from floor 6 is served, and
# `halt` ends the run cleanly.
source "$(dirname "$0")/../lib/common.sh"

trace="$E2E_TMP/trace.jsonl"
"$INDIGOLOGD" domains/elevator/elevator.pl --controller 6 --exog-port 0 --trace "$trace" \
  2>"$E2E_TMP/log" &
pid=$!
port=""
for _ in $(seq 100); do
  port=$(grep -o 'exogenous port listening on 127.0.0.1:[0-9]*' "$E2E_TMP/log" | sed 's/.*://' || true)
  [ -n "$port" ] && break
  sleep 0.05
done
[ -n "$port" ] || { kill $pid; fail "no exogenous port logged: $(cat "$E2E_TMP/log")"; }
for _ in $(seq 100); do grep -q '"kind":"system","term":"wait"' "$trace" 2>/dev/null && break; sleep 0.05; done
grep -q '"kind":"system","term":"wait"' "$trace" || { kill $pid; fail "the agent never waited: $(cat "$E2E_TMP/log")"; }
reply=$(printf 'on(6).\n' | nc -q 1 127.0.0.1 "$port")
expect_eq "reply to on(6)" "ok on(6)" "$reply"
for _ in $(seq 100); do [ "$(grep -c '"kind":"system","term":"wait"' "$trace")" -ge 2 ] && break; sleep 0.05; done
reply=$(printf 'halt\n' | nc -q 1 127.0.0.1 "$port")
expect_eq "reply to halt" "ok halt" "$reply"
wait $pid || fail "exit status $?"
actions=$(trace_terms action "$trace")
expect_eq "actions" \
  "down open off(2) close up up up open off(5) close down down down down up up up up up open off(6) close down down down down down" \
  "$actions"
grep -q '"kind":"end".*"status":"final"' "$trace" || fail "no final end: $(tail -1 "$trace")"
pass "elevator as a service, driven with nc"
