#!/usr/bin/env bash
# Log lines carry the date (issue 12, item 8): ISO 8601 in UTC with
# milliseconds, as the trace's times, e.g. 2026-12-15T08:02:38.825Z.
source "$(dirname "$0")/../lib/common.sh"
"$INDIGOLOGD" docs/tutorial/hello.pl --log-level debug 2>"$E2E_TMP/err" || fail "the run failed"
[ "$(wc -l <"$E2E_TMP/err")" -ge 2 ] || fail "too few log lines: $(cat "$E2E_TMP/err")"
bad=$(grep -Ev '^[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}\.[0-9]{3}Z (ERROR|WARN |INFO |DEBUG) ' "$E2E_TMP/err" || true)
[ -z "$bad" ] || fail "log lines without an ISO 8601 time: $bad"
today=$(date -u +%Y-%m-%d)
yesterday=$(date -u -d '1 day ago' +%Y-%m-%d)  # a run across midnight
grep -qE "^($today|$yesterday)T" "$E2E_TMP/err" || fail "the date is not today's: $(head -1 "$E2E_TMP/err")"
pass "log lines carry the date"
