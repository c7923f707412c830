#!/usr/bin/env bash
# Devices from the command line (issue 12, item 7): on a bare domain file,
# the only --device gets every action; --route PATTERN=NAME sends the
# actions PATTERN subsumes to NAME (first match wins, before the
# application's how_to_execute/3); an application with how_to_execute/3
# keeps its own routing; a bad pattern or a route to a device that does
# not run is a usage error (exit 2). Before, --device started the device
# and sent it nothing.
source "$(dirname "$0")/../lib/common.sh"
sim="$BUILD_DIR/indigolog-simulator default=ok"
cat > "$E2E_TMP/bare.pl" <<'PL'
% A bare domain: no how_to_execute/3, no devices of its own.
prim_action(look(N)) :- member(N, [1, 2]).
prim_action(move).
poss(_, true).
proc(main, [look(1), move, look(2)]).
PL
{ cat "$E2E_TMP/bare.pl"; echo 'how_to_execute(A, internal, A).'; } > "$E2E_TMP/routed.pl"

# devices TRACE: "action@device ..." in order.
devices() {
  python3 - "$1" <<'PY'
import json, sys
print(" ".join(r["term"] + "@" + r["device"] for r in map(json.loads, open(sys.argv[1])) if r["kind"] == "action"))
PY
}
run() {  # NAME ARGS...: a run with its trace in $E2E_TMP/NAME.jsonl
  local name=$1; shift
  timeout 60 "$INDIGOLOGD" "$@" --trace "$E2E_TMP/$name.jsonl" >"$E2E_TMP/$name.out" 2>"$E2E_TMP/$name.err" </dev/null
}

run only "$E2E_TMP/bare.pl" --device "robot=$sim" || fail "only device: $(cat "$E2E_TMP/only.err")"
expect_eq "the only device gets every action" "look(1)@robot move@robot look(2)@robot" "$(devices "$E2E_TMP/only.jsonl")"

run routes "$E2E_TMP/bare.pl" --device "lamp=$sim" --device "arm=$sim" --route 'look(_)=lamp' --route 'move=arm' \
  || fail "routes: $(cat "$E2E_TMP/routes.err")"
expect_eq "routed by pattern" "look(1)@lamp move@arm look(2)@lamp" "$(devices "$E2E_TMP/routes.jsonl")"

# First match wins; what no route names stays on internal with two devices.
run first "$E2E_TMP/bare.pl" --device "lamp=$sim" --device "arm=$sim" --route 'look(2)=arm' --route 'look(_)=lamp' \
  || fail "first match: $(cat "$E2E_TMP/first.err")"
expect_eq "first match, rest internal" "look(1)@lamp move@internal look(2)@arm" "$(devices "$E2E_TMP/first.jsonl")"

# The application's how_to_execute/3 routes what --route does not name.
run app "$E2E_TMP/routed.pl" --device "robot=$sim" --route 'move=robot' || fail "app rules: $(cat "$E2E_TMP/app.err")"
expect_eq "how_to_execute/3 kept" "look(1)@internal move@robot look(2)@internal" "$(devices "$E2E_TMP/app.jsonl")"

status=0; run bad "$E2E_TMP/bare.pl" --device "robot=$sim" --route 'look(=robot' || status=$?
expect_eq "a pattern that is no term: exit" 2 "$status"
grep -q -- "--route.*look(.*not a Prolog term" "$E2E_TMP/bad.err" || fail "no error naming the pattern: $(cat "$E2E_TMP/bad.err")"

status=0; run nowhere "$E2E_TMP/bare.pl" --device "robot=$sim" --route 'look(_)=lamp' || status=$?
expect_eq "a route to no device: exit" 2 "$status"
grep -q "the device \`lamp\`, which does not run (devices: internal, robot)" "$E2E_TMP/nowhere.err" \
  || fail "no error naming the devices: $(cat "$E2E_TMP/nowhere.err")"

status=0; run shape "$E2E_TMP/bare.pl" --route 'look(_)' || status=$?
expect_eq "a route without a device: exit" 2 "$status"
pass "--device and --route route a bare domain's actions"
