#!/usr/bin/env bash
# The broker goes away mid-run and comes back: both daemons log it,
# reconnect with backoff, and nothing published is lost. The asker asks its
# three questions while the broker is down (the actions are queued, QoS 1,
# and the run goes on); once the broker is back they reach the answerer,
# whose answers reach the asker.
source "$(dirname "$0")/lib/broker.sh"

start_broker
start_agent answerer domains/team/answerer.pl
answerer=$AGENT_PID
wait_state answerer waiting

stop_broker
wait_log answerer "lost the broker 127.0.0.1:$BROKER_PORT"

start_agent asker domains/team/asker.pl
asker=$AGENT_PID
# All three questions are executed (queued) while there is no broker.
wait_log asker "queued question(3) for team/questions (the broker is away)" 30
grep -q "broker 127.0.0.1:$BROKER_PORT unreachable (.*); retrying in" "$WORK/asker.err" \
    || fail "the asker did not log that the broker is unreachable"
kill -0 "$answerer" 2>/dev/null || fail "the answerer died without its broker"

start_broker
wait_log answerer "reconnected to the broker 127.0.0.1:$BROKER_PORT" 30
wait_exit "$asker" asker 60
wait_exit "$answerer" answerer 30

expect_eq "answers received by the asker" "answer(1,1)
answer(2,4)
answer(3,9)" "$(records "$WORK/asker.jsonl" exog | cut -f1 | sort -u)"
expect_eq "the answerer's replies" "reply(1)
reply(2)
reply(3)" "$(records "$WORK/answerer.jsonl" action | sort -u)"
grep -q "publication(s) not acknowledged" "$WORK/asker.err" "$WORK/answerer.err" \
    && fail "publications were lost at the end"
pass "broker restarted mid-run: no published action lost"
