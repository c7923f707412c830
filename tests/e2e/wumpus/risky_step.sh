#!/usr/bin/env bash
# The risk-aware Wumpus controller (controller 2) against the real device
# on a world where nothing past the entrance's corner is provably safe: it
# steps onto a frontier square (riskFwd, the device's moveFwd), gets the
# gold and climbs out alive; the safe controller (1) climbs out without it.
source "$(dirname "$0")/../lib/common.sh"

for controller in 1 2; do
  trace="$E2E_TMP/trace-$controller.jsonl"
  result="$E2E_TMP/result-$controller"
  timeout 120 "$INDIGOLOGD" domains/wumpus/main.pl \
    --controller $controller --projector know --trace "$trace" \
    --device "wumpus=$BUILD_DIR/indigolog-wumpus world=tests/e2e/wumpus/worlds/gamble.txt quiet=1 result=$result" \
    2>"$E2E_TMP/log-$controller" || fail "controller $controller: exit $? (log: $(tail -20 "$E2E_TMP/log-$controller"))"
  for _ in $(seq 50); do [ -s "$result" ] && break; sleep 0.1; done
done

safe=$(trace_terms action "$E2E_TMP/trace-1.jsonl")
case " $safe " in *" riskFwd "*|*" pickGold "*) fail "safe controller took a risk or the gold: $safe" ;; esac
grep -q '^wumpus result: .* gold=0 alive=1 climbed=1 ' "$E2E_TMP/result-1" || fail "safe result: $(cat "$E2E_TMP/result-1" 2>/dev/null)"

risky=$(trace_terms action "$E2E_TMP/trace-2.jsonl")
case " $risky " in *" riskFwd "*) ;; *) fail "no riskFwd in: $risky" ;; esac
case " $risky " in *" pickGold "*) ;; *) fail "no pickGold in: $risky" ;; esac
[ "${risky##* }" = climb ] || fail "last action is not climb: $risky"
grep -q '^wumpus result: world=file:tests/e2e/wumpus/worlds/gamble.txt size=8 .* gold=1 alive=1 climbed=1 ' "$E2E_TMP/result-2" \
  || fail "risk result: $(cat "$E2E_TMP/result-2" 2>/dev/null)"
pass "wumpus: safe controller out without gold, risk-aware steps, takes the gold, out alive ($(wc -w <<<"$risky") actions)"
