#!/usr/bin/env bash
# Plays K seeded Wumpus worlds with the example agent (domains/wumpus,
# projector know) against the real device, one daemon run per world, and
# prints one `name: value unit` line per figure:
#   wumpus_success_rate    games won (gold, climbed out alive) / games
#   wumpus_death_rate      games where the agent died / games
#   wumpus_mean_actions    actions per game (device count)
#   wumpus_mean_score      score per game (+1000 gold out, -1 action, -10 arrow, -1000 death)
#   wumpus_step_ms_p50     median time between consecutive actions in the trace
#   wumpus_step_ms_p99     99th percentile of the same (the slow steps)
#   wumpus_step_ms_mean    mean of the same (think time plus the device's loopback round trip)
#   wumpus_timeouts        games cut by the per-game timeout
#
# usage: scripts/wumpus-batch.sh [-k K] [-s SIZE] [-p PPITS] [-g GOLDS] [-f FIRST_SEED] [-t SECONDS]
#                                [-b BUILD_DIR] [-c CONTROLLER] [--csv FILE]
# defaults: 100 worlds, 8x8, 10% pits, 1 gold, seeds 1..K, 60 s per game, build/, controller 2 (risk-aware).
# -c N selects the agent's controller (mainControl(N) in domains/wumpus/wumpus.pl: 1 safe, 2 risk-aware).
# --csv FILE (or -o FILE) writes one line per world: seed,gold,alive,climbed,actions,score,
# think_ms (the sum of the gaps between actions), step_ms_max, timeout.
set -euo pipefail
source_dir=$(cd "$(dirname "$0")/.." && pwd)
k=100 size=8 ppits=10 golds=1 first=1 per_game=60 build="$source_dir/build" csv="" controller=""
args=()
while [ $# -gt 0 ]; do
  case $1 in
    --csv) [ $# -ge 2 ] || { echo "wumpus-batch: --csv needs a file" >&2; exit 2; }; csv=$2; shift 2 ;;
    --csv=*) csv=${1#--csv=}; shift ;;
    --controller) [ $# -ge 2 ] || { echo "wumpus-batch: --controller needs a value" >&2; exit 2; }; controller=$2; shift 2 ;;
    *) args+=("$1"); shift ;;
  esac
done
set -- "${args[@]+"${args[@]}"}"
while getopts "k:s:p:g:f:t:b:c:o:" opt; do
  case $opt in
    c) controller=$OPTARG ;; o) csv=$OPTARG ;;
    k) k=$OPTARG ;; s) size=$OPTARG ;; p) ppits=$OPTARG ;; g) golds=$OPTARG ;;
    f) first=$OPTARG ;; t) per_game=$OPTARG ;; b) build=$(cd "$OPTARG" && pwd) ;;
    *) sed -n '2,21p' "$0" >&2; exit 2 ;;
  esac
done
daemon="$build/indigologd" device="$build/indigolog-wumpus"
[ -x "$daemon" ] && [ -x "$device" ] || { echo "wumpus-batch: build $daemon and $device first" >&2; exit 2; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/wumpus-batch.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cd "$source_dir"

# A main file for this size: the agent must know the grid it is in.
cat >"$tmp/main.pl" <<PL
:- consult('$source_dir/domains/wumpus/wumpus').
wumpus_config(batch, $size, $ppits, $golds, random).
default_controller(2).
how_to_execute(A, wumpus, D) :- wumpus_device_action(A, D).
PL
if [ -n "$controller" ]; then
  case $controller in *[!a-z0-9_]*) echo "wumpus-batch: bad controller '$controller'" >&2; exit 2 ;; esac
  echo "controller($controller)." >>"$tmp/main.pl"
fi
[ -z "$csv" ] || : >"$csv" || { echo "wumpus-batch: cannot write $csv" >&2; exit 2; }

timeouts=0
: >"$tmp/timeouts"
for seed in $(seq "$first" $((first + k - 1))); do
  if ! timeout "$per_game" "$daemon" "$tmp/main.pl" --projector know --log-level error \
      --trace "$tmp/trace-$seed.jsonl" \
      --device "wumpus=$device size=$size ppits=$ppits nogolds=$golds seed=$seed quiet=1 result=$tmp/results" \
      >/dev/null 2>"$tmp/log-$seed"; then
    status=$?
    [ "$status" -eq 124 ] && { timeouts=$((timeouts + 1)); echo "$seed" >>"$tmp/timeouts"; }
  fi
done
sleep 0.5  # the last device writes its result line as it exits

# Step times: the gaps between consecutive action records of each trace,
# one "seed gap" line each.
for seed in $(seq "$first" $((first + k - 1))); do
  f="$tmp/trace-$seed.jsonl"
  [ -f "$f" ] || continue
  sed -n 's/.*"time":"[0-9-]*T\([0-9]*\):\([0-9]*\):\([0-9.]*\)Z","kind":"action".*/\1 \2 \3/p' "$f" |
    awk -v seed="$seed" 'NR > 1 { print seed, ($1 * 3600 + $2 * 60 + $3) * 1000 - last }
                         { last = ($1 * 3600 + $2 * 60 + $3) * 1000 }'
done >"$tmp/seed_steps"
awk '{ print $2 }' "$tmp/seed_steps" | sort -n >"$tmp/steps"

if [ -n "$csv" ]; then
  awk -v steps="$tmp/seed_steps" -v touts="$tmp/timeouts" -v first="$first" -v k="$k" '
    BEGIN {
      while ((getline line < steps) > 0) { split(line, f, " "); think[f[1]] += f[2]; if (f[2] > mx[f[1]]) mx[f[1]] = f[2] }
      while ((getline line < touts) > 0) tout[line] = 1
    }
    /^wumpus result:/ {
      delete v
      for (i = 3; i <= NF; ++i) { split($i, kv, "="); v[kv[1]] = kv[2] }
      w = v["world"]; sub(/^seed:/, "", w)
      row[w] = sprintf("%s,%s,%s,%s,%s", v["gold"], v["alive"], v["climbed"], v["actions"], v["score"])
    }
    END {
      print "seed,gold,alive,climbed,actions,score,think_ms,step_ms_max,timeout"
      for (s = first; s < first + k; ++s)
        printf "%d,%s,%.1f,%.1f,%d\n", s, (s in row) ? row[s] : ",,,,", think[s], mx[s], (s in tout) ? 1 : 0
    }' "$tmp/results" /dev/null >"$csv"
fi

awk -v k="$k" -v timeouts="$timeouts" -v steps="$tmp/steps" '
  /^wumpus result:/ {
    for (i = 3; i <= NF; ++i) { split($i, kv, "="); v[kv[1]] = kv[2] }
    games++; actions += v["actions"]; score += v["score"]
    if (v["gold"] >= 1 && v["alive"] == 1 && v["climbed"] == 1) won++
    if (v["alive"] == 0) died++
  }
  END {
    n = 0; while ((getline s < steps) > 0) { t[n++] = s; sum += s }
    p50 = n ? t[int((n - 1) / 2)] : 0
    # nearest rank: the smallest gap with at least 99% of the gaps at or below it
    r = int(0.99 * n); if (r < 0.99 * n) r++; p99 = n ? t[r - 1] : 0
    printf "wumpus_games: %d games\n", games
    printf "wumpus_success_rate: %.3f\n", k ? won / k : 0
    printf "wumpus_death_rate: %.3f\n", k ? died / k : 0
    printf "wumpus_mean_actions: %.1f actions\n", games ? actions / games : 0
    printf "wumpus_mean_score: %.1f points\n", games ? score / games : 0
    printf "wumpus_step_ms_p50: %.1f ms\n", p50
    printf "wumpus_step_ms_p99: %.1f ms\n", p99
    printf "wumpus_step_ms_mean: %.1f ms\n", n ? sum / n : 0
    printf "wumpus_timeouts: %d games\n", timeouts
  }' "$tmp/results" /dev/null
