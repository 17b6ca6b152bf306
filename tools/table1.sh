#!/usr/bin/env bash
# The paper's Table 1 and Figures 5 and 6 from one command, from the repository root:
#
#   tools/table1.sh [--jobs N] [--only table1|extended] [--results DIR]
#   tools/table1.sh --from-csv [--only table1|extended] [--results DIR]
#
# 1. relaxes the paper's scene to t = 1.5 (runs/surfing_relaxed), unless done;
# 2. runs scenes/surfing/table1.sweep.json (180 members) into runs/table1 and
#    table1_extended.sweep.json (theta~ out to the flow's own -0.17 and past
#    it, 120 members) into runs/table1_extended, N members at a time (default
#    2, one thread each); and, for one comparison row, the best cell of the
#    paper (mu = 5, theta~ = -0.07, every Z~) with the paper's literal
#    rest-density walls, relaxed with them (runs/surfing_relaxed_rest_walls),
#    into runs/table1_rest_walls (table1_rest_walls.sweep.json);
# 3. puts their members in docs/results/members.csv (tools/results_members.py:
#    the rows of these sweeps replaced, the others kept) and writes
#    docs/results/table1.md and table1_extended.md with their figures
#    (tools/table1.py, from the sweep folders).
# --from-csv does step 3 alone from docs/results/members.csv, without swell or
# the run folders: the pages' text in a second; the figures, which need the
# members' series, are left as they are.
# --results DIR puts members.csv and the pages in DIR (default docs/results).
#
# Time on a 2-core machine (vm, AMD EPYC, --jobs 2; from the members'
# summary.json in docs/results/members.csv, docs/results/README.md has the
# table): each relaxation about 1-1.5 min (9.7 min measured 2026-12-22 while
# others' builds loaded the machine); table1 5.33 h of member runs, 2.7 h of
# wall time (2026-12-17/18); table1_extended 3.91 h, 2.0 h (2026-12-18);
# table1_rest_walls about 5 min after its relaxation (0.21 h of member runs,
# run one at a time beside table1). --from-csv: a second.
#
# runs/ is not part of the repository (.gitignore). Stopped (Ctrl-C) or cut
# off, the same command goes on where it was: the sweep skips finished members
# and resumes interrupted ones. A sweep folder goes on only from the relaxed
# state its members started from: its SHA-256 is kept in the folder
# (relaxed.sha256) and a different one is refused, since mixing members from
# two relaxed states would make a table of neither.
set -euo pipefail
cd "$(dirname "$0")/.."
swell=${SWELL:-build/bin/swell}
jobs=2
only=""
from_csv=""
results=docs/results
while [ $# -gt 0 ]; do
  case $1 in
    --jobs) jobs=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --from-csv) from_csv=yes; shift ;;
    --results) results=$2; shift 2 ;;
    *) echo "tools/table1.sh: unknown argument '$1'; takes --jobs N, --only table1|extended," \
            "--from-csv and --results DIR" >&2; exit 2 ;;
  esac
done
case $only in
  ""|table1|extended) ;;
  *) echo "tools/table1.sh: --only takes table1 or extended, not '$only'" >&2; exit 2 ;;
esac
compare_label="rest-density walls (the paper's literal walls)"
members=$results/members.csv

if [ -n "$from_csv" ]; then
  [ -f "$members" ] || { echo "tools/table1.sh: no $members; run the sweeps first (tools/table1.sh)" >&2; exit 2; }
  command=$(/usr/bin/python3 -c '
import csv, sys
jobs = {r["jobs"] for r in csv.DictReader(open(sys.argv[1])) if r["sweep"] == "table1" and r["jobs"]}
print("tools/table1.sh --jobs " + (max(jobs, key=int) if jobs else "2"))' "$members")
  compare=()
  grep -q '^table1_rest_walls,' "$members" && compare=(--compare "$compare_label=table1_rest_walls")
  [ "$only" = extended ] ||
    /usr/bin/python3 tools/table1.py --members "$members" --sweep table1 --out "$results/table1.md" \
      --command "$command" "${compare[@]}"
  [ "$only" = table1 ] ||
    /usr/bin/python3 tools/table1.py --members "$members" --sweep table1 --sweep table1_extended \
      --out "$results/table1_extended.md" --command "$command"
  exit 0
fi

[ -x "$swell" ] || { echo "tools/table1.sh: no $swell; build first (README) or set SWELL" >&2; exit 2; }
relaxed=runs/surfing_relaxed/final.checkpoint
if [ ! -f "$relaxed" ]; then
  echo "table1: relaxing the paper's scene to t = 1.5 (runs/surfing_relaxed)"
  "$swell" run scenes/surfing/surfing.json --set /time/end=1.5 --set /output/vtk=false \
    --out runs/surfing_relaxed --quiet
fi
complete() {  # complete NAME: every member of runs/NAME finished or failed
  [ -f "runs/$1/sweep.json" ] && /usr/bin/python3 -c '
import json, sys
members = json.load(open(sys.argv[1]))["members"]
sys.exit(0 if members and all(m.get("status") in ("finished", "failed") for m in members) else 1)
' "runs/$1/sweep.json"
}
relax_rest_walls() {  # the paper's literal walls (rest density, no backstop), for one comparison row
  [ -f runs/surfing_relaxed_rest_walls/final.checkpoint ] && return
  complete table1_rest_walls && return  # a complete row needs no relaxed state
  echo "table1: relaxing the scene with rest-density walls (runs/surfing_relaxed_rest_walls)"
  "$swell" run scenes/surfing/surfing.json --set /time/end=1.5 --set /output/vtk=false \
    --set '/fluid/wall_density="rest"' --set /fluid/no_penetration=false \
    --set "/probes/surface=$(/usr/bin/python3 tools/plot_jump_arrival.py --gauges)" \
    --out runs/surfing_relaxed_rest_walls --quiet
}

sweep() {  # sweep NAME: scenes/surfing/NAME.sweep.json into runs/NAME
  local name=$1 out=runs/$1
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
if [ -z "$only" ]; then relax_rest_walls; sweep table1_rest_walls; fi
[ "$only" = table1 ] || sweep table1_extended

done_sweeps=()
for name in table1 table1_extended table1_rest_walls; do
  [ -f "runs/$name/sweep.json" ] && done_sweeps+=("runs/$name")
done
/usr/bin/python3 tools/results_members.py "${done_sweeps[@]}" --csv "$members"
command="tools/table1.sh --jobs $jobs"
compare=()
[ -f runs/table1_rest_walls/sweep.json ] && compare=(--compare "$compare_label=runs/table1_rest_walls")
[ "$only" = extended ] ||
  /usr/bin/python3 tools/table1.py runs/table1 --out "$results/table1.md" --command "$command" "${compare[@]}"
[ "$only" = table1 ] ||
  /usr/bin/python3 tools/table1.py runs/table1 runs/table1_extended \
    --out "$results/table1_extended.md" --command "$command"
