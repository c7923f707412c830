#!/usr/bin/env bash
# The trace tells which run it is (issue 12, item 6): its first record is
# `start` (version, files, controller, projector, pid, ports: the EM's and
# the exogenous port's when it listens); --trace empties the file, so a
# second run leaves one run's records; --trace-append adds a second run,
# which begins with its own start record.
source "$(dirname "$0")/../lib/common.sh"
command -v nc >/dev/null || fail "nc (netcat-openbsd) is not installed"
trace="$E2E_TMP/trace.jsonl"
hello="$SOURCE_DIR/docs/tutorial/hello.pl"

# field FILE LINE EXPR: a Python expression on record LINE (1-based) as r.
field() {
  python3 - "$@" <<'PY'
import json, sys
r = json.loads(open(sys.argv[1]).read().splitlines()[int(sys.argv[2]) - 1])
print(eval(sys.argv[3]))
PY
}

"$INDIGOLOGD" "$hello" --trace "$trace" 2>"$E2E_TMP/1.err" || fail "first run: $(cat "$E2E_TMP/1.err")"
"$INDIGOLOGD" "$hello" --trace "$trace" --projector bat 2>"$E2E_TMP/2.err" || fail "second run"
expect_eq "records of one run (say(hello) and end after start)" 3 "$(wc -l <"$trace")"
expect_eq "first kind" start "$(field "$trace" 1 'r["kind"]')"
expect_eq "files" "['$hello']" "$(field "$trace" 1 'r["files"]')"
expect_eq "projector" bat "$(field "$trace" 1 'r["projector"]')"
expect_eq "version" "$("$INDIGOLOGD" --version | awk '{print $2}')" "$(field "$trace" 1 'r["version"]')"
[ "$(field "$trace" 1 'r["pid"] > 1')" = True ] || fail "no pid: $(head -1 "$trace")"
expect_eq "no exogenous port" False "$(field "$trace" 1 '"exog" in r["ports"]')"
[ "$(field "$trace" 1 'r["ports"]["em"] > 0')" = True ] || fail "no EM port: $(head -1 "$trace")"

# --trace-append: a second run after the first, seq from 1 again.
"$INDIGOLOGD" "$hello" --trace "$trace" --trace-append --program '[say(hello), say(hello)]' \
  2>"$E2E_TMP/3.err" || fail "appending run: $(cat "$E2E_TMP/3.err")"
expect_eq "records of two runs" 7 "$(wc -l <"$trace")"
expect_eq "second run's first kind" start "$(field "$trace" 4 'r["kind"]')"
expect_eq "second run's seq" 1 "$(field "$trace" 4 'r["seq"]')"
expect_eq "second run's program" "[say(hello), say(hello)]" "$(field "$trace" 4 'r["program"]')"

# With the exogenous port, its number and the controller are in the record
# (and it is still the first record, before the devices').
"$INDIGOLOGD" "$SOURCE_DIR/domains/elevator/main_swi.pl" --controller 4 --exog-port 0 --trace "$trace" \
  2>"$E2E_TMP/4.err" &
daemon=$!
for _ in $(seq 100); do grep -q 'exogenous port listening' "$E2E_TMP/4.err" && break; sleep 0.1; done
port=$(grep -o 'exogenous port listening on 127.0.0.1:[0-9]*' "$E2E_TMP/4.err" | sed 's/.*://')
[ -n "$port" ] || { kill $daemon; fail "no exogenous port in the log"; }
for _ in $(seq 300); do kill -0 $daemon 2>/dev/null || break; sleep 0.1; done
kill -0 $daemon 2>/dev/null && { kill $daemon; fail "the elevator run did not end"; }
wait $daemon || fail "the elevator run failed: $(tail -5 "$E2E_TMP/4.err")"
expect_eq "first kind with devices" start "$(field "$trace" 1 'r["kind"]')"
expect_eq "exogenous port" "$port" "$(field "$trace" 1 'r["ports"]["exog"]')"
expect_eq "controller" 4 "$(field "$trace" 1 'r["controller"]')"
grep -q '"kind":"device"' "$trace" || fail "no device records after the start record"
pass "the trace begins with its start record; --trace empties, --trace-append adds"
