#!/usr/bin/env bash
# Real traces of several kinds of run are valid against docs/trace.schema.json.
source "$(dirname "$0")/../exog/lib/port.sh"
schema="$SOURCE_DIR/docs/trace.schema.json"
python=/usr/bin/python3
"$python" -c 'import jsonschema' 2>/dev/null || fail "python3-jsonschema is not installed (scripts/setup.sh)"
traces=()

"$INDIGOLOGD" domains/elevator/elevator.pl --trace "$WORK/default.jsonl" 2>/dev/null || fail "default run"
traces+=("$WORK/default.jsonl")
"$INDIGOLOGD" domains/elevator/main_swi.pl --controller 4 --trace "$WORK/device.jsonl" 2>/dev/null || fail "device run"
traces+=("$WORK/device.jsonl")
"$INDIGOLOGD" docs/tutorial/coffee.pl --program '[pi(p, place, go(p)), ?(loc = office(3))]' \
  --trace "$WORK/failed.jsonl" 2>/dev/null && fail "the failing program did not fail"
traces+=("$WORK/failed.jsonl")

start_daemon domains/elevator/elevator.pl --controller 6
send 'on(4).\ndebug\n' >/dev/null
for _ in $(seq 1 100); do grep -q '"kind":"debug"' "$WORK/trace.jsonl" && break; sleep 0.1; done
stop_daemon_with_halt
mv "$WORK/trace.jsonl" "$WORK/debug.jsonl"
traces+=("$WORK/debug.jsonl")

# pause and resume from the port, taking effect between two steps.
start_daemon tests/e2e/exog/slow_agent.pl --program 'while(true, [?(spin(0.05)), step(1)])'
send 'pause\n' >/dev/null
for _ in $(seq 1 100); do grep -q '"kind":"pause"' "$WORK/trace.jsonl" && break; sleep 0.1; done
grep -q '"kind":"pause"' "$WORK/trace.jsonl" || fail "no pause record"
send 'resume\n' >/dev/null
for _ in $(seq 1 100); do grep -q '"kind":"resume"' "$WORK/trace.jsonl" && break; sleep 0.1; done
stop_daemon_with_halt
traces+=("$WORK/trace.jsonl")

"$python" - "$schema" "${traces[@]}" <<'PY' || fail "a trace does not match the schema"
import json, sys, jsonschema
schema = json.load(open(sys.argv[1]))
validator = jsonschema.Draft202012Validator(schema)
kinds = set()
for path in sys.argv[2:]:
    lines = open(path).read().splitlines()
    assert lines, path + " is empty"
    for number, line in enumerate(lines, 1):
        record = json.loads(line)
        errors = list(validator.iter_errors(record))
        if errors:
            sys.exit("%s:%d: %s" % (path, number, errors[0].message))
        assert record["seq"] == number, "%s:%d: seq %s" % (path, number, record["seq"])
        kinds.add(record["kind"])
    assert json.loads(lines[-1])["kind"] == "end", path + " does not end with an end record"
    assert json.loads(lines[0])["kind"] == "start", path + " does not begin with a start record"
expected = {"start", "pause", "resume", "action", "exog", "system", "device", "debug", "end"}
missing = expected - kinds
assert not missing, "no record of kind %s in the traces" % sorted(missing)
print("checked", len(sys.argv) - 2, "traces, kinds:", " ".join(sorted(kinds)))
PY
echo "PASS: traces match docs/trace.schema.json"
