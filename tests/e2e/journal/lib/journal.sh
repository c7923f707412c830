# Shared by tests/e2e/journal/*.sh (sourced): runs of the counting domain
# with a journal, a real device process (lib/counter_device.sh), SIGKILL
# and --resume.
source "$(dirname "${BASH_SOURCE[0]}")/../../lib/common.sh"
JDIR="$SOURCE_DIR/tests/e2e/journal/lib"
DOMAIN="$JDIR/count.pl"

# start_run TAG DELAY [ARGS...]: the daemon in the background (DAEMON_PID),
# journal $E2E_TMP/TAG.journal, device log $E2E_TMP/TAG.device, device pid in
# $E2E_TMP/TAG.pid; each start appends its stderr to TAG.log and writes
# TAG.N.trace. JOURNAL_ARGS (e.g. --journal-compact 6) are added to every start.
STARTS=0
read -r -a JOURNAL_EXTRA <<<"${JOURNAL_ARGS:-}"
start_run() {
  local tag=$1 delay=$2; shift 2
  STARTS=$((STARTS + 1))
  rm -f "$E2E_TMP/$tag.pid"
  "$INDIGOLOGD" "$DOMAIN" --journal "$E2E_TMP/$tag.journal" --resume \
      --trace "$E2E_TMP/$tag.$STARTS.trace" \
      --device "counter=bash $JDIR/counter_device.sh {host} {port} $E2E_TMP/$tag.device $E2E_TMP/$tag.pid $delay" \
      "${JOURNAL_EXTRA[@]}" "$@" 2>>"$E2E_TMP/$tag.log" </dev/null &
  DAEMON_PID=$!
}

# kill_run TAG: SIGKILL the daemon, then wait until its device is gone
# too (the next run's device must not race the old one over the log).
kill_run() {
  local tag=$1
  kill -9 "$DAEMON_PID" 2>/dev/null || true
  wait "$DAEMON_PID" 2>/dev/null || true
  if [ -s "$E2E_TMP/$tag.pid" ]; then
    local device; device=$(cat "$E2E_TMP/$tag.pid")
    for _ in $(seq 200); do kill -0 "$device" 2>/dev/null || break; sleep 0.02; done
    kill -9 "$device" 2>/dev/null || true
  fi
}

# finish_run TAG: waits (bounded) for the daemon to end by itself; EXIT is its status.
finish_run() {
  local tag=$1
  for _ in $(seq 600); do kill -0 "$DAEMON_PID" 2>/dev/null || break; sleep 0.05; done
  if kill -0 "$DAEMON_PID" 2>/dev/null; then
    kill_run "$tag"; fail "$tag: the resumed run did not end (log: $(tail -20 "$E2E_TMP/$tag.log"))"
  fi
  EXIT=0
  wait "$DAEMON_PID" || EXIT=$?
}

# port_of TAG: the exogenous port the current start listens on (the
# STARTS-th line of TAG.log saying so).
port_of() {
  local tag=$1 port
  for _ in $(seq 200); do
    port=$(grep -o 'exogenous port listening on 127.0.0.1:[0-9]*' "$E2E_TMP/$tag.log" 2>/dev/null | sed -n "${STARTS}p" | sed 's/.*://')
    [ -n "$port" ] && { echo "$port"; return; }
    sleep 0.05
  done
  fail "no exogenous port in the log: $(tail -5 "$E2E_TMP/$tag.log")"
}

# wait_end: waits (bounded) for DAEMON_PID to end by itself; fails unless it exits 0.
wait_end() {
  for _ in $(seq 1200); do kill -0 "$DAEMON_PID" 2>/dev/null || break; sleep 0.05; done
  kill -0 "$DAEMON_PID" 2>/dev/null && { kill -9 "$DAEMON_PID"; fail "the resumed run did not end"; }
  local status=0
  wait "$DAEMON_PID" || status=$?
  expect_eq "exit status" 0 "$status"
}
