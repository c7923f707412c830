#!/usr/bin/env bash
# Issue 15: a pause is journaled. A run paused on the exogenous port and
# then SIGKILLed starts paused again after --resume (it executes nothing
# until `resume` comes on the port); resumed, it ends final with every
# action executed exactly once.
source "$(dirname "$0")/lib/journal.sh"
command -v nc >/dev/null || fail "nc (netcat-openbsd) is not installed"

tag=paused
device_lines() { grep -c '' "$E2E_TMP/$tag.device" 2>/dev/null || echo 0; }

start_run "$tag" 0.05 --exog-port 0
port=$(port_of "$tag")
for _ in $(seq 400); do [ "$(device_lines)" -ge 5 ] && break; sleep 0.02; done
reply=$(printf 'pause\n' | timeout 20 nc -N 127.0.0.1 "$port" | head -1)
case "$reply" in ok*) ;; *) fail "reply to pause: $reply" ;; esac
sleep 0.5
kill_run "$tag"
before=$(device_lines)
[ "$before" -lt 40 ] || fail "the run did not pause: $before actions"

start_run "$tag" 0 --exog-port 0
port=$(port_of "$tag")
for _ in $(seq 200); do grep -q 'paused again' "$E2E_TMP/$tag.log" && break; sleep 0.05; done
grep -q 'paused again' "$E2E_TMP/$tag.log" || fail "the resumed run did not say it is paused: $(grep -i 'journal\|pause' "$E2E_TMP/$tag.log" | tail -5)"
sleep 1
expect_eq "actions executed while paused after the resume" "$before" "$(device_lines)"
reply=$(printf 'resume\n' | timeout 20 nc -N 127.0.0.1 "$port" | head -1)
case "$reply" in ok*) ;; *) fail "reply to resume: $reply" ;; esac
finish_run "$tag"
[ "$EXIT" -eq 0 ] || fail "the resumed run exited $EXIT (log: $(tail -20 "$E2E_TMP/$tag.log"))"
expected=$(for k in $(seq 0 39); do echo "step($k)"; done)
[ "$(cat "$E2E_TMP/$tag.device")" = "$expected" ] || fail "the device executed [$(paste -sd' ' "$E2E_TMP/$tag.device")]"
pass "paused, SIGKILLed, resumed paused; resume on the port: all 40 actions once"
