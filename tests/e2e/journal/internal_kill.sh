#!/usr/bin/env bash
# Issue 15: actions of the internal device are journaled in batches (nothing
# leaves the daemon); SIGKILLed at random moments and resumed, a run of
# 5000 of them still ends final with count = 5000: what a crash lost is
# done again, what was journaled is replayed, nothing twice.
source "$(dirname "$0")/lib/journal.sh"

j="$E2E_TMP/internal.journal"
prog='[while(count < 5000, step(count)), debug_exec]'
run_internal() {  # TRACE
  "$INDIGOLOGD" "$DOMAIN" --program "$prog" --route 'step(_)=internal' --journal "$j" --resume \
      --trace "$1" 2>>"$E2E_TMP/internal.log" </dev/null &
  DAEMON_PID=$!
}
for i in 1 2 3; do
  run_internal "$E2E_TMP/k$i.trace"
  # Once it is acting (past loading, whatever the machine's load): then at random.
  for _ in $(seq 400); do
    n=$(grep -c '"kind":"action"' "$j" 2>/dev/null || true)
    [ "${n:-0}" -gt $((i * 200)) ] && break
    sleep 0.02
  done
  sleep "$(awk -v r=$RANDOM 'BEGIN { printf "%.3f", (r % 500) / 1000 }')"
  kill -9 "$DAEMON_PID" 2>/dev/null || true
  wait "$DAEMON_PID" 2>/dev/null || true
done
run_internal "$E2E_TMP/last.trace"
wait_end
grep -q '"fluents":{[^}]*"count":"5000"' "$E2E_TMP/last.trace" || fail "count is not 5000: $(grep '"kind":"debug"' "$E2E_TMP/last.trace" | head -c 300) (log: $(grep journal "$E2E_TMP/internal.log" | tail -8))"
grep -c 'resuming from' "$E2E_TMP/internal.log" | grep -q '[1-9]' || fail "no run was resumed: $(tail -5 "$E2E_TMP/internal.log")"
pass "internal actions: SIGKILL x3, --resume, count = 5000"
