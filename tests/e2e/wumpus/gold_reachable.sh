#!/usr/bin/env bash
# The Wumpus agent (know projector) against the real device on a fixed
# world where the gold can be reached safely: it gets the gold and climbs
# out alive, and the device's result line says so.
source "$(dirname "$0")/../lib/common.sh"

trace="$E2E_TMP/trace.jsonl"
result="$E2E_TMP/result"
timeout 120 "$INDIGOLOGD" domains/wumpus/main.pl --projector know --trace "$trace" \
  --device "wumpus=$BUILD_DIR/indigolog-wumpus world=tests/e2e/wumpus/worlds/reachable.txt quiet=1 result=$result" \
  2>"$E2E_TMP/log" || fail "exit $? (log: $(tail -20 "$E2E_TMP/log"))"

actions=$(trace_terms action "$trace")
case " $actions " in *" pickGold "*) ;; *) fail "no pickGold in: $actions" ;; esac
[ "${actions##* }" = climb ] || fail "last action is not climb: $actions"
grep -q '"kind":"end".*"status":"final"' "$trace" || fail "no final end record: $(tail -1 "$trace")"
for _ in $(seq 50); do [ -s "$result" ] && break; sleep 0.1; done
grep -q '^wumpus result: world=file:tests/e2e/wumpus/worlds/reachable.txt size=8 .* gold=1 alive=1 climbed=1 ' "$result" \
  || fail "result: $(cat "$result" 2>/dev/null)"
pass "wumpus: gold reachable, taken, out alive ($(wc -w <<<"$actions") actions)"
