#!/usr/bin/env bash
# Every command of docs/tutorial.md, run as written from docs/tutorial/,
# with the outcomes the tutorial states.
source "$(dirname "$0")/../exog/lib/port.sh"
cd "$SOURCE_DIR/docs/tutorial"
actions() { python3 -c '
import json, sys
print(" ".join(r["term"] for r in map(json.loads, open(sys.argv[1])) if r["kind"] == "action"))' "$1"; }

# 1. hello
"$INDIGOLOGD" hello.pl 2>"$WORK/hello.err" || fail "hello.pl exited $?"
grep -q "action 1: say(hello) \[internal\]" "$WORK/hello.err" || fail "hello: no say(hello)"
grep -q "run ended: final after 1 domain actions" "$WORK/hello.err" || fail "hello: not final"

# 3. sensing
"$INDIGOLOGD" coffee.pl --controller 1 --sensing pot-empty.txt --trace "$WORK/run.jsonl" 2>"$WORK/c1.err" ||
  fail "controller 1 exited $?"
expect_eq "controller 1 (pot empty)" "check_pot brew fill go(office(2)) give(2)" "$(actions "$WORK/run.jsonl")"
grep -q '"term":"check_pot".*"outcome":"empty"' "$WORK/run.jsonl" || fail "no outcome in the trace"
printf 'check_pot full\n' >"$WORK/full.txt"
"$INDIGOLOGD" coffee.pl --controller 1 --sensing "$WORK/full.txt" --trace "$WORK/full.jsonl" 2>/dev/null
expect_eq "controller 1 (pot full)" "check_pot fill go(office(2)) give(2)" "$(actions "$WORK/full.jsonl")"
grep -q "Warning" "$WORK/c1.err" && fail "coffee.pl loads with warnings: $(grep -A2 Warning "$WORK/c1.err")"

# 4. exogenous events over the port
start_daemon coffee.pl --controller 2 --sensing pots.txt
expect_eq "order reply" "ok order(3)" "$(send 'order(3).\n')"
expect_eq "refused reply" "error not an exogenous action: fly(me)" "$(send 'fly(me).\n')"
for _ in $(seq 1 100); do
  grep -q '"term":"go(kitchen)"' "$WORK/trace.jsonl" && break; sleep 0.1
done
stop_daemon_with_halt
expect_eq "service actions" "check_pot fill go(office(3)) give(3) go(kitchen)" "$(actions "$WORK/trace.jsonl")"

# 5. search
set +e
"$INDIGOLOGD" coffee.pl --program '[pi(p, place, go(p)), ?(loc = office(3))]' 2>"$WORK/nosearch.err"
code=$?
set -e
expect_eq "without search: exit" 1 "$code"
grep -q "action 1: go(office(1))" "$WORK/nosearch.err" || fail "without search: not office(1) first"
"$INDIGOLOGD" coffee.pl --controller 3 --trace "$WORK/search.jsonl" 2>/dev/null || fail "search exited $?"
expect_eq "with search" "go(office(3))" "$(actions "$WORK/search.jsonl")"
echo "PASS: the tutorial runs as written"
