#!/usr/bin/env bash
# A 2024-25 application tree run unchanged: examples/elevator_sim/main.pl
# loads the system with `:- dir(indigolog, F), consult(F).`, asks for the
# standard simulator with load_devices/1, picks its control with main/0
# and read/1 (`:- initialization(main).`): the daemon takes the control
# from --controller and never reads stdin. Action traces checked exactly.
source "$(dirname "$0")/../lib/common.sh"

main=tests/legacy/gen2024/examples/elevator_sim/main.pl
simulator="$BUILD_DIR/indigolog-simulator"
# The daemon's stdin: open, never written to, never at end of file.
mkfifo "$E2E_TMP/stdin"
exec 3<>"$E2E_TMP/stdin"

run() {  # NAME CONTROL SCRIPT
  local name=$1 control=$2 script=$3
  timeout 30 "$INDIGOLOGD" "$main" --controller "$control" \
    --device "simulator=$simulator script=$script" --trace "$E2E_TMP/$name.jsonl" \
    <&3 >"$E2E_TMP/$name.out" 2>"$E2E_TMP/$name.log" \
    || fail "$name: exit $? (log: $(cat "$E2E_TMP/$name.log"))"
}

# dumb: sensing (outcomes of sense(A) through how_to_execute/3), fluent
# arguments of actions (sense_button(floor)), relational fluents.
script="$E2E_TMP/dumb.txt"
printf 'sense(sense_button(3)) false\nsense(sense_button(2)) true\nsense(sense_button(1)) true\n' >"$script"
run dumb dumb "$script"
expect_eq "dumb actions" \
  "sense_button(3) down sense_button(2) down sense_button(1) open off(1) close up open off(2) close up up up open off(5) close" \
  "$(trace_terms action "$E2E_TMP/dumb.jsonl")"
grep -q '"term":"sense_button(2)","device":"simulator","n":3,"outcome":"true"' "$E2E_TMP/dumb.jsonl" \
  || fail "sensing outcome not traced"
grep -q '"kind":"end",.*"status":"final"' "$E2E_TMP/dumb.jsonl" || fail "dumb end"
if grep -qi 'warning' "$E2E_TMP/dumb.log"; then fail "warnings: $(grep -i warning "$E2E_TMP/dumb.log")"; fi

# smart: interrupts, idle in ?(wait_exog_action); a call reported as
# button(6) (translate_exog/2) wakes it, then the 2024-25 system
# exogenous action halt_indi ends the run.
script="$E2E_TMP/smart.txt"
printf '@10 button(6)\n@14 halt_indi\n' >"$script"
run smart smart "$script"
expect_eq "smart actions" \
  "down open off(2) close up up up open off(5) close up open off(6) close" \
  "$(trace_terms action "$E2E_TMP/smart.jsonl")"
expect_eq "smart exogenous" "on(6) halt_indi" "$(trace_terms exog "$E2E_TMP/smart.jsonl")"
grep -q '"kind":"system","term":"halt_exec"' "$E2E_TMP/smart.jsonl" || fail "halt_indi did not halt"
grep -q '"kind":"end","term":"\[\]","status":"final"' "$E2E_TMP/smart.jsonl" || fail "smart end"

# debug_indi while waiting: one snapshot (the request leaves the history),
# then the agent waits on until stopped.
script="$E2E_TMP/debug.txt"
printf '@10 debug_indi\n' >"$script"
trace="$E2E_TMP/debug.jsonl"
"$INDIGOLOGD" "$main" --controller smart --device "simulator=$simulator script=$script" \
  --trace "$trace" <&3 >"$E2E_TMP/debug.out" 2>"$E2E_TMP/debug.log" &
daemon=$!
for _ in $(seq 100); do
  grep -q '"kind":"debug"' "$trace" 2>/dev/null && break
  sleep 0.1
done
sleep 0.5
kill -TERM "$daemon"
wait "$daemon" || fail "debug run: exit $?"
expect_eq "debug snapshots" 1 "$(grep -c '"kind":"debug"' "$trace")"
grep -q '"kind":"debug".*"history":"\[debug_indi' "$trace" || fail "snapshot without the request"
grep -q '"fluents":{.*"floor":"5"' "$trace" || fail "snapshot without fluent values"
expect_eq "debug actions" "down open off(2) close up up up open off(5) close" "$(trace_terms action "$trace")"
grep -q '"kind":"end",.*"status":"halted"' "$trace" || fail "debug run end: $(tail -1 "$trace")"
# break_indi while waiting pauses the agent (break_exec) until `resume`
# on the exogenous port; `halt` there then ends it.
script="$E2E_TMP/break.txt"
printf '@10 break_indi\n' >"$script"
trace="$E2E_TMP/break.jsonl"
"$INDIGOLOGD" "$main" --controller smart --exog-port 0 --device "simulator=$simulator script=$script" \
  --trace "$trace" <&3 >"$E2E_TMP/break.out" 2>"$E2E_TMP/break.log" &
daemon=$!
for _ in $(seq 100); do
  grep -q 'paused by the program' "$E2E_TMP/break.log" 2>/dev/null && break
  sleep 0.1
done
grep -q 'paused by the program' "$E2E_TMP/break.log" || fail "break_indi did not pause: $(cat "$E2E_TMP/break.log")"
port=$(sed -n 's/.*exogenous port listening on [0-9.]*:\([0-9]*\).*/\1/p' "$E2E_TMP/break.log")
exec 4<>"/dev/tcp/127.0.0.1/$port"
echo resume >&4
read -r reply <&4
expect_eq "resume reply" "ok resume" "$reply"
echo halt >&4
read -r reply <&4
expect_eq "halt reply" "ok halt" "$reply"
wait "$daemon" || fail "break run: exit $?"
expect_eq "break exogenous" "break_indi halt" "$(trace_terms exog "$trace")"
expect_eq "break system actions" "break_exec halt_exec" "$(trace_terms system "$trace")"
expect_eq "break actions" "down open off(2) close up up up open off(5) close" "$(trace_terms action "$trace")"
# Without --device, the standard name of load_devices([simulator]) runs our
# simulator (the file's own clause would have opened an xterm).
trace="$E2E_TMP/standard.jsonl"
"$INDIGOLOGD" "$main" --controller smart --trace "$trace" <&3 >"$E2E_TMP/standard.out" 2>"$E2E_TMP/standard.log" &
daemon=$!
for _ in $(seq 100); do
  grep -q '"kind":"action","term":"close","device":"simulator","n":10' "$trace" 2>/dev/null && break
  sleep 0.1
done
sleep 0.3
kill -TERM "$daemon"
wait "$daemon" || fail "standard device run: exit $?"
grep -q "device simulator starting: $BUILD_DIR/indigolog-simulator host=127.0.0.1 port=[0-9]*\$" "$E2E_TMP/standard.log" \
  || fail "not our simulator: $(grep starting "$E2E_TMP/standard.log")"
expect_eq "standard device actions" "down open off(2) close up up up open off(5) close" "$(trace_terms action "$trace")"
grep -q '"kind":"action","term":"down","device":"simulator","n":1' "$trace" || fail "not executed by the simulator"
pass "2024-25 elevator tree"
