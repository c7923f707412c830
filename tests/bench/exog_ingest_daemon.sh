#!/usr/bin/env bash
# exog_ingest_per_s against the real daemon: indigologd runs an agent that
# only waits for events (--exog-port 0, default limits); several nc clients
# send EVENTS events at once; the figure is events / seconds until the last
# reply, and counts only if every reply is "ok" and every event is in the
# trace's history, each connection's in order.
#
#   INDIGOLOGD=build/indigologd tests/bench/exog_ingest_daemon.sh [EVENTS] [CONNECTIONS]
SOURCE_DIR=${SOURCE_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}
source "$SOURCE_DIR/tests/e2e/exog/lib/port.sh"

EVENTS=${1:-100000}
CONNECTIONS=${2:-8}
PER_CONNECTION=$((EVENTS / CONNECTIONS))
TOTAL=$((PER_CONNECTION * CONNECTIONS))

start_daemon "$SOURCE_DIR/tests/e2e/exog/waiting_agent.pl"
expect_serving  # warm: the port's Prolog engine and module are loaded

for c in $(seq 1 "$CONNECTIONS"); do
    seq 0 $((PER_CONNECTION - 1)) | sed "s/.*/e($c,&)/" >"$WORK/events.$c"
done
start=$(date +%s.%N)
pids=()
for c in $(seq 1 "$CONNECTIONS"); do
    send_file "$WORK/events.$c" >"$WORK/replies.$c" &
    pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid" || true; done
end=$(date +%s.%N)

ok=$(cat "$WORK"/replies.* | grep -c '^ok e(' || true)
stop_daemon_with_halt
in_history=$(exog_terms | python3 -c '
import re, sys
following, count = {}, 0
for t in sys.stdin:
    m = re.match(r"e\((\d+),(\d+)\)$", t.strip())
    if not m:
        continue
    c, i = map(int, m.groups())
    if following.get(c, 0) != i:
        sys.exit("out of order")
    following[c] = i + 1
    count += 1
print(count)')
seconds=$(python3 -c "print(f'{$end - $start:.3f}')")
echo "events $TOTAL connections $CONNECTIONS seconds $seconds ok $ok in_history $in_history"
if [ "$ok" -eq "$TOTAL" ] && [ "$in_history" -eq "$TOTAL" ]; then
    python3 -c "print(f'exog_ingest_per_s {$TOTAL / ($end - $start):.0f}')"
else
    echo "exog_ingest_per_s 0"
    exit 1
fi
