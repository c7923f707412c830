#!/usr/bin/env bash
# Issue 15: --resume refuses a journal of another application (another
# --program, changed files, a changed file the application loads, not a
# journal at all) with a clear error and
# exit 2, and ignores a torn last line.
source "$(dirname "$0")/lib/journal.sh"

j="$E2E_TMP/run.journal"
cp "$DOMAIN" "$E2E_TMP/count.pl"
"$INDIGOLOGD" "$E2E_TMP/count.pl" --route 'step(_)=internal' --program '[step(count), step(count)]' --journal "$j" 2>"$E2E_TMP/1.log" ||
  fail "first run: exit $? ($(tail -3 "$E2E_TMP/1.log"))"
head -1 "$j" | grep -q '"kind":"header"' || fail "no header record: $(head -1 "$j")"

status=0
"$INDIGOLOGD" "$E2E_TMP/count.pl" --route 'step(_)=internal' --program '[step(count)]' --journal "$j" --resume 2>"$E2E_TMP/2.log" || status=$?
expect_eq "exit status, another --program" 2 "$status"
grep -q 'belongs to another application.*--program' "$E2E_TMP/2.log" || fail "no clear error: $(cat "$E2E_TMP/2.log")"

echo "% changed" >> "$E2E_TMP/count.pl"
status=0
"$INDIGOLOGD" "$E2E_TMP/count.pl" --route 'step(_)=internal' --program '[step(count), step(count)]' --journal "$j" --resume 2>"$E2E_TMP/3.log" || status=$?
expect_eq "exit status, changed files" 2 "$status"
grep -q 'files have changed' "$E2E_TMP/3.log" || fail "no clear error: $(cat "$E2E_TMP/3.log")"

echo '{"not":"a journal"}' > "$E2E_TMP/other.journal"
status=0
"$INDIGOLOGD" "$E2E_TMP/count.pl" --route 'step(_)=internal' --journal "$E2E_TMP/other.journal" --resume 2>"$E2E_TMP/4.log" || status=$?
expect_eq "exit status, not a journal" 2 "$status"
grep -q 'cannot resume' "$E2E_TMP/4.log" || fail "no clear error: $(cat "$E2E_TMP/4.log")"

# A file the application loads (not named on the command line) changed:
# refused too. main.pl consults the domain, as legacy main files do.
mkdir -p "$E2E_TMP/app"
cp "$DOMAIN" "$E2E_TMP/app/count.pl"
printf ':- consult(count).\n' > "$E2E_TMP/app/main.pl"
"$INDIGOLOGD" "$E2E_TMP/app/main.pl" --route 'step(_)=internal' --program '[step(count)]' --journal "$j" 2>"$E2E_TMP/7.log" ||
  fail "run of main.pl: exit $? ($(tail -3 "$E2E_TMP/7.log"))"
grep -q "\"loaded\":\[\"$E2E_TMP/app/count.pl\"\]" "$j" || fail "the loaded domain is not in the header: $(head -1 "$j")"
"$INDIGOLOGD" "$E2E_TMP/app/main.pl" --route 'step(_)=internal' --program '[step(count)]' --journal "$j" --resume 2>"$E2E_TMP/8.log" ||
  fail "resume of main.pl, nothing changed: exit $? ($(tail -3 "$E2E_TMP/8.log"))"
echo "% changed" >> "$E2E_TMP/app/count.pl"
status=0
"$INDIGOLOGD" "$E2E_TMP/app/main.pl" --route 'step(_)=internal' --program '[step(count)]' --journal "$j" --resume 2>"$E2E_TMP/9.log" || status=$?
expect_eq "exit status, a loaded file changed" 2 "$status"
grep -q 'a file the application loads has changed' "$E2E_TMP/9.log" || fail "no clear error: $(cat "$E2E_TMP/9.log")"

# A torn last line: ignored with a warning, and the run resumes (already
# final: both steps replayed, nothing sent again).
cp "$DOMAIN" "$E2E_TMP/count.pl"
"$INDIGOLOGD" "$E2E_TMP/count.pl" --route 'step(_)=internal' --program '[step(count), step(count)]' --journal "$j" 2>"$E2E_TMP/5.log"
printf '{"seq":99,"kind":"act' >> "$j"
"$INDIGOLOGD" "$E2E_TMP/count.pl" --route 'step(_)=internal' --program '[step(count), step(count)]' --journal "$j" --resume \
    --trace "$E2E_TMP/6.trace" 2>"$E2E_TMP/6.log" || fail "resume after a torn line: exit $? ($(tail -3 "$E2E_TMP/6.log"))"
grep -q 'cut short' "$E2E_TMP/6.log" || fail "the torn line was not reported: $(cat "$E2E_TMP/6.log")"
grep -q '"kind":"action"' "$E2E_TMP/6.trace" && fail "a replayed action was executed again: $(cat "$E2E_TMP/6.trace")"
grep -q '"kind":"end".*"final"' "$E2E_TMP/6.trace" || fail "not final: $(cat "$E2E_TMP/6.trace")"
pass "foreign journals refused (exit 2), a torn last line ignored"
