#!/usr/bin/env bash
# --sensing scripts are read with the Prolog reader: outcomes may have blanks
# inside quotes and brackets; a line that does not read, has extra words or
# names no sensing action of the domain is refused with file:line (exit 2);
# lines never used are reported at the end.
source "$(dirname "$0")/../lib/common.sh"
source "$(dirname "$0")/lib/mistakes.sh"

script="$E2E_TMP/pot.txt"
printf "%% readings of the pot\ncheck_pot 'very low'\n\n# then\ncheck_pot   full\ncheck_pot f(x, y)\ncheck_pot [1, 2]\n" >"$script"
"$INDIGOLOGD" "$COFFEE" --controller sense --sensing "$script" --trace "$E2E_TMP/trace" 2>"$E2E_TMP/err" \
  || fail "exit $? ($(cat "$E2E_TMP/err"))"
grep -q '"term":"check_pot","device":"internal","n":1,"outcome":"'"'"'very low'"'"'"' "$E2E_TMP/trace" \
  || fail "quoted outcome: $(cat "$E2E_TMP/trace")"
grep -q '"term":"check_pot","device":"internal","n":2,"outcome":"full"' "$E2E_TMP/trace" \
  || fail "second outcome: $(cat "$E2E_TMP/trace")"
expect_eq "actions" "check_pot check_pot pick go(office(ann)) give(ann)" "$(trace_terms action "$E2E_TMP/trace")"
grep -q "WARN  sensing: $script:6: never used: check_pot f(x,y)" "$E2E_TMP/err" || fail "unused line 6: $(cat "$E2E_TMP/err")"
grep -q "WARN  sensing: $script:7: never used: check_pot \[1,2\]" "$E2E_TMP/err" || fail "unused line 7"
grep -q "never used: check_pot full" "$E2E_TMP/err" && fail "a used line reported unused"

refused() {  # CONTENT PATTERN
  local bad="$E2E_TMP/bad.txt" rc=0
  printf "check_pot full\n%s\n" "$1" >"$bad"
  "$INDIGOLOGD" "$COFFEE" --controller sense --sensing "$bad" --trace "$E2E_TMP/bad.jsonl" 2>"$E2E_TMP/bad.err" || rc=$?
  [ "$rc" = 2 ] || fail "[$1]: exit $rc, expected 2 ($(cat "$E2E_TMP/bad.err"))"
  grep -qE "$bad:2: .*$2" "$E2E_TMP/bad.err" || fail "[$1]: no [$bad:2: $2] in $(cat "$E2E_TMP/bad.err")"
  [ -s "$E2E_TMP/bad.jsonl" ] && grep -q '"kind":"action"' "$E2E_TMP/bad.jsonl" && fail "[$1]: the program ran"
  return 0
}
refused "look(3) on"        "look\(3\) is not a sensing action of the domain"
refused "check_pot full now" "extra words after the outcome"
refused "check_pot f(x,"     "does not read as \`Action Outcome\`"
refused "check_pot"          "expected \`Action Outcome\`, found only \`check_pot\`"
pass "sensing scripts read as Prolog terms"
