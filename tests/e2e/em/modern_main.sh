#!/usr/bin/env bash
# A 2024-25 main file: load_devices([simulator, board]). The standard
# `simulator` runs indigologd's own device (with --host/--port); `board` runs
# the application's own load_device/3 clause, which starts a 2024-25-style
# Prolog device manager; actions are routed to both by how_to_execute/3.
source "$(dirname "$0")/../lib/common.sh"

trace="$E2E_TMP/trace.jsonl"
"$INDIGOLOGD" tests/e2e/em/main_elevator_modern.pl --controller 4 --trace "$trace" \
  2>"$E2E_TMP/log" || fail "exit $? (log: $(cat "$E2E_TMP/log"))"
grep -q '"kind":"device","term":"simulator".*"event":"connected"' "$trace" || fail "simulator not connected"
grep -q '"kind":"device","term":"board".*"event":"connected"' "$trace" || fail "board not connected"
grep -q '"term":"look(1)","device":"board"' "$trace" || fail "look(1) not routed to board"
grep -q '"device":"simulator"' "$trace" || fail "no action on the simulator"
grep -q 'must_not_run' "$E2E_TMP/log" && fail "the standard device's clause was run"
grep -q '"kind":"end"' "$trace" || fail "the run did not end"
pass "2024-25 main file devices"
