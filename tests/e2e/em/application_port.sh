#!/usr/bin/env bash
# The EM listens where the application's server_port/1 says; when that port
# is taken it listens on a free one (with a warning) and the run goes on,
# since devices are always given the real address; --em-port wins over both.
source "$(dirname "$0")/../lib/common.sh"

port=$(( 22000 + RANDOM % 10000 ))  # below the ephemeral range (32768-)
EM_PORT=$port "$INDIGOLOGD" tests/e2e/em/main_fixed_port.pl --trace "$E2E_TMP/t1" 2>"$E2E_TMP/log1" </dev/null \
  || fail "exit $?: $(cat "$E2E_TMP/log1")"
grep -q "listening for devices on 127.0.0.1:$port\$" "$E2E_TMP/log1" || fail "not on the application's port: $(grep listening "$E2E_TMP/log1")"
grep -q '"kind":"end".*"status":"final"' "$E2E_TMP/t1" || fail "run 1 did not finish"

nc -l 127.0.0.1 "$port" >/dev/null 2>&1 &
holder=$!
sleep 0.3
EM_PORT=$port "$INDIGOLOGD" tests/e2e/em/main_fixed_port.pl --trace "$E2E_TMP/t2" 2>"$E2E_TMP/log2" </dev/null \
  || { kill $holder 2>/dev/null; fail "exit $? with the port taken: $(cat "$E2E_TMP/log2")"; }
kill $holder 2>/dev/null || true
grep -q "port $port is not free" "$E2E_TMP/log2" || fail "no warning for the taken port"
grep -q '"kind":"end".*"status":"final"' "$E2E_TMP/t2" || fail "run 2 did not finish"
expect_eq "same actions either way" "$(trace_terms action "$E2E_TMP/t1")" "$(trace_terms action "$E2E_TMP/t2")"

other=$(( port + 1 ))
EM_PORT=$port "$INDIGOLOGD" tests/e2e/em/main_fixed_port.pl --em-port "$other" 2>"$E2E_TMP/log3" </dev/null \
  || fail "exit $? with --em-port"
grep -q "listening for devices on 127.0.0.1:$other\$" "$E2E_TMP/log3" || fail "--em-port not used"
pass "the application's EM port"
