#!/usr/bin/env bash
# Plays K seeded Wumpus worlds with the example agent (domains/wumpus,
# projector know) against the real device, one daemon run per world, and
# prints one `name: value unit` line per figure:
#   wumpus_success_rate    games won (gold, climbed out alive) / games
#   wumpus_death_rate      games where the agent died / games
#   wumpus_mean_actions    actions per game (device count)
#   wumpus_mean_score      score per game (+1000 gold out, -1 action, -10 arrow, -1000 death)
#   wumpus_step_ms_p50     median time between consecutive actions in the trace
#   wumpus_step_ms_mean    mean of the same (think time plus the device's loopback round trip)
#   wumpus_timeouts        games cut by the per-game timeout
#
# usage: scripts/wumpus-batch.sh [-k K] [-s SIZE] [-p PPITS] [-g GOLDS] [-f FIRST_SEED] [-t SECONDS] [-b BUILD_DIR]
# defaults: 100 worlds, 8x8, 10% pits, 1 gold, seeds 1..K, 60 s per game, build/.
set -euo pipefail
source_dir=$(cd "$(dirname "$0")/.." && pwd)
k=100 size=8 ppits=10 golds=1 first=1 per_game=60 build="$source_dir/build"
while getopts "k:s:p:g:f:t:b:" opt; do
  case $opt in
    k) k=$OPTARG ;; s) size=$OPTARG ;; p) ppits=$OPTARG ;; g) golds=$OPTARG ;;
    f) first=$OPTARG ;; t) per_game=$OPTARG ;; b) build=$(cd "$OPTARG" && pwd) ;;
    *) sed -n '2,16p' "$0" >&2; exit 2 ;;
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
how_to_execute(A, wumpus, A) :- prim_action(A), \\+ exog_action(A).
PL

timeouts=0
for seed in $(seq "$first" $((first + k - 1))); do
  if ! timeout "$per_game" "$daemon" "$tmp/main.pl" --projector know --log-level error \
      --trace "$tmp/trace-$seed.jsonl" \
      --device "wumpus=$device size=$size ppits=$ppits nogolds=$golds seed=$seed quiet=1 result=$tmp/results" \
      >/dev/null 2>"$tmp/log-$seed"; then
    status=$?
    [ "$status" -eq 124 ] && timeouts=$((timeouts + 1))
  fi
done
sleep 0.5  # the last device writes its result line as it exits

# Step times: the gaps between consecutive action records of each trace.
for f in "$tmp"/trace-*.jsonl; do
  sed -n 's/.*"time":"[0-9-]*T\([0-9]*\):\([0-9]*\):\([0-9.]*\)Z","kind":"action".*/\1 \2 \3/p' "$f" |
    awk 'NR > 1 { print ($1 * 3600 + $2 * 60 + $3) * 1000 - last } { last = ($1 * 3600 + $2 * 60 + $3) * 1000 }'
done | sort -n >"$tmp/steps"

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
    printf "wumpus_games: %d games\n", games
    printf "wumpus_success_rate: %.3f\n", k ? won / k : 0
    printf "wumpus_death_rate: %.3f\n", k ? died / k : 0
    printf "wumpus_mean_actions: %.1f actions\n", games ? actions / games : 0
    printf "wumpus_mean_score: %.1f points\n", games ? score / games : 0
    printf "wumpus_step_ms_p50: %.1f ms\n", p50
    printf "wumpus_step_ms_mean: %.1f ms\n", n ? sum / n : 0
    printf "wumpus_timeouts: %d games\n", timeouts
  }' "$tmp/results" /dev/null
