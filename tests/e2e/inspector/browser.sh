#!/usr/bin/env bash
# A real browser on the inspector (issue 14): Debian's chromium, headless,
# driven by browser_check.py over the DevTools pipe, loads the page of a
# running daemon, sees an action appear live after an event is posted, uses
# the event box, clicks Pause and sees the status change, and saves a
# screenshot: $BUILD_DIR/artifacts/inspector.png (CI keeps it; set
# INSPECTOR_SCREENSHOT=docs/inspector.png to refresh the README's).
# Without chromium (scripts/setup.sh installs it) the test is skipped (77).
source "$(dirname "$0")/lib/inspector.sh"

CHROMIUM=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$CHROMIUM" ]; then
    echo "SKIP: no chromium on this machine (scripts/setup.sh installs Debian's chromium)"
    exit 77
fi
mkdir -p "$BUILD_DIR/artifacts"
shot=$BUILD_DIR/artifacts/inspector.png
rm -f "$shot"

start_daemon "$AGENT"
until_json /api/state 'd["status"]' waiting
timeout 120 python3 "$SOURCE_DIR/tests/e2e/inspector/browser_check.py" "$CHROMIUM" "$HTTP_PORT" "$shot" \
    || fail "the browser check failed"
[ -s "$shot" ] || fail "no screenshot"
[ "$(head -c 8 "$shot" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "the screenshot is not a PNG"
# What the browser did, the daemon did.
grep -q '"kind":"exog","term":"press(kitchen)"' "$WORK/trace.jsonl" || fail "the event box's event is not in the trace"
# (The agent waits for an event: the pause record comes when the next step would.)
expect_eq "status after the click" paused "$(json_get /api/state 'd["status"]')"
if [ -n "${INSPECTOR_SCREENSHOT:-}" ]; then cp "$shot" "$INSPECTOR_SCREENSHOT"; fi
expect_eq "halt" $'200\nok halt' "$(http POST /api/control halt)"
wait_exit 0 "halt"
echo "PASS: chromium saw the inspector live; screenshot in $shot"
