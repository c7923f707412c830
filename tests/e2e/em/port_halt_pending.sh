#!/usr/bin/env bash
# `halt` on the exogenous port while a device holds an action it never
# answers (a program without interrupts, no action timeout): the run ends
# as `halted` within 2 s, the held action is recorded as failed, and the
# device is stopped.
source "$(dirname "$0")/../exog/lib/port.sh"

cat > "$WORK/main.pl" <<PL
:- consult('$SOURCE_DIR/domains/elevator/elevator').
how_to_execute(A, mute, A).
PL
pidfile="$WORK/mute.pid"
start_daemon "$WORK/main.pl" --action-timeout 0 \
  --device "mute=trap '' TERM; echo \$\$ > $pidfile; nc {host} {port} >/dev/null; sleep 60"
for _ in $(seq 200); do
  grep -q '"kind":"device".*"connected"' "$WORK/trace.jsonl" 2>/dev/null && break
  sleep 0.05
done
grep -q '"kind":"device".*"connected"' "$WORK/trace.jsonl" || fail "the device did not connect"
sleep 0.3   # the first action is out, and held
expect_eq "halt reply" "ok halt" "$(send 'halt\n')"
start=$(date +%s%N)
for _ in $(seq 100); do kill -0 "$DAEMON_PID" 2>/dev/null || break; sleep 0.05; done
kill -0 "$DAEMON_PID" 2>/dev/null && fail "still running 5 s after halt"
elapsed_ms=$(( ($(date +%s%N) - start) / 1000000 ))
wait "$DAEMON_PID" && status=0 || status=$?
DAEMON_PID=""
expect_eq "exit status" 0 "$status"
[ "$elapsed_ms" -lt 2000 ] || fail "the run took ${elapsed_ms} ms to end after halt"
grep -q '"kind":"end".*"status":"halted"' "$WORK/trace.jsonl" || fail "no halted end record: $(tail -2 "$WORK/trace.jsonl")"
grep -q '"kind":"action".*"outcome":"failed"' "$WORK/trace.jsonl" || fail "the held action is not recorded as failed"
device=$(cat "$pidfile")
for _ in $(seq 60); do kill -0 "$device" 2>/dev/null || break; sleep 0.05; done
if kill -0 "$device" 2>/dev/null; then kill -9 "$device"; fail "the device was left running"; fi
echo "PASS: halt on the port releases a held action (${elapsed_ms} ms)"
