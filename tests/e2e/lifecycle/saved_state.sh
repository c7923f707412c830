#!/usr/bin/env bash
# The build tree's daemon starts from the saved state of its own Prolog
# (build/indigologd.state) and runs an application exactly as the daemon
# that compiles the sources at start (INDIGOLOGD_NO_STATE=1): same actions,
# same end. A legacy main file too (the legacy layer is in the state).
source "$(dirname "$0")/../lib/common.sh"

run() {  # NAME ENV... -- ARGS...: one run, trace in $E2E_TMP/NAME.jsonl, log in NAME.log
  local name=$1; shift
  local envs=()
  while [ "$1" != "--" ]; do envs+=("$1"); shift; done
  shift
  env "${envs[@]}" timeout 60 "$INDIGOLOGD" "$@" --trace "$E2E_TMP/$name.jsonl" --log-level debug \
    2>"$E2E_TMP/$name.log" || fail "$name: exit $?: $(tail -3 "$E2E_TMP/$name.log")"
}

elevator="$SOURCE_DIR/domains/elevator/elevator.pl"
run state -u INDIGOLOGD_NO_STATE -u INDIGOLOGD_HOME -- "$elevator"
run sources -u INDIGOLOGD_HOME INDIGOLOGD_NO_STATE=1 -- "$elevator"
grep -q "started from the saved state $BUILD_DIR/indigologd.state" "$E2E_TMP/state.log" ||
  fail "the build tree's daemon did not start from its state: $(grep -i 'state\|Prolog sources' "$E2E_TMP/state.log")"
if grep -q "started from the saved state" "$E2E_TMP/sources.log"; then
  fail "INDIGOLOGD_NO_STATE=1 still started from the state"
fi
actions=$(trace_terms action "$E2E_TMP/state.jsonl")
[ -n "$actions" ] || fail "no action from the state's run"
expect_eq "actions, state and sources" "$(trace_terms action "$E2E_TMP/sources.jsonl")" "$actions"
grep -q '"kind":"end".*"status":"final"' "$E2E_TMP/state.jsonl" || fail "the state's run did not end final"

# A legacy main file (its own device, the legacy loader and devices layer).
main="$SOURCE_DIR/domains/elevator/main_swi.pl"
run legacy_state -u INDIGOLOGD_NO_STATE -u INDIGOLOGD_HOME -- "$main" --controller 4
run legacy_sources -u INDIGOLOGD_HOME INDIGOLOGD_NO_STATE=1 -- "$main" --controller 4
legacy=$(trace_terms action "$E2E_TMP/legacy_state.jsonl")
[ -n "$legacy" ] || fail "no action from the legacy main file's run"
expect_eq "legacy actions, state and sources" "$(trace_terms action "$E2E_TMP/legacy_sources.jsonl")" "$legacy"
# An application that defines a predicate the legacy layer imports into
# user (type_prolog/1, as the 2015 Wumpus-FLUX main_ecl.pl does): its own
# definition wins from the state too (a state's restored imports would
# refuse it: "No permission to redefine imported_procedure").
own="$(dirname "$0")/lib/own_type_prolog.pl"
run own_state -u INDIGOLOGD_NO_STATE -u INDIGOLOGD_HOME -- "$own"
run own_sources -u INDIGOLOGD_HOME INDIGOLOGD_NO_STATE=1 -- "$own"
expect_eq "own type_prolog/1, from the state" "say(ecl)" "$(trace_terms action "$E2E_TMP/own_state.jsonl")"
expect_eq "own type_prolog/1, from the sources" "say(ecl)" "$(trace_terms action "$E2E_TMP/own_sources.jsonl")"
# The first autoload of a run from the state uses the library index the
# state keeps (prolog/daemon/library_index.pl), not SWI's INDEX.pl read
# again; from the sources SWI reads it, as always. Same outcome of the call.
auto="$(dirname "$0")/lib/autoloads.pl"
run auto_state -u INDIGOLOGD_NO_STATE -u INDIGOLOGD_HOME -- "$auto"
run auto_sources -u INDIGOLOGD_HOME INDIGOLOGD_NO_STATE=1 -- "$auto"
expect_eq "first autoload from the state" "say(restored)" "$(trace_terms action "$E2E_TMP/auto_state.jsonl")"
expect_eq "first autoload from the sources" "say(read)" "$(trace_terms action "$E2E_TMP/auto_sources.jsonl")"
pass "the saved state runs applications as the sources do"
