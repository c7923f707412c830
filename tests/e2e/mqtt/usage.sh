#!/usr/bin/env bash
# --mqtt and --agent-name mistakes are usage errors (exit 2, said why); an
# application with MQTT declarations runs without --mqtt, with a warning.
source "$(dirname "$0")/../lib/common.sh"

usage_error() {  # WHAT EXPECTED_LOG ARGS...
    local what=$1 expected=$2 status
    shift 2
    set +e
    timeout 20 "$INDIGOLOGD" "$@" >/dev/null 2>"$E2E_TMP/err"
    status=$?
    set -e
    expect_eq "exit status for $what" 2 "$status"
    grep -q -- "$expected" "$E2E_TMP/err" || fail "$what: no [$expected] in: $(cat "$E2E_TMP/err")"
}

usage_error "a port that is no number" "the port of \`localhost:x\` is not a number" \
    domains/team/asker.pl --mqtt localhost:x
usage_error "an agent name with a slash" "cannot be an agent's name" \
    domains/team/asker.pl --mqtt localhost:1883 --agent-name a/b

cat >"$E2E_TMP/bad_filter.pl" <<'PL'
mqtt_subscribe('team/#/calls').
prim_action(a).
poss(a, true).
proc(main, a).
PL
usage_error "a bad topic filter" "\`team/#/calls\` is no topic filter" "$E2E_TMP/bad_filter.pl" --mqtt localhost:1883

# Without --mqtt: a warning, and the run goes on (its mqtt actions fail).
timeout 20 "$INDIGOLOGD" domains/team/answerer.pl --program 'thanks' >/dev/null 2>"$E2E_TMP/err" \
    || fail "the answerer did not run without a broker: $(cat "$E2E_TMP/err")"
grep -q "declares mqtt_subscribe/1 or mqtt_action/3, but no --mqtt" "$E2E_TMP/err" || fail "no warning: $(cat "$E2E_TMP/err")"
pass "--mqtt usage errors and the run without a broker"
