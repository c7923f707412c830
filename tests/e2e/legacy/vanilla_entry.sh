#!/usr/bin/env bash
# A vanilla main file whose main/0 reads the controller from the terminal
# and that has an entry point of its own (tests/legacy/gen2002/Examples/
# VanillaRoom): --controller answers main/0's read, or names the entry
# predicate, which runs before the devices start. The vanilla
# interpreter's terminal I/O comes from our stdin: an exogenous action (or
# nil) asked before every step and checked against exog_action/1, sensing
# outcomes read (end_of_file at the end of the input);
# start_interrupts/stop_interrupts are the application's own actions.
# Expected traces are those of the 2002-2015 vanilla interpreter on the
# same files and input (its main/0 read `busy.` first).
source "$(dirname "$0")/../lib/common.sh"

dir=tests/legacy/gen2002/Examples/VanillaRoom
room() {  # CONTROLLER INPUT-TEXT NAME [MAIN-FILE]
  printf "$2" >"$E2E_TMP/$3.in"
  (cd "$dir" && timeout 30 "$INDIGOLOGD" "${4:-main_swi.pl}" --controller "$1" --trace "$E2E_TMP/$3.jsonl" \
     <"$E2E_TMP/$3.in" >"$E2E_TMP/$3.out" 2>"$E2E_TMP/$3.log")
}
order() {  # FILE: actions and exogenous actions (!A), in trace order
  sed -n 's/.*"kind":"\(action\|exog\)","term":"\([^"]*\)".*/\1 \2/p' "$1" |
    sed 's/^action //; s/^exog /!/' | paste -sd' ' -
}

# busy: main/0 reads it. The second `nil.` answers nothing (no exogenous
# action), `open.` is check_door's outcome.
room busy 'nil.\nwarmer.\nwarmer.\nnil.\nknock.\nnil.\nnil.\nopen.\nnil.\ncooler.\ncooler.\nnil.\nnil.\n' busy \
  || fail "busy: exit $? (log: $(cat "$E2E_TMP/busy.log"))"
expect_eq "busy" "start_interrupts !warmer !warmer fan(on) !knock check_door stop_interrupts" \
  "$(order "$E2E_TMP/busy.jsonl")"
# The same from the ECLiPSe main file (indigolog-vanilla_ecl: the same
# interpreter, not a file of the application's own).
room busy 'nil.\nwarmer.\nwarmer.\nnil.\nknock.\nnil.\nnil.\nopen.\nnil.\ncooler.\ncooler.\nnil.\nnil.\n' busy_ecl main_ecl.pl \
  || fail "busy, main_ecl.pl: exit $? (log: $(cat "$E2E_TMP/busy_ecl.log"))"
expect_eq "busy, main_ecl.pl" "start_interrupts !warmer !warmer fan(on) !knock check_door stop_interrupts" \
  "$(order "$E2E_TMP/busy_ecl.jsonl")"
grep -q '"term":"check_door","device":"vanilla","n":3,"outcome":"nil"' "$E2E_TMP/busy.jsonl" \
  || fail "busy: check_door outcome: $(grep check_door "$E2E_TMP/busy.jsonl")"
grep -q '"term":"stop_interrupts","device":"vanilla"' "$E2E_TMP/busy.jsonl" \
  || fail "stop_interrupts not executed by the application"
grep -q 'Executing controller: \*busy\*' "$E2E_TMP/busy.log" || fail "main/0 did not read --controller"
grep -qx 'fan(on)' "$E2E_TMP/busy.log" || fail "ask_execute/2 did not write the action"
grep -q '"kind":"end",.*"status":"final","history_length":7' "$E2E_TMP/busy.jsonl" \
  || fail "busy end: $(grep '"end"' "$E2E_TMP/busy.jsonl")"

# The higher interrupt (fan off) comes before the rest of the knock's
# body (beep), as with the legacy interpreter.
room busy 'nil.\nwarmer.\nwarmer.\nnil.\nknock.\nnil.\nopen.\ncooler.\ncooler.\nnil.\nnil.\nnil.\n' busy2 \
  || fail "busy2: exit $?"
expect_eq "busy2" "start_interrupts !warmer !warmer fan(on) !knock check_door !cooler !cooler fan(off) beep stop_interrupts" \
  "$(order "$E2E_TMP/busy2.jsonl")"

# calm: the input ends before check_door's outcome: end_of_file is the value.
room calm 'nil.\n' calm || fail "calm: exit $? (log: $(cat "$E2E_TMP/calm.log"))"
expect_eq "calm" "check_door" "$(order "$E2E_TMP/calm.jsonl")"
grep -q '"term":"check_door","device":"vanilla","n":1,"outcome":"end_of_file"' "$E2E_TMP/calm.jsonl" \
  || fail "calm: no end_of_file outcome: $(grep check_door "$E2E_TMP/calm.jsonl")"

# night: the file's own entry predicate (sets late, then indigolog).
room night 'nil.\nclosed.\n' night || fail "night: exit $? (log: $(cat "$E2E_TMP/night.log"))"
expect_eq "night" "check_door beep" "$(order "$E2E_TMP/night.jsonl")"

# Not one of main/0's answers: main/0 runs no program, neither do we.
code=0
room bogus '' bogus || code=$?
[ "$code" = 2 ] || fail "bogus: exit $code, expected 2 (log: $(cat "$E2E_TMP/bogus.log"))"
grep -q 'Sorry, you have to select' "$E2E_TMP/bogus.log" || fail "bogus: main/0 did not answer"
pass "vanilla entry points"
