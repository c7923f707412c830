#!/usr/bin/env bash
# Issue 15: a counting run (40 step(K) actions to a real device process that
# records each one it executes) SIGKILLed at random moments, again and
# again, and started each time with --resume, ends final with every action
# executed exactly once: step(0) .. step(39) in the device's log, none lost,
# none doubled. Over several runs, at least 20 kill points; many land while
# an action is at the device (its outcome not journaled: the journal asks
# the device with the domain's probe, journal_recover/2).
source "$(dirname "$0")/lib/journal.sh"

expected=$(for k in $(seq 0 39); do echo "step($k)"; done)
kills=0
uncertain=0
round=0
deadline=$((SECONDS + 200))
while [ $kills -lt 24 ] && [ $SECONDS -lt $deadline ]; do
  round=$((round + 1))
  tag="r$round"
  # 3 to 6 kills per run, each 0.2 to 1.2 s after the (re)start.
  for _ in $(seq $((3 + RANDOM % 4))); do
    start_run "$tag" 0.02
    sleep "$(awk -v r=$RANDOM 'BEGIN { printf "%.3f", 0.2 + (r % 1000) / 1000 }')"
    kill -0 "$DAEMON_PID" 2>/dev/null || break   # it ended before the kill
    kill_run "$tag"
    kills=$((kills + 1))
  done
  kill -0 "$DAEMON_PID" 2>/dev/null && kill_run "$tag"
  start_run "$tag" 0
  finish_run "$tag"
  [ "$EXIT" -eq 0 ] || fail "$tag: the resumed run exited $EXIT (log: $(tail -20 "$E2E_TMP/$tag.log"))"
  got=$(cat "$E2E_TMP/$tag.device")
  if [ "$got" != "$expected" ]; then
    fail "$tag: the device executed [$(echo "$got" | paste -sd' ')], expected step(0)..step(39) once each (log: $(grep -i 'journal' "$E2E_TMP/$tag.log" | tail -20))"
  fi
  last="$E2E_TMP/$tag.$STARTS.trace"
  grep -q '"kind":"end".*"status":"final"' "$last" || fail "$tag: the last run did not end final: $(tail -2 "$last")"
  grep -q '"fluents":{[^}]*"count":"40"' "$last" || fail "$tag: count is not 40 at the end: $(grep debug "$last")"
  uncertain=$((uncertain + $(cat "$E2E_TMP/$tag".*.trace | grep -c '"kind":"uncertain"' || true)))
done
[ $kills -ge 20 ] || fail "only $kills kill points in the time allowed"
if [ -n "${JOURNAL_ARGS:-}" ]; then
  # Compacted (count_kill_compacted.sh): resumes started from snapshots.
  from_snapshot=$(cat "$E2E_TMP"/r*.log | grep -c 'restored the snapshot of step' || true)
  [ "$from_snapshot" -ge 3 ] || fail "only $from_snapshot resumes started from a snapshot with $JOURNAL_ARGS"
  echo "$from_snapshot resumes started from a snapshot"
fi
echo "$round runs, $kills SIGKILLs, $uncertain uncertain actions resolved"
pass "SIGKILL at $kills random moments, --resume: every action executed exactly once"
