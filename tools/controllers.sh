#!/usr/bin/env bash
# The comparison of controllers that hold the board, from one command, from
# the repository root:
#
#   tools/controllers.sh [--quick | --window] [--jobs N] [--results DIR]
#   tools/controllers.sh [--quick | --window] --from-csv [--results DIR]
#
# 1. forms the starting state, unless done: the steady wave with the board
#    held to its release (t = 2, or 1.5 for --quick) into
#    runs/steady_wave_relaxed (runs/steady_wave_quick_relaxed); for --window
#    the paper's scene relaxed to t = 1.5 (runs/surfing_relaxed, the state
#    Table 1's members start from: tools/table1.sh makes the same);
# 2. runs the sweep, N members at a time (default 2, one thread each):
#    scenes/surfing/controllers.sweep.json (the paper's ode_inclination,
#    integral_inclination and lag_compensated_inclination, each at
#    Z~ = -0.6 ... -0.2, to t = 10) into runs/controllers; --quick:
#    controllers_quick.sweep.json (to t = 6) into runs/controllers_quick;
#    --window: controllers_window.sweep.json, the same fifteen in the paper's
#    literal scene and window (to t = 2.46), into runs/controllers_window;
# 3. puts the sweep's members in docs/results/members.csv
#    (tools/results_members.py: this sweep's rows replaced, the others kept)
#    and writes docs/results/controllers_full.md (controllers_quick.md,
#    controllers_window.md) with its figures beside it: the table and, in the
#    steady wave, every member's wave against the steady-wave test
#    (tools/controllers.py --page, tools/steady_wave.py).
# --from-csv does step 3's page alone from docs/results/members.csv, without
# swell or the run folders, in a second; the figures, which need the
# members' series, are left as they are. --results DIR puts members.csv and
# the page in DIR (default docs/results). docs/results/controllers.md, the
# overview, is written by hand.
#
# Time on a 2-core machine (vm, AMD EPYC; from the members' summary.json in
# docs/results/members.csv, docs/results/README.md has the table; measured
# 2026-12-20 with the three sweeps sharing the machine): the full sweep 3.39 h
# of member runs in 1.8 h at --jobs 2, about 1.4 h with the machine to itself,
# and its starting state about 2 min; --quick 0.72 h of member runs at
# --jobs 1, about 6-8 min to itself (its starting state about 15 s);
# --window 1.39 h at --jobs 1, about 13-16 min to itself (the relaxation,
# when missing, about 1-1.5 min). --from-csv: a second.
#
# runs/ is not part of the repository (.gitignore). Stopped, the same command
# goes on where it was (the sweep's resume rules).
set -euo pipefail
cd "$(dirname "$0")/.."
swell=${SWELL:-build/bin/swell}
jobs=2
variant=""
from_csv=""
results=docs/results
while [ $# -gt 0 ]; do
  case $1 in
    --jobs) jobs=$2; shift 2 ;;
    --quick) variant=_quick; shift ;;
    --window) variant=_window; shift ;;
    --from-csv) from_csv=yes; shift ;;
    --results) results=$2; shift 2 ;;
    *) echo "tools/controllers.sh: unknown argument '$1'; takes --quick or --window, --jobs N," \
            "--from-csv and --results DIR" >&2; exit 2 ;;
  esac
done
name=controllers$variant
md=$results/controllers${variant:-_full}.md  # controllers.md is the overview, by hand
members=$results/members.csv
if [ -n "$from_csv" ]; then
  [ -f "$members" ] || { echo "tools/controllers.sh: no $members; run the sweep first" >&2; exit 2; }
  exec /usr/bin/python3 tools/controllers.py --page "$md" --members "$members" --sweep "$name"
fi
[ -x "$swell" ] || { echo "tools/controllers.sh: no $swell; build first (README) or set SWELL" >&2; exit 2; }

sweep=scenes/surfing/$name.sweep.json
if [ "$variant" = _window ]; then
  scene=scenes/surfing/surfing.json
  relaxed=runs/surfing_relaxed
else
  scene=scenes/surfing/steady_wave$variant.json
  relaxed=runs/steady_wave${variant}_relaxed
fi
# The release: the sweep's own (the quick one keeps 1.5 s, longer than the scene's), else the scene's.
release=$(/usr/bin/python3 -c 'import json,sys
sweep = json.load(open(sys.argv[2]))
print(sweep.get("set", {}).get("/bodies/0/hold_until", json.load(open(sys.argv[1]))["bodies"][0]["hold_until"]))' \
  "$scene" "$sweep")
if [ ! -f "$relaxed/final.checkpoint" ]; then
  echo "controllers: forming the flow with the board held, to t = $release ($relaxed)"
  "$swell" run "$scene" --set "/bodies/0/hold_until=$release" --set "/time/end=$release" \
    --set /output/vtk=false --out "$relaxed" --quiet
fi
out=runs/$name
rc=0
"$swell" sweep "$sweep" --out "$out" --jobs "$jobs" || rc=$?
[ "$rc" -le 1 ] || exit "$rc"  # 1: a member failed; the table lists it
/usr/bin/python3 tools/results_members.py "$out" --csv "$members"
/usr/bin/python3 tools/controllers.py --page "$md" --runs "$out" \
  --command "tools/controllers.sh${variant:+ --${variant#_}} --jobs $jobs" \
  --title "$(basename "$scene" .json): controllers x Z~ (tools/controllers.sh${variant:+ --${variant#_}})"
