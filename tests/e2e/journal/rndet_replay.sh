#!/usr/bin/env bash
# Issue 15: random choices are replayed as they were made. A program of 30
# rndet(left(count), right(count)) steps is SIGKILLed at random moments and
# resumed: each replay re-derives every recorded step (a different choice
# would be refused as a journal that does not match), and the device's log
# shows one action per count, in order, left or right as first chosen.
source "$(dirname "$0")/lib/journal.sh"

prog='[while(count < 30, rndet(left(count), right(count))), debug_exec]'
tag=rnd
for i in $(seq 4); do
  start_run "$tag" 0.02 --program "$prog"
  # Once this start has executed some actions of its own: then at random.
  for _ in $(seq 400); do
    n=$(grep -c '' "$E2E_TMP/$tag.device" 2>/dev/null || true)
    [ "${n:-0}" -ge $((i * 5)) ] && break
    sleep 0.02
  done
  sleep "$(awk -v r=$RANDOM 'BEGIN { printf "%.3f", (r % 200) / 1000 }')"
  kill_run "$tag"
done
start_run "$tag" 0 --program "$prog"
finish_run "$tag"
[ "$EXIT" -eq 0 ] || fail "the resumed run exited $EXIT (log: $(grep -i 'journal\|error' "$E2E_TMP/$tag.log" | tail -10))"
got=$(sed 's/^\(left\|right\)(\([0-9]*\))$/\2/' "$E2E_TMP/$tag.device" | paste -sd' ')
expect_eq "counts executed" "$(seq 0 29 | paste -sd' ')" "$got"
grep -q 'left(' "$E2E_TMP/$tag.device" && grep -q 'right(' "$E2E_TMP/$tag.device" ||
  fail "30 random choices all alike: $(paste -sd' ' "$E2E_TMP/$tag.device")"
grep -q 'does not match' "$E2E_TMP/$tag.log" && fail "a replay chose otherwise: $(grep 'does not match' "$E2E_TMP/$tag.log")"
pass "rndet: the resumed runs replayed every random choice"
