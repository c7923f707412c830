#!/usr/bin/env bash
# --check finds nothing in the domains and examples indigologd ships (no
# false alarms on proc abbreviations, pi names, findall_known, legacy names),
# and lists their controllers.
source "$(dirname "$0")/../lib/common.sh"

clean() {  # FILE CONTROLLERS
  local out="$E2E_TMP/out" rc=0
  "$INDIGOLOGD" --check "$1" >"$out" 2>"$E2E_TMP/err" || rc=$?
  [ "$rc" = 0 ] || fail "$1: exit $rc: $(cat "$out" "$E2E_TMP/err")"
  grep -q "^no findings$" "$out" || fail "$1: $(cat "$out")"
  grep -q "^controllers offered: $2" "$out" || fail "$1 controllers: $(cat "$out")"
}
clean domains/elevator/elevator.pl "1, 2, 3, 6, 4, 5"
clean domains/wumpus/main.pl "1"
clean docs/tutorial/coffee.pl "1, 2, 3"
clean tests/e2e/em/main_elevator_legacy.pl "1, 2, 3, 6, 4, 5"
pass "shipped domains are clean"
