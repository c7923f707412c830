# Shared by tests/e2e/lifecycle/*.sh (sourced): the domain, the simulator as
# a real device, waits that fail the test when they time out.
source "$(dirname "${BASH_SOURCE[0]}")/../../lib/common.sh"

DOMAIN="$SOURCE_DIR/tests/e2e/lifecycle/lifecycle_domain.pl"
TRACE="$E2E_TMP/trace.jsonl"
LOG="$E2E_TMP/daemon.err"

fail() {
  echo "FAIL: $*" >&2
  if [ -f "$LOG" ]; then echo "--- daemon stderr (last 30 lines) ---" >&2; tail -n 30 "$LOG" >&2; fi
  if [ -f "$TRACE" ]; then echo "--- trace (last 10 lines) ---" >&2; tail -n 10 "$TRACE" >&2; fi
  exit 1
}

# A main file routing every action to the simulator device `sim`.
with_device_main() {  # -> path of the main file
  cat > "$E2E_TMP/main.pl" <<PL
:- consult('$DOMAIN').
how_to_execute(A, sim, A).
PL
  echo "$E2E_TMP/main.pl"
}

# wait_for SECONDS DESCRIPTION COMMAND...: polls COMMAND every 50 ms.
wait_for() {
  local seconds=$1 what=$2; shift 2
  local tries=$(( seconds * 20 ))
  for _ in $(seq "$tries"); do
    "$@" >/dev/null 2>&1 && return 0
    sleep 0.05
  done
  fail "timed out after ${seconds}s waiting for $what"
}

# wait_exit PID SECONDS: sets EXIT_CODE to the exit status of PID (a child of
# this shell, so not in a $(...) subshell); fails the test when it is still
# running after SECONDS.
wait_exit() {
  local pid=$1 seconds=$2
  local tries=$(( seconds * 20 ))
  for _ in $(seq "$tries"); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.05
  done
  if kill -0 "$pid" 2>/dev/null; then
    kill -KILL "$pid" 2>/dev/null || true
    fail "the daemon was still running ${seconds}s later"
  fi
  EXIT_CODE=0
  wait "$pid" || EXIT_CODE=$?
}

alive() { kill -0 "$1" 2>/dev/null; }
not_alive() { ! kill -0 "$1" 2>/dev/null; }

# The value of FIELD in the trace's end record (empty: there is none).
end_field() {  # FIELD [FILE]
  python3 - "$1" "${2:-$TRACE}" <<'PY'
import json, sys
field, path = sys.argv[1], sys.argv[2]
for line in open(path):
    record = json.loads(line)
    if record["kind"] == "end":
        print(record.get(field, ""))
PY
}

# Fails unless every line of the trace is a JSON object and the last is the end record.
expect_well_formed_trace() {  # [FILE]
  python3 - "${1:-$TRACE}" <<'PY' || fail "the trace is not well formed"
import json, sys
records = [json.loads(line) for line in open(sys.argv[1])]
assert records and records[-1]["kind"] == "end", "no end record last"
assert [r["seq"] for r in records] == sorted(r["seq"] for r in records)
PY
}
