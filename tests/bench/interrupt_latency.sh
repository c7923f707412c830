#!/usr/bin/env bash
# interrupt_latency_us_p50 / _p99: from the moment an event line is read from
# the exogenous port to the moment the cycle has left the aborted step (and
# interrupt_in_history_us_*: to the moment the event is in the history), with
# the step busy in a deep search; over EVENTS events (default 1000) sent with
# nc, one every few milliseconds. Prints `name: value unit` lines.
set -euo pipefail
cd "$(dirname "$0")/../.."
daemon=${INDIGOLOGD:-build/indigologd}
events=${EVENTS:-1000}
tmp=$(mktemp -d)
trap 'kill "$pid" 2>/dev/null || true; rm -rf "$tmp"' EXIT

port=$(( 20000 + RANDOM % 12000 ))  # below the ephemeral range (32768-)
"$daemon" tests/bench/interrupt_domain.pl --exog-port "$port" --trace "$tmp/trace.jsonl" \
  --log-level warn 2>"$tmp/log" &
pid=$!
for _ in $(seq 100); do nc -z 127.0.0.1 "$port" 2>/dev/null && break; sleep 0.05; done
sleep 0.3  # let the first search start
# One connection, one event every 4 ms (a sender that forks nothing, so the
# load generator does not compete with the daemon for the cores).
python3 - "$port" "$events" > "$tmp/replies" <<'PY'
import socket, sys, time
port, events = int(sys.argv[1]), int(sys.argv[2])
with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
    reader = s.makefile("r")
    for _ in range(events):
        s.sendall(b"tick\n")
        sys.stdout.write(reader.readline())
        time.sleep(0.004)
PY
sleep 0.3
kill -TERM "$pid"; wait "$pid" || true

ok=$(grep -c '^ok tick' "$tmp/replies" || true)
sed -n 's/.*"kind":"interrupt".*"latency_us":\([0-9.]*\).*/\1/p' "$tmp/trace.jsonl" | sort -n > "$tmp/lat"
n=$(wc -l < "$tmp/lat")
in_history=$(grep -c '"kind":"exog","term":"tick"' "$tmp/trace.jsonl" || true)
if [ "$n" -eq 0 ]; then echo "interrupt bench: no interrupts recorded" >&2; cat "$tmp/log" >&2; exit 1; fi
sed -n 's/.*"kind":"interrupt".*"queued_after_us":\([0-9.]*\).*/\1/p' "$tmp/trace.jsonl" | sort -n > "$tmp/queued"
sed -n 's/.*"kind":"interrupt".*"signal_after_us":\([0-9.]*\).*/\1/p' "$tmp/trace.jsonl" | sort -n > "$tmp/signal"
sed -n 's/.*"kind":"interrupt".*"in_history_after_us":\([0-9.]*\).*/\1/p' "$tmp/trace.jsonl" | sort -n > "$tmp/history"
pick() { sed -n "$(( ($1 * n + 99) / 100 ))p" "${2:-$tmp/lat}"; }
echo "interrupt_events_sent: $events events"
echo "interrupt_events_accepted: $ok events"
echo "interrupt_events_in_history: $in_history events"
echo "interrupt_count: $n interrupts"
echo "interrupt_latency_us_p50: $(pick 50) us"
echo "interrupt_latency_us_p99: $(pick 99) us"
echo "interrupt_latency_us_max: $(tail -1 "$tmp/lat") us"
# The port checks a line before it reaches the cycle (interrupt_port_us:
# read to queued, the check included); the event is in the history
# interrupt_in_history_us after it was read.
echo "interrupt_port_us_p50: $(pick 50 "$tmp/queued") us"
# ... the step's signal handler threw interrupt_signal_us after it was read.
echo "interrupt_signal_us_p50: $(pick 50 "$tmp/signal") us"
echo "interrupt_in_history_us_p50: $(pick 50 "$tmp/history") us"
echo "interrupt_in_history_us_p99: $(pick 99 "$tmp/history") us"
