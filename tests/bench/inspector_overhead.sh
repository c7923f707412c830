#!/usr/bin/env bash
# What --http-port costs the cycle (issue 14): the daemon's CPU time (user +
# system, so that a busy machine's waiting does not count) for a run of N
# plain actions (tests/bench/soak_domain.pl), less that of a run of none,
# per action: without the inspector, with it, and with it and a live stream
# reader attached. Best of 3 each. Prints `inspector_off_cpu_us_per_action`,
# `inspector_on_cpu_us_per_action`, `inspector_streamed_cpu_us_per_action`
# and the ratios to the first. INSPECTOR_BENCH_TRACE=1: every run also
# writes a trace (to /dev/null), so the ratio is the inspector's own cost
# (without a trace the inspector makes the trace records it keeps).
set -euo pipefail
: "${SOURCE_DIR:=$(cd "$(dirname "$0")/../.." && pwd)}"
: "${INDIGOLOGD:=$SOURCE_DIR/build/indigologd}"
export SOURCE_DIR INDIGOLOGD
export N=${INSPECTOR_BENCH_ACTIONS:-20000}
python3 - <<'PY'
import os, re, resource, subprocess, threading, time, urllib.request

daemon, domain, n = os.environ["INDIGOLOGD"], os.environ["SOURCE_DIR"] + "/tests/bench/soak_domain.pl", int(os.environ["N"])

def cpu_of(actions, mode):
    """CPU seconds of one daemon run of `actions` ticks (waits for `go` first)."""
    # Until a go, not for the next event: the go may come before the first
    # step (a loaded machine), and a plain wait would then wait for ever.
    args = [daemon, domain, "--log-level", "info", "--program", f"[while(gos < 1, wait), while(count < {actions}, tick)]"]
    args += ["--exog-port", "0"] if mode == "off" else ["--http-port", "0"]
    if os.environ.get("INSPECTOR_BENCH_TRACE"):
        args += ["--trace", "/dev/null"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    proc = subprocess.Popen(args, stderr=subprocess.PIPE, text=True)
    port, reader = None, None
    for line in proc.stderr:
        m = re.search(r"(exogenous port listening on 127.0.0.1:|inspector listening on http://127.0.0.1:)(\d+)", line)
        if m:
            port = int(m.group(2))
            break
    if mode == "streamed":
        # A reader thread of this process (not a child: its time is not counted).
        def read_stream():
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{port}/api/stream", timeout=60) as stream:
                    while stream.read(65536):
                        pass
            except Exception:
                pass
        reader = threading.Thread(target=read_stream, daemon=True)
        reader.start()
        time.sleep(0.3)
    if mode == "off":
        subprocess.run(["nc", "-N", "127.0.0.1", str(port)], input=b"go\n", stdout=subprocess.DEVNULL, timeout=20)
    else:
        urllib.request.urlopen(urllib.request.Request(f"http://127.0.0.1:{port}/api/exog", data=b"go"), timeout=20).read()
    for _ in proc.stderr:
        pass
    proc.wait()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    used = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return used

figures = {}
for mode in ("off", "on", "streamed"):
    base = min(cpu_of(0, mode) for _ in range(3))
    full = min(cpu_of(n, mode) for _ in range(3))
    figures[mode] = (full - base) * 1e6 / n
    print(f"inspector_{mode}_cpu_us_per_action: {figures[mode]:.2f} us")
print(f"inspector_on_ratio: {figures['on'] / figures['off']:.3f} ratio")
print(f"inspector_streamed_ratio: {figures['streamed'] / figures['off']:.3f} ratio")
PY
