#!/usr/bin/env bash
# Issue 15, compaction: a run of 4000 internal actions (tick) with a snapshot
# every 300 journal records. While it runs, the journal never holds more
# than a few hundred records (a journal that kept the run would have 8000);
# SIGKILLed at random moments and resumed, each resume starts from the last
# snapshot and replays only what followed, and the run ends final with
# count = 4000, as one run without a crash would.
source "$(dirname "$0")/lib/journal.sh"

j="$E2E_TMP/compact.journal"
prog='[while(count < 4000, tick), debug_exec]'
run_internal() {  # TRACE
  "$INDIGOLOGD" "$DOMAIN" --program "$prog" --route 'tick=internal' --journal "$j" --resume \
      --journal-compact 300 --trace "$1" 2>>"$E2E_TMP/compact.log" </dev/null &
  DAEMON_PID=$!
}
most=0
for i in 1 2 3; do
  run_internal "$E2E_TMP/k$i.trace"
  # Once this start is live (past loading and its replay) and has gone past
  # a few compactions of its own: then at random.
  for _ in $(seq 400); do
    live=$(grep -c 'yet: a new run\|replay done' "$E2E_TMP/compact.log" 2>/dev/null || true)
    step=$( (grep -o '"step":[0-9]*' "$j" 2>/dev/null || true) | tail -1 | cut -d: -f2)
    [ "${live:-0}" -ge "$i" ] && [ "${step:-0}" -gt $((i * 900)) ] && break
    sleep 0.01
  done
  for _ in $(seq $((RANDOM % 10))); do
    lines=$(grep -c '' "$j" 2>/dev/null || echo 0)
    [ "$lines" -gt "$most" ] && most=$lines
    sleep 0.01
  done
  kill -9 "$DAEMON_PID" 2>/dev/null || true
  wait "$DAEMON_PID" 2>/dev/null || true
  lines=$(grep -c '' "$j")
  [ "$lines" -gt "$most" ] && most=$lines
done
run_internal "$E2E_TMP/last.trace"
wait_end
grep -q '"fluents":{[^}]*"count":"4000"' "$E2E_TMP/last.trace" ||
  fail "count is not 4000: $(grep '"kind":"debug"' "$E2E_TMP/last.trace" | head -c 300) (log: $(grep journal "$E2E_TMP/compact.log" | tail -8))"
restored=$(grep -c 'restored the snapshot of step' "$E2E_TMP/compact.log" || true)
[ "$restored" -ge 3 ] || fail "only $restored of 4 starts restored a snapshot: $(grep journal "$E2E_TMP/compact.log" | tail -8)"
[ "$most" -le 700 ] || fail "the journal held $most records at once with --journal-compact 300"
final_lines=$(grep -c '' "$j")
[ "$final_lines" -le 700 ] || fail "the journal holds $final_lines records at the end"
grep -q '"kind":"snapshot"' "$j" || fail "no snapshot in the journal: $(head -c 300 "$j")"
echo "journal at most $most records while running, $final_lines at the end; $restored resumes from a snapshot"
pass "compaction: 4000 internal actions, SIGKILL x3, resumed from snapshots, count = 4000"
