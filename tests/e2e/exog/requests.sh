#!/usr/bin/env bash
# halt, abort and debug on the port are requests to the daemon that every
# program obeys (issue 10), here programs without any interrupts: halt ends
# the run as `halted` while a step is being computed and while paused; abort
# fails the program (as abort_exec does); debug writes a snapshot, paused or
# not, and the program goes on. Before, they were answered `ok` and ignored
# unless the program had prioritized_interrupts, and a pause held a halt.
# A program with prioritized_interrupts still obeys them itself (last case).
source "$(dirname "$0")/lib/port.sh"
AGENT=$SOURCE_DIR/tests/e2e/exog/slow_agent.pl

# wait_exit EXPECTED_STATUS WHAT: the daemon ends within 10 s with that exit
# status; ENDED_AT is when it was seen gone.
wait_exit() {
    local status=0
    for _ in $(seq 1 500); do
        kill -0 "$DAEMON_PID" 2>/dev/null || break
        sleep 0.02
    done
    kill -0 "$DAEMON_PID" 2>/dev/null && fail "$2: the daemon is still running 10 s later"
    ENDED_AT=$EPOCHREALTIME
    wait "$DAEMON_PID" || status=$?
    DAEMON_PID=""
    expect_eq "$2: exit status" "$1" "$status"
}
end_status() { sed -n 's/.*"kind":"end".*"status":"\([a-z]*\)".*/\1/p' "$WORK/trace.jsonl"; }
actions() { grep -c '"kind":"action"' "$WORK/trace.jsonl" || true; }
# until_status PATTERN: until the status reply matches (5 s at most).
until_status() {
    for _ in $(seq 1 50); do
        [[ "$(send 'status\n')" == *$1* ]] && return 0
        sleep 0.1
    done
    fail "status never showed $1: $(send 'status\n')"
}

# halt while a step is computed (a 30 s thought), no interrupts in the program.
rm -f "$WORK/trace.jsonl"
start_daemon "$AGENT" --program '[?(spin(30)), step(1)]'
until_status "computing=true"
t0=$EPOCHREALTIME
expect_eq "halt" "ok halt" "$(send 'halt\n')"
wait_exit 0 "halt while computing"
echo "halt while computing: ended $(python3 -c "print(f'{$ENDED_AT - $t0:.2f}')") s after the request"
expect_eq "halt while computing: end" halted "$(end_status)"
expect_eq "halt while computing: actions" 0 "$(actions)"
grep -q '"kind":"exog","term":"halt","source":"port"' "$WORK/trace.jsonl" || fail "halt is not in the history"

# halt after pause: the pause does not hold it.
rm -f "$WORK/trace.jsonl"
start_daemon "$AGENT" --program 'while(true, [?(spin(0.05)), step(1)])'
expect_eq "pause" "ok pause" "$(send 'pause\n')"
until_status "paused=true"
before=$(actions)
sleep 0.5
expect_eq "no action while paused" "$before" "$(actions)"
# debug while paused: a snapshot, and still paused.
expect_eq "debug while paused" "ok debug" "$(send 'debug\n')"
for _ in $(seq 1 50); do grep -q '"kind":"debug"' "$WORK/trace.jsonl" && break; sleep 0.1; done
grep -q '"kind":"debug"' "$WORK/trace.jsonl" || fail "no snapshot for debug while paused"
until_status "paused=true"
expect_eq "still no action" "$before" "$(actions)"
t0=$EPOCHREALTIME
expect_eq "halt after pause" "ok halt" "$(send 'halt\n')"
wait_exit 0 "halt after pause"
echo "halt after pause: ended $(python3 -c "print(f'{$ENDED_AT - $t0:.2f}')") s after the request"
expect_eq "halt after pause: end" halted "$(end_status)"

# debug while running: a snapshot, the program goes on; then abort fails it.
rm -f "$WORK/trace.jsonl"
start_daemon "$AGENT" --program 'while(true, [?(spin(0.05)), step(1)])'
expect_eq "debug" "ok debug" "$(send 'debug\n')"
for _ in $(seq 1 50); do grep -q '"kind":"debug"' "$WORK/trace.jsonl" && break; sleep 0.1; done
grep -q '"kind":"debug".*"program":"\[?(spin(0.05)),step(1)\]\|"kind":"debug".*"program":".*while(true' "$WORK/trace.jsonl" \
    || fail "no snapshot of the program for debug: $(grep '"kind":"debug"' "$WORK/trace.jsonl")"
after_debug=$(actions)
for _ in $(seq 1 50); do [ "$(actions)" -gt "$after_debug" ] && break; sleep 0.1; done
[ "$(actions)" -gt "$after_debug" ] || fail "the program stopped after debug"
expect_eq "abort" "ok abort" "$(send 'abort\n')"
wait_exit 1 "abort"
expect_eq "abort: end" failed "$(end_status)"
grep -q '"kind":"exog","term":"abort","source":"port"' "$WORK/trace.jsonl" || fail "abort is not in the history"

# abort after pause.
rm -f "$WORK/trace.jsonl"
start_daemon "$AGENT" --program 'while(true, [?(spin(0.05)), step(1)])'
expect_eq "pause" "ok pause" "$(send 'pause\n')"
until_status "paused=true"
expect_eq "abort after pause" "ok abort" "$(send 'abort\n')"
wait_exit 1 "abort after pause"
expect_eq "abort after pause: end" failed "$(end_status)"

# A program with system interrupts obeys them itself, as it always did
# (halt_exec, a `final` end), and a pause does not hold the halt.
rm -f "$WORK/trace.jsonl"
start_daemon "$SOURCE_DIR/tests/e2e/exog/waiting_agent.pl"
expect_eq "pause (interrupts)" "ok pause" "$(send 'pause\n')"
until_status "paused=true"
expect_eq "halt after pause (interrupts)" "ok halt" "$(send 'halt\n')"
wait_exit 0 "halt after pause (interrupts)"
expect_eq "halt after pause (interrupts): end" final "$(end_status)"
grep -q '"kind":"system","term":"halt_exec"' "$WORK/trace.jsonl" || fail "the program's halt_exec did not run"
echo "PASS requests (interrupts)"
