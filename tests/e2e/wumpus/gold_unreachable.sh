#!/usr/bin/env bash
# The safe Wumpus agent (controller 1) against the real device on a fixed world where nothing
# beyond the entrance's neighbours can be known safe: it climbs out
# without the gold and without dying.
source "$(dirname "$0")/../lib/common.sh"

trace="$E2E_TMP/trace.jsonl"
result="$E2E_TMP/result"
timeout 120 "$INDIGOLOGD" domains/wumpus/main.pl --controller 1 --projector know --trace "$trace" \
  --device "wumpus=$BUILD_DIR/indigolog-wumpus world=tests/e2e/wumpus/worlds/walled.txt quiet=1 result=$result" \
  2>"$E2E_TMP/log" || fail "exit $? (log: $(tail -20 "$E2E_TMP/log"))"

actions=$(trace_terms action "$trace")
case " $actions " in *" pickGold "*) fail "picked gold it cannot reach: $actions" ;; esac
[ "${actions##* }" = climb ] || fail "last action is not climb: $actions"
for _ in $(seq 50); do [ -s "$result" ] && break; sleep 0.1; done
grep -q '^wumpus result: .* gold=0 alive=1 climbed=1 ' "$result" || fail "result: $(cat "$result" 2>/dev/null)"
pass "wumpus: gold unreachable, out alive ($(wc -w <<<"$actions") actions)"
