#!/usr/bin/env bash
# SIGTERM while a device holds an action it never answers (and ignores both
# `terminate` and SIGTERM): the run ends at once with an `end` record, the
# action is recorded as failed, and the device process is gone (SIGTERM,
# then SIGKILL after the grace). With --action-timeout 0 too. Then SIGKILL
# of the daemon itself: its device must not stay behind as an orphan.
source "$(dirname "$0")/../lib/common.sh"

cat > "$E2E_TMP/main.pl" <<PL
:- consult('$SOURCE_DIR/domains/elevator/elevator').
how_to_execute(A, mute, A).
PL
# A 2002-2015-style device: connects, reads orders, never answers, and
# after its connection closes lingers on, deaf to SIGTERM.
mute_device() {  # PIDFILE
  echo "mute=trap '' TERM; echo \$\$ > $1; nc {host} {port} >/dev/null; sleep 60"
}

alive() { kill -0 "$1" 2>/dev/null; }

run_and_stop() {  # SIGNAL ACTION_TIMEOUT TAG
  local sig=$1 timeout=$2 tag=$3
  local pidfile="$E2E_TMP/$tag.pid" trace="$E2E_TMP/$tag.jsonl" log="$E2E_TMP/$tag.log"
  "$INDIGOLOGD" "$E2E_TMP/main.pl" --trace "$trace" --action-timeout "$timeout" \
    --device "$(mute_device "$pidfile")" 2>"$log" </dev/null &
  daemon=$!
  for _ in $(seq 200); do
    [ -s "$pidfile" ] && grep -q '"kind":"device".*"connected"' "$trace" 2>/dev/null && break
    sleep 0.05
  done
  grep -q '"kind":"device".*"connected"' "$trace" 2>/dev/null || { kill -9 $daemon; fail "$tag: the device did not connect (log: $(cat "$log"))"; }
  device=$(cat "$pidfile")
  group=$(ps -o pgid= -p "$device" | tr -d ' ')
  [ -n "$group" ] || fail "$tag: no process group for the device"
  sleep 0.5   # the first action is out, and held
  alive "$device" || fail "$tag: the device is not running"
  local start=$(date +%s%N)
  kill "-$sig" "$daemon"
  local waited=0
  while alive "$daemon" && [ $waited -lt 100 ]; do sleep 0.05; waited=$((waited + 1)); done
  if alive "$daemon"; then kill -9 "$daemon"; kill -9 "$device" 2>/dev/null; fail "$tag: still running 5 s after SIG$sig (log: $(tail -5 "$log"))"; fi
  local elapsed_ms=$(( ($(date +%s%N) - start) / 1000000 ))
  wait "$daemon" && status=0 || status=$?
  echo "$tag: exit $status after ${elapsed_ms} ms"
  # The device is gone too (within 5 s: the keeper signals its group, then kills it).
  for _ in $(seq 100); do alive "$device" || break; sleep 0.05; done
  if alive "$device"; then kill -9 "$device"; fail "$tag: device $device left running after SIG$sig"; fi
  for _ in $(seq 100); do pgrep -g "$group" >/dev/null || break; sleep 0.05; done
  if pgrep -g "$group" >/dev/null; then
    local left=$(pgrep -g "$group" | paste -sd' ')
    kill -9 -- "-$group"; fail "$tag: processes of the device's group left after SIG$sig: $left"
  fi
  ELAPSED=$elapsed_ms TRACE=$trace LOG=$log STATUS=$status
}

for timeout in 30 0; do
  run_and_stop TERM "$timeout" "term$timeout"
  [ "$ELAPSED" -lt 3000 ] || fail "action-timeout $timeout: exit took ${ELAPSED} ms after SIGTERM"
  grep -q '"kind":"end"' "$TRACE" || fail "action-timeout $timeout: no end record (trace: $(cat "$TRACE"))"
  grep -q '"kind":"action".*"failed"' "$TRACE" || fail "action-timeout $timeout: the held action is not recorded as failed ($(cat "$TRACE"))"
  grep -q 'the run is ending' "$LOG" || fail "action-timeout $timeout: no log line for the released action"
done

run_and_stop KILL 30 kill
[ "$STATUS" -eq 137 ] || fail "SIGKILL: exit status $STATUS"
pass "SIGTERM with an action held ends the run at once; no device outlives the daemon"
