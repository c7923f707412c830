#!/usr/bin/env bash
# Issue 15: every event the exogenous port answered `ok` before a SIGKILL
# is served after --resume. Per start one note(I) is sent with the real nc;
# the moment its `ok` is read the daemon is SIGKILLed. The last, resumed
# run ends final and its history has every note exactly once (notes = 6 in
# the final debug snapshot: none lost, none doubled).
source "$(dirname "$0")/lib/journal.sh"
command -v nc >/dev/null || fail "nc (netcat-openbsd) is not installed"

tag=notes
sent=0
for i in $(seq 6); do
  start_run "$tag" 0.05 --exog-port 0
  port=$(port_of "$tag")
  sleep "$(awk -v r=$RANDOM 'BEGIN { printf "%.3f", (r % 400) / 1000 }')"
  reply=$(printf 'note(%d)\n' "$i" | timeout 20 nc -N 127.0.0.1 "$port" | head -1)
  expect_eq "reply to note($i)" "ok note($i)" "$reply"
  kill_run "$tag"
  sent=$((sent + 1))
done
start_run "$tag" 0 --exog-port 0
finish_run "$tag"
[ "$EXIT" -eq 0 ] || fail "the resumed run exited $EXIT (log: $(tail -20 "$E2E_TMP/$tag.log"))"
last="$E2E_TMP/$tag.$STARTS.trace"
grep -q '"fluents":{[^}]*"notes":"6"' "$last" || fail "notes is not 6 after resume: $(grep '"kind":"debug"' "$last" | head -c 600)"
grep -q '"fluents":{[^}]*"count":"40"' "$last" || fail "count is not 40: $(grep '"kind":"debug"' "$last" | head -c 600)"
pass "6 events answered ok right before SIGKILL, all served after --resume, once each"
