#!/usr/bin/env bash
# set_option(wait_step, 1) in a 2002-2015 main file: the cycle pauses a
# second after each executed action, as the legacy cycle did (its
# reference run: switch_on(hall), "Waiting at step 1 seconds",
# switch_on(porch), "Waiting at step 1 seconds", Success). The check is a
# lower bound only: at least 1 s between the two actions' trace records.
source "$(dirname "$0")/../lib/common.sh"

dir=tests/legacy/gen2002/Examples/WaitStep
trace="$E2E_TMP/trace.jsonl"
(cd "$dir" && timeout 30 "$INDIGOLOGD" main_swi.pl --trace "$trace" </dev/null >"$E2E_TMP/out" 2>"$E2E_TMP/log") \
  || fail "exit $? (log: $(cat "$E2E_TMP/log"))"
expect_eq "actions" "switch_on(hall) switch_on(porch)" "$(trace_terms action "$trace")"
gap=$(python3 - "$trace" <<'PY'
import json, sys, datetime
times = [datetime.datetime.fromisoformat(r["time"].replace("Z", "+00:00"))
         for r in map(json.loads, open(sys.argv[1])) if r["kind"] == "action"]
print(int((times[1] - times[0]).total_seconds() * 1000))
PY
)
[ "$gap" -ge 990 ] || fail "only ${gap} ms between the actions"
grep -q '"kind":"end","term":"\[\]","status":"final","history_length":2' "$trace" || fail "end"
pass "wait_step"
