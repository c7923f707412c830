#!/usr/bin/env bash
# The external reaction benchmark: a client sends ping(I) on the exogenous
# port; the domain (reaction_domain.pl) answers with pong(I), an action of
# its own device (reaction_device), which stamps the moment it receives the
# order. Client and device both read CLOCK_MONOTONIC: the reaction is the
# device's stamp minus the client's stamp taken right before sending.
#
#   reaction_us_idle_p50/p99  the agent is waiting (interrupt(true, wait))
#   reaction_us_busy_p50/p99  the agent is in a search that never ends
#   reaction_us_relay_p50/p99 the harness's floor: the same client and
#                             stamping through reaction_relay, which relays
#                             each ping as its pong without any reasoning
#   first_action_ms           daemon process started to pong(0) on the device
#                             (the best of the runs)
#
# EVENTS pings per mode (default 500), GAP_MS between them (default 4).
set -euo pipefail
cd "$(dirname "$0")/../.."
daemon=${INDIGOLOGD:-build/indigologd}
device=${REACTION_DEVICE:-${BUILD_DIR:-build}/tests/bench/reaction_device}
relay=${REACTION_RELAY:-${BUILD_DIR:-build}/tests/bench/reaction_relay}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$daemon" "$device" "$tmp" "${EVENTS:-500}" "${GAP_MS:-4}" "${MODES:-idle busy relay}" "$relay" <<'PY'
import os, random, signal, socket, subprocess, sys, time

daemon, device, tmp, events, gap_ms, modes = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), float(sys.argv[5]), sys.argv[6].split()
relay = sys.argv[7]

def stamps_of(path):
    out = {}
    try:
        with open(path) as f:
            for line in f:
                code, _, ns = line.rstrip("\n").rpartition(" ")
                if code and ns.isdigit():
                    out.setdefault(code, int(ns))
    except FileNotFoundError:
        pass
    return out

def pick(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, max(0, (q * len(v) + 99) // 100 - 1))]

first_action = []
for mode in modes:
    stamps = os.path.join(tmp, mode + ".stamps")
    port = 20000 + random.randrange(12000)  # below the ephemeral range (32768-)
    if mode == "relay":
        cmd = [relay, str(port), stamps]
    else:
        cmd = [daemon, "tests/bench/reaction_domain.pl", "--program", mode,
               "--exog-port", str(port), "--trace", os.path.join(tmp, mode + ".trace"),
               "--log-level", "warn",
               "--device", "pongdev=%s stamps=%s" % (device, stamps),
               "--route", "pong(_)=pongdev"]
    log = open(os.path.join(tmp, mode + ".log"), "w")
    started = time.monotonic_ns()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=log)
    try:
        deadline = time.time() + 20
        while "pong(0)" not in stamps_of(stamps):
            if proc.poll() is not None or time.time() > deadline:
                sys.stderr.write("reaction bench (%s): no first action\n" % mode)
                sys.stderr.write(open(os.path.join(tmp, mode + ".log")).read())
                sys.exit(1)
            time.sleep(0.001)
        if mode != "relay":
            first_action.append((stamps_of(stamps)["pong(0)"] - started) / 1e6)
        sock = None
        while sock is None:
            try:
                sock = socket.create_connection(("127.0.0.1", port), timeout=10)
            except OSError:
                if time.time() > deadline: raise
                time.sleep(0.005)
        sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        reader = sock.makefile("r")
        time.sleep(0.2)  # let the agent settle into its wait or its search
        sent = {}
        for i in range(1, events + 1):
            line = b"ping(%d)\n" % i
            t = time.monotonic_ns()
            sock.sendall(line)
            sent[i] = t
            reply = reader.readline()
            if not reply.startswith("ok"):
                sys.stderr.write("reaction bench: reply %r\n" % reply)
            time.sleep(gap_ms / 1000.0)
        time.sleep(0.2)
        sock.close()
    finally:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
    got = stamps_of(stamps)
    lat = [(got["pong(%d)" % i] - t) / 1000.0 for i, t in sent.items() if "pong(%d)" % i in got]
    print("reaction_%s_events: %d events" % (mode, len(sent)))
    print("reaction_%s_answered: %d events" % (mode, len(lat)))
    if lat:
        print("reaction_us_%s_p50: %.1f us" % (mode, pick(lat, 50)))
        print("reaction_us_%s_p99: %.1f us" % (mode, pick(lat, 99)))
        print("reaction_us_%s_max: %.1f us" % (mode, max(lat)))
if first_action:
    print("first_action_ms: %.1f ms" % min(first_action))
PY
