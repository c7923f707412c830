#!/usr/bin/env bash
# A local process the daemon did not start cannot pose as a device: with no
# devices the device port does not listen at all; with devices it listens
# only while they start, and a connection after that is refused. Either way
# the impostor's `on(3)` never reaches the history.
source "$(dirname "$0")/../lib/common.sh"

cat > "$E2E_TMP/main.pl" <<PL
:- consult('$SOURCE_DIR/domains/elevator/elevator').
how_to_execute(A, sim, A) :- A \= wait.
PL
hello='{"type":"hello","device":"intruder"}\n{"type":"exog","code":"on(3)"}\n{"type":"hello","device":"sim"}\n'

try_impostor() {  # PORT -> 0 when the port took the connection
  printf "$hello" | timeout 5 nc -N 127.0.0.1 "$1" >/dev/null 2>&1
}

for with_devices in no yes; do
  port=$(( 10000 + RANDOM % 20000 ))  # below the ephemeral range (32768-)
  trace="$E2E_TMP/$with_devices.jsonl" log="$E2E_TMP/$with_devices.log"
  devices=()
  [ $with_devices = yes ] && devices=(--device "sim=$BUILD_DIR/indigolog-simulator default=ok delay_ms=200")
  "$INDIGOLOGD" "$E2E_TMP/main.pl" --program 'while(true, wait)' --em-port "$port" \
    --trace "$trace" "${devices[@]}" 2>"$log" </dev/null &
  daemon=$!
  if [ $with_devices = yes ]; then
    for _ in $(seq 100); do grep -q 'device sim connected' "$log" 2>/dev/null && break; sleep 0.05; done
  fi
  sleep 0.5
  kill -0 $daemon 2>/dev/null || fail "$with_devices devices: the daemon ended early ($(cat "$log"))"
  if try_impostor "$port"; then
    kill $daemon; fail "$with_devices devices: the device port took a connection from a stranger"
  fi
  if nc -z 127.0.0.1 "$port" 2>/dev/null; then kill $daemon; fail "$with_devices devices: the device port listens"; fi
  kill -TERM $daemon
  wait $daemon || true
  grep -q 'on(3)' "$trace" && fail "$with_devices devices: the impostor's event is in the trace"
  grep -q '"kind":"end"' "$trace" || fail "$with_devices devices: no end record"
  if [ $with_devices = yes ]; then
    grep -q "listening for devices on 127.0.0.1:$port" "$log" || fail "the device port did not listen for the device"
    grep -q 'device sim connected' "$log" || fail "the device did not connect ($(cat "$log"))"
  else
    grep -q "listening for devices" "$log" && fail "no devices, yet the device port listened"
  fi
done
pass "no impostor on the device port, with or without devices"
