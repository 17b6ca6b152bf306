#!/usr/bin/env bash
# Issue 17's comparison of controllers in the steady wave, from one command,
# from the repository root:
#
#   tools/controllers.sh [--quick] [--jobs N]
#
# 1. runs the steady wave with the board held to its release (t = 2, or 1.5
#    for --quick) into runs/steady_wave_relaxed (runs/steady_wave_quick_relaxed),
#    unless done;
# 2. runs scenes/surfing/controllers.sweep.json (the paper's ode_inclination,
#    integral_inclination and lag_compensated_inclination, each at Z~ = -0.6
#    ... -0.2, to t = 10) into docs/results/controllers_runs, or with --quick
#    controllers_quick.sweep.json (the paper's and integral_inclination, to
#    t = 6) into docs/results/controllers_quick_runs, N members at a time;
#    and writes docs/results/controllers_full.md (controllers_quick.md);
# 3. prints the table (tools/controllers.py, written with its plots into the
#    sweep folder) and the wave's steadiness (tools/steady_wave.py) of one
#    member per controller.
# Stopped, the same command goes on where it was (the sweep's resume rules).
set -euo pipefail
cd "$(dirname "$0")/.."
swell=${SWELL:-build/bin/swell}
jobs=2
quick=""
while [ $# -gt 0 ]; do
  case $1 in
    --jobs) jobs=$2; shift 2 ;;
    --quick) quick=_quick; shift ;;
    *) echo "tools/controllers.sh: unknown argument '$1'; takes --quick and --jobs N" >&2; exit 2 ;;
  esac
done
[ -x "$swell" ] || { echo "tools/controllers.sh: no $swell; build first (README) or set SWELL" >&2; exit 2; }

scene=scenes/surfing/steady_wave$quick.json
relaxed=runs/steady_wave${quick}_relaxed
# The release: the sweep's own (the quick one keeps 1.5 s, longer than the scene's), else the scene's.
release=$(/usr/bin/python3 -c 'import json,sys
sweep = json.load(open(sys.argv[2]))
print(sweep.get("set", {}).get("/bodies/0/hold_until", json.load(open(sys.argv[1]))["bodies"][0]["hold_until"]))' \
  "$scene" "scenes/surfing/controllers$quick.sweep.json")
if [ ! -f "$relaxed/final.checkpoint" ]; then
  echo "controllers: forming the wave with the board held, to t = $release ($relaxed)"
  "$swell" run "$scene" --set "/bodies/0/hold_until=$release" --set "/time/end=$release" \
    --set /output/vtk=false --out "$relaxed" --quiet
fi
out=docs/results/controllers${quick}_runs
rc=0
"$swell" sweep "scenes/surfing/controllers$quick.sweep.json" --out "$out" --jobs "$jobs" || rc=$?
[ "$rc" -le 1 ] || exit "$rc"  # 1: a member failed; the table lists it
members=()
for m in "$out"/*/; do [ -f "$m/board.csv" ] && members+=("${m%/}"); done
md=docs/results/controllers${quick:-_full}.md  # controllers.md is the overview, by hand
{
  echo "# Controllers in the steady wave${quick:+ (quick scene)}"
  echo
  echo "Made by \`tools/controllers.sh${quick:+ --quick} --jobs $jobs\` on $(uname -n) ($(nproc) cores):"
  echo "\`scenes/surfing/controllers$quick.sweep.json\`, every member from the state with the board"
  echo "held to its release (t = $release, \`$relaxed\`). Per member: mean |Z - Z~| after the"
  echo "first second under control, the steady offset (mean Z - Z~ over the last second), the"
  echo "largest oscillation (half the peak to peak of Z about its 1 s running mean), the"
  echo "lateral drift and how the run ended (tools/controllers.py)."
  echo
  /usr/bin/python3 tools/controllers.py "${members[@]}" --out "$out" \
    --title "steady_wave$quick: controllers x Z~ (tools/controllers.sh${quick:+ --quick})" | grep '^|'
  echo
  echo "![Z(t)](controllers${quick}_runs/controllers_z.png)"
  echo
  echo "![theta^ and theta](controllers${quick}_runs/controllers_theta.png)"
  echo
  echo "## The wave"
  echo
  for member in "$out"/paper_Z-04 "$out"/integral_Z-04; do
    [ -d "$member" ] || continue
    echo "\`tools/steady_wave.py $member --from $release\`:"
    echo
    /usr/bin/python3 tools/steady_wave.py "$member" --from "$release" --out "$member/wave.png" |
      grep -v '^wrote ' | sed -e 's/^[^|].*/&  /'
    echo
    echo "![the surface]($(basename "$out")/$(basename "$member")/wave.png)"
    echo
  done
} >"$md"
echo "wrote $md"
