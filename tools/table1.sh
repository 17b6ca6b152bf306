#!/usr/bin/env bash
# The paper's Table 1 and Figures 5 and 6 from one command, from the repository root:
#
#   tools/table1.sh [--jobs N] [--only table1|extended]
#
# 1. relaxes the paper's scene to t = 1.5 (runs/surfing_relaxed), unless done;
# 2. runs scenes/surfing/table1.sweep.json (180 members) into
#    docs/results/table1_runs and table1_extended.sweep.json (theta~ out to
#    the flow's own -0.17 and past it, 120 members) into
#    docs/results/table1_extended_runs, N members at a time (default 2);
#    and, for one comparison row, the best cell of the paper (mu = 5,
#    theta~ = -0.07, every Z~) with the paper's literal rest-density walls,
#    relaxed with them (table1_rest_walls.sweep.json);
# 3. writes docs/results/table1.md and table1_extended.md with their figures
#    (tools/table1.py).
# Stopped (Ctrl-C) or cut off, the same command goes on where it was: the
# sweep skips finished members and resumes interrupted ones. A sweep folder
# committed by an earlier session goes on too, provided the relaxed state is
# the one its members started from: its SHA-256 is kept in the sweep folder
# (relaxed.sha256) and a different one is refused, since mixing members
# from two relaxed states would make a table of neither.
set -euo pipefail
cd "$(dirname "$0")/.."
swell=${SWELL:-build/bin/swell}
jobs=2
only=""
while [ $# -gt 0 ]; do
  case $1 in
    --jobs) jobs=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    *) echo "tools/table1.sh: unknown argument '$1'; takes --jobs N and --only table1|extended" >&2; exit 2 ;;
  esac
done
[ -x "$swell" ] || { echo "tools/table1.sh: no $swell; build first (README) or set SWELL" >&2; exit 2; }

relaxed=runs/surfing_relaxed/final.checkpoint
# The relaxed state the committed members started from travels with them
# (6 MB gzipped): a session on another CPU, whose rounding differs, goes on
# from the same state instead of a new one. Remove it to relax afresh.
kept=docs/results/table1_runs/relaxed_state.checkpoint.gz
if [ ! -f "$relaxed" ] && [ -f "$kept" ]; then
  echo "table1: the relaxed state from $kept"
  mkdir -p runs/surfing_relaxed && gunzip -c "$kept" >"$relaxed"
fi
if [ ! -f "$relaxed" ]; then
  echo "table1: relaxing the paper's scene to t = 1.5 (runs/surfing_relaxed)"
  "$swell" run scenes/surfing/surfing.json --set /time/end=1.5 --set /output/vtk=false \
    --out runs/surfing_relaxed --quiet
fi
complete() {  # complete NAME: every member of docs/results/NAME_runs finished or failed
  [ -f "docs/results/$1_runs/sweep.json" ] && /usr/bin/python3 -c '
import json, sys
members = json.load(open(sys.argv[1]))["members"]
sys.exit(0 if members and all(m.get("status") in ("finished", "failed") for m in members) else 1)
' "docs/results/$1_runs/sweep.json"
}
relax_rest_walls() {  # the paper's literal walls (rest density, no backstop), for one comparison row
  [ -f runs/surfing_relaxed_rest_walls/final.checkpoint ] && return
  # A complete comparison row needs no relaxed state (and a new one, relaxed
  # on another CPU, would not be the one its members started from).
  complete table1_rest_walls && return
  echo "table1: relaxing the scene with rest-density walls (runs/surfing_relaxed_rest_walls)"
  "$swell" run scenes/surfing/surfing.json --set /time/end=1.5 --set /output/vtk=false \
    --set '/fluid/wall_density="rest"' --set /fluid/no_penetration=false \
    --set "/probes/surface=$(/usr/bin/python3 tools/plot_jump_arrival.py --gauges)" \
    --out runs/surfing_relaxed_rest_walls --quiet
}

sweep() {  # sweep NAME: scenes/surfing/NAME.sweep.json into docs/results/NAME_runs
  local name=$1 out=docs/results/$1_runs
  if complete "$name"; then echo "table1: $out is complete"; return; fi
  local from=runs/surfing_relaxed/final.checkpoint
  [ "$name" = table1_rest_walls ] && from=runs/surfing_relaxed_rest_walls/final.checkpoint
  local sha
  sha=$(sha256sum "$from" | cut -d' ' -f1)
  mkdir -p "$out"
  if [ -f "$out/relaxed.sha256" ] && [ "$(cat "$out/relaxed.sha256")" != "$sha" ]; then
    echo "tools/table1.sh: $from (SHA-256 $sha) is not the relaxed state the members in $out" \
         "started from ($(cat "$out/relaxed.sha256")); expected the same state: relax with the same" \
         "build, or move $out away to start the sweep again" >&2
    exit 1
  fi
  echo "$sha" >"$out/relaxed.sha256"
  # Exit code 1 (a member failed) still makes a table, which lists it; 2 (a
  # refused sweep) and 3 (interrupted) stop here.
  local rc=0
  "$swell" sweep "scenes/surfing/$name.sweep.json" --out "$out" --jobs "$jobs" || rc=$?
  [ "$rc" -le 1 ] || exit "$rc"
}
[ "$only" = extended ] || sweep table1
if [ "$only" != table1 ] && [ "$only" != extended ]; then relax_rest_walls; sweep table1_rest_walls; fi
[ "$only" = table1 ] || sweep table1_extended

command="tools/table1.sh --jobs $jobs"
compare=()
[ -f docs/results/table1_rest_walls_runs/sweep.json ] &&
  compare=(--compare "rest-density walls (the paper's literal walls)=docs/results/table1_rest_walls_runs")
[ "$only" = extended ] ||
  /usr/bin/python3 tools/table1.py docs/results/table1_runs --out docs/results/table1.md --command "$command" "${compare[@]}"
[ "$only" = table1 ] ||
  /usr/bin/python3 tools/table1.py docs/results/table1_runs docs/results/table1_extended_runs \
    --out docs/results/table1_extended.md --command "$command"
