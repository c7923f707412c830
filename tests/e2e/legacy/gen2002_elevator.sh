#!/usr/bin/env bash
# A 2002-2015 application tree run unchanged: Examples/Elevator/main_swi.pl
# loads ../../Interpreters/indigolog and friends (files that do not exist
# in the tree), the domain, and asks for the standard `simulator` device.
# Each controller's action trace is checked exactly.
source "$(dirname "$0")/../lib/common.sh"

main=tests/legacy/gen2002/Examples/Elevator/main_swi.pl
simulator="$BUILD_DIR/indigolog-simulator"

# Controller 1: the standard device manager starts indigolog-simulator;
# loading prints no warning and never reads stdin (main/0 would).
trace="$E2E_TMP/c1.jsonl"
"$INDIGOLOGD" "$main" --controller 1 --trace "$trace" >"$E2E_TMP/out1" 2>"$E2E_TMP/log1" \
  || fail "controller 1: exit $? (log: $(cat "$E2E_TMP/log1"))"
expect_eq "controller 1 actions" \
  "down open off(2) close up up up open off(5) close down down down down open" \
  "$(trace_terms action "$trace")"
grep -q '"kind":"action","term":"down","device":"simulator","n":1}' "$trace" \
  || fail "actions not executed by the simulator device"
grep -q "indigolog-simulator host=127.0.0.1 port=" "$E2E_TMP/log1" || fail "simulator not started by device_manager/4"
if grep -qi 'warning' "$E2E_TMP/log1"; then fail "warnings while loading: $(grep -i warning "$E2E_TMP/log1")"; fi
grep -q '"kind":"end","term":"\[\]","status":"final","history_length":15' "$trace" || fail "controller 1 end"

# Controller 2: sensing through how_to_execute/3 (code read_button(N)) and
# translateSensing/3 (1/0 -> on/off); the simulator reports call(3), which
# translateExogAction/2 makes on(3), after the last reading.
script="$E2E_TMP/sim2.txt"
cat >"$script" <<'SCRIPT'
read_button(1) 0
read_button(2) 1
read_button(3) 0
read_button(4) 1
read_button(5) 0
read_button(6) 0
@15 call(3)
SCRIPT
trace="$E2E_TMP/c2.jsonl"
"$INDIGOLOGD" "$main" --controller 2 --device "simulator=$simulator script=$script" \
  --trace "$trace" >"$E2E_TMP/out2" 2>"$E2E_TMP/log2" || fail "controller 2: exit $? (log: $(cat "$E2E_TMP/log2"))"
expect_eq "controller 2 actions" \
  "look(1) look(2) down open off(2) close look(3) look(4) up up open off(4) close look(5) look(6) down open off(3) close down down open" \
  "$(trace_terms action "$trace")"
grep -q '"term":"look(4)","device":"simulator","n":8,"outcome":"on"' "$trace" || fail "translated sensing outcome"
expect_eq "controller 2 exogenous" "on(3)" "$(trace_terms exog "$trace")"

# Controller 3: prioritized interrupts; the 2002-2015 system exogenous
# action `halt` (reported by the device) ends the run cleanly.
script="$E2E_TMP/sim3.txt"
printf '@10 call(1)\n@17 halt\n' >"$script"
trace="$E2E_TMP/c3.jsonl"
"$INDIGOLOGD" "$main" --controller 3 --device "simulator=$simulator script=$script" \
  --trace "$trace" >"$E2E_TMP/out3" 2>"$E2E_TMP/log3" || fail "controller 3: exit $? (log: $(cat "$E2E_TMP/log3"))"
expect_eq "controller 3 actions" \
  "down open off(2) close up up up open off(5) close down down down down open off(1) close" \
  "$(trace_terms action "$trace")"
expect_eq "controller 3 exogenous" "on(1) halt" "$(trace_terms exog "$trace")"
grep -q '"kind":"system","term":"halt_exec"' "$trace" || fail "halt did not end the run"
grep -q '"kind":"end","term":"\[\]","status":"final"' "$trace" || fail "controller 3 end: $(tail -1 "$trace")"
# An older main file (Examples/ElevatorXterm) starts the old simulator
# manager itself in an xterm: it runs as our simulator, no terminal.
trace="$E2E_TMP/xterm.jsonl"
"$INDIGOLOGD" tests/legacy/gen2002/Examples/ElevatorXterm/main_swi.pl --controller 1 --trace "$trace" \
  </dev/null >"$E2E_TMP/out4" 2>"$E2E_TMP/log4" || fail "xterm main: exit $? (log: $(cat "$E2E_TMP/log4"))"
grep -q "device simulator starting: $BUILD_DIR/indigolog-simulator host=127.0.0.1 port=[0-9]* debug=1\$" "$E2E_TMP/log4" \
  || fail "the xterm command was not made ours: $(grep starting "$E2E_TMP/log4")"
expect_eq "xterm main actions" \
  "down open off(2) close up up up open off(5) close down down down down open" \
  "$(trace_terms action "$trace")"
pass "2002-2015 elevator tree"
