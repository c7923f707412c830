# Shared by tests/e2e/mqtt/*.sh (sourced, not a test itself): a real
# mosquitto broker on a free loopback port, started and stopped by the
# test, and indigologd agents connected to it. Skips (exit 0, saying so)
# when mosquitto is not installed; scripts/setup.sh and CI install it.
set -euo pipefail

: "${SOURCE_DIR:=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../../.." && pwd)}"
: "${INDIGOLOGD:=$SOURCE_DIR/build/indigologd}"
cd "$SOURCE_DIR"

MOSQUITTO=$(command -v mosquitto || ls /usr/sbin/mosquitto 2>/dev/null || true)
if [ -z "$MOSQUITTO" ] || ! command -v mosquitto_sub >/dev/null || ! command -v mosquitto_pub >/dev/null; then
    echo "SKIP: mosquitto and mosquitto-clients are not installed (scripts/setup.sh installs them)"
    exit 0
fi

WORK=$(mktemp -d "${TMPDIR:-/tmp}/e2e-mqtt.XXXXXX")
BROKER_PID=""
BROKER_PORT=""
AGENT_PIDS=()

cleanup() {
    for pid in "${AGENT_PIDS[@]}"; do
        kill "$pid" 2>/dev/null || true
        wait "$pid" 2>/dev/null || true
    done
    [ -n "$BROKER_PID" ] && kill "$BROKER_PID" 2>/dev/null && wait "$BROKER_PID" 2>/dev/null || true
    [ -n "${KEEP_WORK:-}" ] && echo "kept $WORK" >&2 || rm -rf "$WORK"
}
trap cleanup EXIT

fail() {
    echo "FAIL: $*" >&2
    for log in "$WORK"/*.err "$WORK"/mosquitto.log; do
        [ -f "$log" ] || continue
        echo "--- $log (last 25 lines) ---" >&2
        tail -n 25 "$log" >&2
    done
    exit 1
}
pass() { echo "PASS: $*"; }
expect_eq() {  # WHAT EXPECTED ACTUAL
    [ "$2" = "$3" ] || fail "$1: expected [$2], got [$3]"
}

free_port() {
    python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# start_broker: mosquitto on BROKER_PORT (picked on the first call, kept on
# later ones so that a restart is the same broker address), persistent
# sessions in $WORK/broker/ (as the user running the test: mosquitto
# started as root would otherwise become the user `mosquitto`, who cannot
# write there). A port picked here may be taken before mosquitto binds it
# (tests run in parallel): then another one is picked, on the first start.
start_broker() {
    local attempt
    if [ -n "$BROKER_PORT" ]; then
        start_broker_on_port || fail "mosquitto exited at start"
        return 0
    fi
    for attempt in 1 2 3 4 5; do
        BROKER_PORT=$(free_port)
        start_broker_on_port && return 0
        echo "mosquitto could not start on $BROKER_PORT (attempt $attempt); another port" >&2
    done
    fail "mosquitto did not start on any of 5 ports"
}

# start_broker_on_port: mosquitto on BROKER_PORT; fails when it exits.
start_broker_on_port() {
    mkdir -p "$WORK/broker"
    cat >"$WORK/broker/mosquitto.conf" <<CONF
listener $BROKER_PORT 127.0.0.1
allow_anonymous true
set_tcp_nodelay true
user $(id -un)
persistence true
persistence_location $WORK/broker/
log_dest file $WORK/mosquitto.log
log_type all
CONF
    "$MOSQUITTO" -c "$WORK/broker/mosquitto.conf" >/dev/null 2>&1 &
    BROKER_PID=$!
    for _ in $(seq 1 100); do
        if mosquitto_pub -h 127.0.0.1 -p "$BROKER_PORT" -t 'e2e/ping' -m ping -q 1 2>/dev/null; then return 0; fi
        kill -0 "$BROKER_PID" 2>/dev/null || { wait "$BROKER_PID" 2>/dev/null || true; return 1; }
        sleep 0.1
    done
    fail "mosquitto did not listen on $BROKER_PORT"
}

# stop_broker: SIGTERM (it saves its sessions) and wait.
stop_broker() {
    kill "$BROKER_PID"
    wait "$BROKER_PID" 2>/dev/null || true
    BROKER_PID=""
}

# start_agent NAME FILE [ARGS...]: indigologd on the broker, trace in
# $WORK/NAME.jsonl, log in $WORK/NAME.err; its pid in AGENT_PID.
start_agent() {
    local name=$1 file=$2
    shift 2
    [ -x "$INDIGOLOGD" ] || fail "no daemon at $INDIGOLOGD"
    "$INDIGOLOGD" "$file" --mqtt "127.0.0.1:$BROKER_PORT" --agent-name "$name" \
        --trace "$WORK/$name.jsonl" "$@" >"$WORK/$name.out" 2>"$WORK/$name.err" &
    AGENT_PID=$!
    AGENT_PIDS+=("$AGENT_PID")
}

# wait_log NAME PATTERN [SECONDS]: until the agent's log has PATTERN.
wait_log() {
    local limit=$(( ${3:-30} * 10 ))
    for _ in $(seq 1 "$limit"); do
        grep -q -- "$2" "$WORK/$1.err" 2>/dev/null && return 0
        sleep 0.1
    done
    fail "$1 never logged [$2]"
}

# wait_exit PID WHAT [SECONDS]: the process ends with status 0.
wait_exit() {
    local limit=$(( ${3:-60} * 10 )) status
    for _ in $(seq 1 "$limit"); do
        kill -0 "$1" 2>/dev/null || break
        sleep 0.1
    done
    kill -0 "$1" 2>/dev/null && fail "$2 still running"
    set +e
    wait "$1"
    status=$?
    set -e
    expect_eq "exit status of $2" 0 "$status"
}

# retained_status NAME: the agent's retained status payload, as a new
# subscriber sees it.
retained_status() {
    mosquitto_sub -h 127.0.0.1 -p "$BROKER_PORT" -t "indigologd/$1/status" -C 1 -W 5 2>/dev/null || true
}

# wait_state NAME STATE [SECONDS]: until the retained status says STATE.
wait_state() {
    local limit=$(( ${3:-30} * 2 ))
    for _ in $(seq 1 "$limit"); do
        [[ "$(retained_status "$1")" == *"\"state\":\"$2\""* ]] && return 0
        sleep 0.5
    done
    fail "the retained status of $1 never said $2 (last: $(retained_status "$1"))"
}

# records FILE KIND: the term of each record of KIND, one a line.
records() {
    python3 -c '
import json, sys
for line in open(sys.argv[1]):
    r = json.loads(line)
    if r["kind"] == sys.argv[2]:
        print(r["term"] + ("\t" + r["source"] if "source" in r else ""))
' "$1" "$2"
}
