#!/usr/bin/env bash
# Every benchmark, one `name: value unit` line per figure (issues name the
# targets). Builds first if needed. Machines here are noisy: run on an idle
# machine and compare figures from the same run.
#
#   scripts/bench.sh              all of them
#   scripts/bench.sh step exog    only those whose name contains a word given
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -f build/CMakeCache.txt ]; then cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null; fi
cmake --build build -j"$(nproc 2>/dev/null || echo 2)" >/dev/null
export INDIGOLOGD=$PWD/build/indigologd SOURCE_DIR=$PWD BUILD_DIR=$PWD/build

FILTER=("$@")
wanted() {  # NAME: run it when no filter is given, or when a filter word matches
  [ ${#FILTER[@]} -eq 0 ] && return 0
  for w in "${FILTER[@]}"; do case "$1" in *"$w"*) return 0 ;; esac; done
  return 1
}

# Figures printed as `name value` or `name: value [unit]` become `name: value unit`.
normalize() {
  awk '
    # a figure line has a name, a value and at most a unit (other lines are detail)
    /^[a-z0-9_]+:? +-?[0-9][0-9.e+]*( |$)/ && NF <= 3 {
      name = $1; sub(/:$/, "", name); value = $2; unit = $3
      if (unit == "") {
        if (name ~ /_us(_|$)/) unit = "us"
        else if (name ~ /_ms(_|$)/) unit = "ms"
        else if (name ~ /_per_s$/) unit = "1/s"
        else if (name ~ /rate|ratio/) unit = "ratio"
        else unit = "count"
      }
      printf "%s: %s %s\n", name, value, unit
    }'
}

run() {  # NAME COMMAND...
  local name=$1; shift
  wanted "$name" || return 0
  echo "# $name" >&2
  "$@" 2>/dev/null | normalize || echo "# $name failed" >&2
}

run step build/tests/bench/step_bench
# journal_step_us (the same loop with --journal, fdatasync per action) and resume_ms_100k.
run journal build/tests/bench/journal_bench
[ -x build/tests/bench/em_roundtrip_bench ] && run em build/tests/bench/em_roundtrip_bench
[ -x build/tests/bench/exog_ingest_bench ] && run exog build/tests/bench/exog_ingest_bench
[ -f tests/bench/exog_ingest_daemon.sh ] && run exog_daemon bash tests/bench/exog_ingest_daemon.sh
run interrupt bash tests/bench/interrupt_latency.sh
# reaction_us_idle_p50/p99, reaction_us_busy_p50/p99 and first_action_ms:
# ping(I) from a client to pong(I) on a device of the benchmark's own;
# reaction_us_relay_p50/p99: the same harness through a relay that does no
# reasoning (the floor of this machine's sockets and wake-ups).
run reaction bash tests/bench/reaction.sh
run inspector bash tests/bench/inspector_overhead.sh
# soak_rss_kb_100k, soak_rss_kb_1m (1.1M actions: minutes) and port_flood_rss_growth_kb.
run soak bash tests/bench/soak_rss.sh soak
run port_flood bash tests/bench/soak_rss.sh flood
run port_names bash tests/bench/soak_rss.sh names
[ -f scripts/wumpus-batch.sh ] && run wumpus bash scripts/wumpus-batch.sh
exit 0
