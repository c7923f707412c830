#!/usr/bin/env bash
# A 2002-2015 possible-values application (Examples/Vault, loads
# ../../Eval/eval_know and ../../lib/alpha_star like the Wumpus agent):
# the robot does not know which of three rooms holds the gold; its look
# outcomes (from the simulator) settle or reject rooms, and its walks are
# the paths our lib/alpha_star finds. Exact action traces.
source "$(dirname "$0")/../lib/common.sh"

main=tests/legacy/gen2002/Examples/Vault/main_swi.pl

run() {  # NAME OUTCOMES...
  local name=$1; shift
  printf 'look %s\n' "$@" >"$E2E_TMP/$name.txt"
  "$INDIGOLOGD" "$main" --controller 1 --device "simulator=$BUILD_DIR/indigolog-simulator script=$E2E_TMP/$name.txt" \
    --trace "$E2E_TMP/$name.jsonl" >"$E2E_TMP/$name.out" 2>"$E2E_TMP/$name.log" </dev/null \
    || fail "$name: exit $? (log: $(cat "$E2E_TMP/$name.log"))"
  grep -q '"kind":"end","term":"\[\]","status":"final"' "$E2E_TMP/$name.jsonl" || fail "$name: end"
}

# Not in 3#1, found in 1#3: picked there, carried home.
run found 0 1
expect_eq "found in 1#3" \
  "move(east) move(east) look move(north) move(north) move(west) move(west) look pick move(south) move(south)" \
  "$(trace_terms action "$E2E_TMP/found.jsonl")"

# Not in 3#1 nor 1#3: it must be in 3#3, known without looking there.
run eliminated 0 0
expect_eq "known to be in 3#3" \
  "move(east) move(east) look move(north) move(north) move(west) move(west) look move(east) move(east) pick move(west) move(west) move(south) move(south)" \
  "$(trace_terms action "$E2E_TMP/eliminated.jsonl")"
grep -q "projector is not available" "$E2E_TMP/found.log" && fail "know projector not selected"
pass "2002-2015 possible-values vault tree"
