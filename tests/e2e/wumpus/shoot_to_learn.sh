#!/usr/bin/env bash
# The Wumpus agent against the real device with a stench at the entrance:
# it shoots right, the Wumpus screams (an exogenous event from the device,
# in the trace), and the agent goes on to take the gold and climb out.
source "$(dirname "$0")/../lib/common.sh"

trace="$E2E_TMP/trace.jsonl"
result="$E2E_TMP/result"
timeout 120 "$INDIGOLOGD" domains/wumpus/main.pl --trace "$trace" \
  --device "wumpus=$BUILD_DIR/indigolog-wumpus world=tests/e2e/wumpus/worlds/stench_start.txt quiet=1 result=$result" \
  2>"$E2E_TMP/log" || fail "exit $? (log: $(tail -20 "$E2E_TMP/log"))"

actions=$(trace_terms action "$trace")
expect_eq "first actions" "enter senseGold smell senseBreeze shootFwd" "$(cut -d' ' -f1-5 <<<"$actions")"
expect_eq "exogenous" "scream" "$(trace_terms exog "$trace")"
case " $actions " in *" pickGold "*) ;; *) fail "no pickGold in: $actions" ;; esac
[ "${actions##* }" = climb ] || fail "last action is not climb: $actions"
for _ in $(seq 50); do [ -s "$result" ] && break; sleep 0.1; done
grep -q '^wumpus result: .* gold=1 alive=1 climbed=1 ' "$result" || fail "result: $(cat "$result" 2>/dev/null)"
pass "wumpus: shot the Wumpus it could not locate, gold taken, out alive"
