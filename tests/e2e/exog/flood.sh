#!/usr/bin/env bash
# 10 000 events sent as fast as nc can from several connections at once:
# every one answered "ok", none lost, none duplicated, all in the history
# (trace) with each connection's events in the order they were sent.
source "$(dirname "$0")/lib/port.sh"

CONNECTIONS=4
PER_CONNECTION=2500

start_daemon "$SOURCE_DIR/tests/e2e/exog/waiting_agent.pl"

for c in $(seq 1 $CONNECTIONS); do
    seq 0 $((PER_CONNECTION - 1)) | sed "s/.*/e($c,&)./" >"$WORK/events.$c"
done
for c in $(seq 1 $CONNECTIONS); do
    send_file "$WORK/events.$c" >"$WORK/replies.$c" &
done
wait $(jobs -p | grep -v "^$DAEMON_PID$") 2>/dev/null || true

for c in $(seq 1 $CONNECTIONS); do
    total=$(wc -l <"$WORK/replies.$c")
    ok=$(grep -c '^ok e(' "$WORK/replies.$c" || true)
    expect_eq "replies on connection $c" "$PER_CONNECTION" "$total"
    expect_eq "ok replies on connection $c" "$PER_CONNECTION" "$ok"
done

stop_daemon_with_halt

exog_terms >"$WORK/terms"
python3 - "$WORK/terms" "$CONNECTIONS" "$PER_CONNECTION" <<'PY' || fail "trace check"
import re, sys
terms = [t.strip() for t in open(sys.argv[1])]
connections, per = int(sys.argv[2]), int(sys.argv[3])
events = [t for t in terms if t.startswith("e(")]
assert terms[-1] == "halt", "last exogenous event is %r, not halt" % terms[-1]
assert len(events) == connections * per, "%d events in the trace, expected %d" % (len(events), connections * per)
assert len(set(events)) == len(events), "duplicated events"
following = {}
for t in events:
    c, i = map(int, re.match(r"e\((\d+),(\d+)\)$", t).groups())
    assert following.get(c, 0) == i, "connection %d: event %d where %d was next" % (c, i, following.get(c, 0))
    following[c] = i + 1
PY
end=$(grep '"kind":"end"' "$WORK/trace.jsonl")
length=$(echo "$end" | python3 -c 'import json,sys; print(json.load(sys.stdin)["history_length"])')
[ "$length" -ge $((CONNECTIONS * PER_CONNECTION + 1)) ] || fail "history length $length in the end record"
echo "PASS flood: $((CONNECTIONS * PER_CONNECTION)) events, none lost, in order"
