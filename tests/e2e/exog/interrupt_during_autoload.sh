#!/usr/bin/env bash
# An event that interrupts a step while SWI-Prolog autoloads a library for
# it (the run's first print_term/2 call, autoload_agent.pl) leaves the
# library whole: the step is taken again, the later calls work, and the
# run ends final (it once ended in a runtime fault, "Unknown procedure:
# prolog_pretty_print:select_option/3"). Several delays between `go` and
# `ev`, so that some of them land inside the ~60 ms of loading.
source "$(dirname "$0")/lib/port.sh"

for delay in 0.005 0.015 0.025 0.04 0.06; do
    rm -f "$WORK/trace.jsonl"
    start_daemon "$SOURCE_DIR/tests/e2e/exog/autoload_agent.pl"
    replies=$({ printf 'go\n'; sleep "$delay"; printf 'ev\n'; } | timeout 20 nc -N 127.0.0.1 "$PORT")
    expect_eq "replies (delay $delay)" "ok go ok ev" "$(echo $replies)"
    code=0
    for _ in $(seq 1 100); do kill -0 "$DAEMON_PID" 2>/dev/null || break; sleep 0.1; done
    wait "$DAEMON_PID" || code=$?
    DAEMON_PID=""
    grep -q "runtime fault" "$WORK/daemon.err" && fail "runtime fault (delay $delay): $(grep 'runtime fault' "$WORK/daemon.err")"
    expect_eq "exit status (delay $delay)" 0 "$code"
    actions=$(grep -o '"kind":"action","term":"[a-z]*"' "$WORK/trace.jsonl" | sed 's/.*"term":"//; s/"//' | tr '\n' ' ')
    # (`ev` may also come before `started` is chosen, on a loaded machine)
    case "$actions" in
        "started b a " | "b a ") ;;
        *) fail "actions (delay $delay): expected [started b a] or [b a], got [$actions]" ;;
    esac
done
echo "PASS: an event during an autoload leaves the library whole"
