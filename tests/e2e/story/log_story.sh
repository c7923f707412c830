#!/usr/bin/env bash
# The log tells the story at INFO (issue 12, item 5): each exogenous event as
# it enters the history, with its source; pause and resume when they take
# effect; at the end the domain actions counted apart from the other
# history entries; a warning when the agent waits and nothing can wake it;
# a warning while a step thinks for long.
source "$(dirname "$0")/../exog/lib/port.sh"
AGENT=$SOURCE_DIR/tests/e2e/exog/slow_agent.pl
HELLO=$SOURCE_DIR/docs/tutorial/hello.pl
log="$WORK/daemon.err"
wait_log() {  # PATTERN WHAT
  for _ in $(seq 200); do grep -q "$1" "$log" && return 0; sleep 0.05; done
  fail "no log line for $2 (/$1/)"
}

# The event and its source; the pause and the resume; the count at the end.
start_daemon "$AGENT"
wait_log 'waiting for an exogenous action' "the wait"
grep -q 'nothing can send an exogenous action' "$log" && fail "warned of an endless wait with the port open"
expect_eq "ping" "ok ping" "$(send 'ping.\n' | head -1)"
wait_log 'INFO  cycle: exogenous ping from port entered the history' "the event entering the history"
wait_log 'action 1: step(1)' "the first action"
expect_eq "pause" "ok pause" "$(send 'pause\n')"
wait_log 'INFO  cycle: paused after' "the pause taking effect"
expect_eq "resume" "ok resume" "$(send 'resume\n')"
wait_log 'INFO  cycle: resumed' "the resume"
for _ in $(seq 200); do kill -0 "$DAEMON_PID" 2>/dev/null || break; sleep 0.05; done
kill -0 "$DAEMON_PID" 2>/dev/null && fail "the agent did not finish"
wait "$DAEMON_PID" || fail "the agent's run failed"
DAEMON_PID=""
grep -q 'run ended: final after 6 domain actions; history: 7 entries (1 exogenous, 0 system); 1 system actions handled$' "$log" \
  || fail "the end line does not count domain actions apart: $(grep 'run ended' "$log")"

# Waiting with no port and no device: a warning that nothing can end the wait.
"$INDIGOLOGD" "$HELLO" --program '[say(hello), wait]' 2>"$log" &
daemon=$!
wait_log 'WARN  cycle: nothing can send an exogenous action (no --exog-port, no device' "the endless wait"
kill -TERM $daemon
wait $daemon || fail "SIGTERM did not end the waiting run cleanly"

# A step thinking for 1.6 s: a warning past 1 s, with the elapsed time.
"$INDIGOLOGD" "$AGENT" --program '[?(spin(1.6)), step(1)]' 2>"$log" || fail "the thinking run failed"
grep -q 'WARN  cycle: the step has been thinking for 1\.[0-9] s' "$log" \
  || fail "no warning for a long step: $(cat "$log")"
expect_eq "one warning for a 1.6 s step" 1 "$(grep -c 'has been thinking' "$log")"
"$INDIGOLOGD" "$AGENT" --program '[step(1)]' 2>"$log" || fail "the quick run failed"
grep -q 'has been thinking' "$log" && fail "a quick step was reported as long"
echo "PASS: the log tells the run's story"
