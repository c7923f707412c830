#!/usr/bin/env bash
# Memory stays flat over many actions and many port lines (issue 10): a
# short version of tests/bench/soak_rss.sh, affordable in CI. Before, every
# action and every port line left a Prolog string buffer behind (about
# 0.5 kB an action, 1 kB a line) until Prolog aborted the daemon with "Too
# many stacked strings" (about a million of them). Here 20 000 actions and
# 30 000 port lines (refused ones and events) run between two rests of the
# agent; RSS may grow by 16 MB at most (the leak grew it by ~40 MB), the run
# survives, every event answered `ok` is in the history, and it ends final.
# Only the second `go` ends the run: a ping that came after the agent had
# counted to 25 000 used to end its last wait, and the run, in the middle
# of the flood (seen once under load: 15 490 of 30 001 replies).
source "$(dirname "$0")/lib/soak.sh"

start_quiet "$SOAK_DOMAIN" --log-level error --exog-rate 0 \
    --program '[while(count < 5000, tick), while(gos < 1, wait), while(count < 25000, tick), while(gos < 2, wait)]'
wait_for_wait 5000 120
rss_before=$(rss_kb)

# While the agent counts on: 25 000 refused lines and 5 000 events.
python3 - >"$WORK/lines" <<'PY'
import sys
refused = ["fly(me)", "", "on(", "not_exog(3)", "X"]
out = ["go"]
for i in range(30000):
    out.append("ping" if i % 6 == 5 else refused[i % len(refused)])
sys.stdout.write("\n".join(out) + "\n")
PY
client_status=0
send_file "$WORK/lines" >"$WORK/replies" || client_status=$?
replies=$(wc -l <"$WORK/replies" | tr -d ' ')
if [ "$replies" != 30001 ]; then
    if ! kill -0 "$DAEMON_PID" 2>/dev/null; then
        daemon_status=0
        wait "$DAEMON_PID" || daemon_status=$?
        DAEMON_PID=""
        fail "the daemon ended (status $daemon_status) after $replies of 30001 replies"
    fi
    fail "replies: expected [30001], got [$replies] (nc status $client_status); the last: $(tail -n 2 "$WORK/replies" | tr '\n' '|')"
fi
[ "$client_status" = 0 ] || fail "the client failed (status $client_status)"
expect_eq "events accepted" "5001" "$(grep -c '^ok ' "$WORK/replies")"
kill -0 "$DAEMON_PID" 2>/dev/null || fail "daemon died"

wait_for_wait 25000 180
rss_after=$(rss_kb)
growth=$((rss_after - rss_before))
echo "RSS ${rss_before} kB -> ${rss_after} kB (growth ${growth} kB)"
[ "$growth" -le 16384 ] || fail "RSS grew by $growth kB over 20 000 actions and 30 000 lines"

expect_eq "go at the end" "ok go" "$(send 'go\n')"
wait_for_exit || fail "exit status $? (expected 0)"
expect_eq "end status" final "$(end_status)"
expect_eq "pings in the history" 5000 "$(grep -c '"kind":"exog","term":"ping"' "$WORK/trace.jsonl")"
expect_eq "actions" 25000 "$(grep -c '"kind":"action","term":"tick"' "$WORK/trace.jsonl")"
echo "PASS long_run"
