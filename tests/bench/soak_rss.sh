#!/usr/bin/env bash
# Memory over a long run (issue 10), against the real daemon:
#
#   soak_rss_kb_100k, soak_rss_kb_1m: RSS of one run of a counting loop
#     (tests/bench/soak_domain.pl) after 100k and after 1.1M actions; the
#     run waits at both points (so RSS is read at rest), then ends `final`.
#   port_flood_rss_growth_kb: RSS growth over 600k refused lines sent on
#     the exogenous port by one client as fast as it can (--exog-rate 0);
#     then the next valid event must still be acted on.
#   port_names_rss_growth_kb: RSS growth over NAMES_LINES lines each naming
#     functors never seen before (u1(q1,"s"), u2(q2,"s"), ...): SWI-Prolog
#     never frees a functor, so the port's budget of new functors (100 000
#     per run) is what bounds it; the lines past the budget are refused.
#
#   INDIGOLOGD=build/indigologd tests/bench/soak_rss.sh [soak|flood] ...
#   SOAK_FIRST=100000 SOAK_ACTIONS=1100000 FLOOD_LINES=600000 (defaults)
# Done when (issue 10): soak_rss_kb_1m <= 1.3 * soak_rss_kb_100k + 20 MB,
# port_flood_rss_growth_kb <= 30 MB; the script fails when the run does not
# end as it must, not on the figures.
SOURCE_DIR=${SOURCE_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}
source "$SOURCE_DIR/tests/e2e/soak/lib/soak.sh"

SOAK_FIRST=${SOAK_FIRST:-100000}
SOAK_ACTIONS=${SOAK_ACTIONS:-1100000}
FLOOD_LINES=${FLOOD_LINES:-600000}
DOMAIN=$SOAK_DOMAIN
LIMIT=${SOAK_SECONDS_LIMIT:-3600}

soak() {
    local start rss_first rss_last
    start=$SECONDS
    start_quiet "$DOMAIN" --log-level warn \
        --program "[while(count < $SOAK_FIRST, tick), wait, while(count < $SOAK_ACTIONS, tick), wait]"
    wait_for_wait "$SOAK_FIRST" "$LIMIT"
    rss_first=$(rss_kb)
    expect_eq "go after the first part" "ok go" "$(send 'go\n')"
    wait_for_wait "$SOAK_ACTIONS" "$LIMIT"
    rss_last=$(rss_kb)
    expect_eq "go at the end" "ok go" "$(send 'go\n')"
    wait_for_exit || fail "exit status $? after the soak"
    expect_eq "end of the soak run" final "$(end_status)"
    echo "soak_actions: $SOAK_ACTIONS"
    echo "soak_seconds: $((SECONDS - start))"
    echo "soak_rss_kb_100k: $rss_first kB"
    echo "soak_rss_kb_1m: $rss_last kB"
    python3 -c "print(f'soak_rss_ratio: {$rss_last / $rss_first:.3f}')"
    rm -f "$WORK/trace.jsonl"
}

flood() {
    local rss_before rss_after replies refused
    start_quiet "$DOMAIN" --log-level error --exog-rate 0 \
        --program '[while(neg(haveExecuted(go)), wait), tick]'
    # Warm: the port's engine and module are loaded, its buffers grown.
    printf 'fly(me)\n\nzz(\n%.0s' $(seq 1 2000) >"$WORK/warm"
    send_file "$WORK/warm" >/dev/null
    rss_before=$(rss_kb)
    python3 - "$FLOOD_LINES" >"$WORK/flood" <<'PY'
import sys
kinds = ["fly(me)", "", "on(", "not_exog(3)", "   ", "X", "a. b."]
n = int(sys.argv[1])
sys.stdout.write("".join(kinds[i % len(kinds)] + "\n" for i in range(n)))
PY
    local start end
    start=$(date +%s.%N)
    timeout 1200 nc -N 127.0.0.1 "$PORT" <"$WORK/flood" >"$WORK/flood.replies" || fail "flood client failed"
    end=$(date +%s.%N)
    kill -0 "$DAEMON_PID" 2>/dev/null || fail "daemon died under the flood"
    rss_after=$(rss_kb)
    replies=$(wc -l <"$WORK/flood.replies")
    refused=$(grep -c '^error ' "$WORK/flood.replies" || true)
    expect_eq "replies to the flood" "$FLOOD_LINES $FLOOD_LINES" "$replies $refused"
    expect_eq "next valid event" "ok go" "$(send 'go\n')"
    wait_for_exit || fail "exit status $? after the flood"
    grep -q '"kind":"action","term":"tick"' "$WORK/trace.jsonl" || fail "the event after the flood was not acted on"
    expect_eq "end after the flood" final "$(end_status)"
    echo "port_flood_lines: $FLOOD_LINES"
    python3 -c "print(f'port_flood_lines_per_s: {$FLOOD_LINES / ($end - $start):.0f}')"
    echo "port_flood_rss_kb_before: $rss_before kB"
    echo "port_flood_rss_growth_kb: $((rss_after - rss_before)) kB"
}

names() {
    local rss_before rss_after replies
    local lines=${NAMES_LINES:-300000}
    start_quiet "$DOMAIN" --log-level error --exog-rate 0 \
        --program '[while(neg(haveExecuted(go)), wait), tick]'
    printf 'fly(me)\n%.0s' $(seq 1 2000) >"$WORK/warm"
    send_file "$WORK/warm" >/dev/null
    rss_before=$(rss_kb)
    python3 - "$lines" >"$WORK/names" <<'PY'
import sys
n = int(sys.argv[1])
sys.stdout.write("".join('u%d(q%d, "s")\n' % (i, i) for i in range(n)))
PY
    timeout 1200 nc -N 127.0.0.1 "$PORT" <"$WORK/names" >"$WORK/names.replies" || fail "names client failed"
    kill -0 "$DAEMON_PID" 2>/dev/null || fail "daemon died under the names flood"
    rss_after=$(rss_kb)
    replies=$(wc -l <"$WORK/names.replies")
    expect_eq "replies to the names flood" "$lines" "$replies"
    grep -q "budget of .* new functors is spent" "$WORK/names.replies" || fail "the budget of new functors was never reached"
    expect_eq "next valid event" "ok go" "$(send 'go\n')"
    wait_for_exit || fail "exit status $? after the names flood"
    echo "port_names_lines: $lines"
    echo "port_names_rss_growth_kb: $((rss_after - rss_before)) kB"
}

parts=("$@")
[ ${#parts[@]} -eq 0 ] && parts=(soak flood names)
for part in "${parts[@]}"; do
    case "$part" in
        soak) soak ;;
        flood) flood ;;
        names) names ;;
        *) fail "unknown part $part (soak, flood, names)" ;;
    esac
done
