#!/usr/bin/env bash
# Issue 17's comparison of controllers, from one command, from the
# repository root:
#
#   tools/controllers.sh [--quick | --window] [--jobs N]
#
# 1. forms the starting state, unless done: the steady wave with the board
#    held to its release (t = 2, or 1.5 for --quick) into
#    runs/steady_wave_relaxed (runs/steady_wave_quick_relaxed); for --window
#    the paper's scene relaxed to t = 1.5 (runs/surfing_relaxed, the state
#    Table 1's members started from: docs/results/table1_runs keeps it);
# 2. runs the sweep, N members at a time: scenes/surfing/controllers.sweep.json
#    (the paper's ode_inclination, integral_inclination and
#    lag_compensated_inclination, each at Z~ = -0.6 ... -0.2, to t = 10) into
#    docs/results/controllers_runs; --quick: controllers_quick.sweep.json (to
#    t = 6) into controllers_quick_runs; --window: controllers_window.sweep.json,
#    the same fifteen in the paper's literal scene and window (to t = 2.46),
#    into controllers_window_runs;
# 3. writes docs/results/controllers_full.md (controllers_quick.md,
#    controllers_window.md): the table (tools/controllers.py, written with its
#    plots into the sweep folder) and, in the steady wave, every member's
#    wave against the issue's test (tools/steady_wave.py).
# Stopped, the same command goes on where it was (the sweep's resume rules).
set -euo pipefail
cd "$(dirname "$0")/.."
swell=${SWELL:-build/bin/swell}
jobs=2
variant=""
while [ $# -gt 0 ]; do
  case $1 in
    --jobs) jobs=$2; shift 2 ;;
    --quick) variant=_quick; shift ;;
    --window) variant=_window; shift ;;
    *) echo "tools/controllers.sh: unknown argument '$1'; takes --quick or --window, and --jobs N" >&2; exit 2 ;;
  esac
done
[ -x "$swell" ] || { echo "tools/controllers.sh: no $swell; build first (README) or set SWELL" >&2; exit 2; }

sweep=scenes/surfing/controllers$variant.sweep.json
if [ "$variant" = _window ]; then
  scene=scenes/surfing/surfing.json
  relaxed=runs/surfing_relaxed
  kept=docs/results/table1_runs/relaxed_state.checkpoint.gz
  if [ ! -f "$relaxed/final.checkpoint" ] && [ -f "$kept" ]; then
    mkdir -p "$relaxed" && gunzip -c "$kept" >"$relaxed/final.checkpoint"
  fi
  steady=""
  settle=0  # the window is under a second of control: judged over all of it, as Table 1
else
  scene=scenes/surfing/steady_wave$variant.json
  relaxed=runs/steady_wave${variant}_relaxed
  steady=yes
  settle=1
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
out=docs/results/controllers${variant}_runs
rc=0
"$swell" sweep "$sweep" --out "$out" --jobs "$jobs" || rc=$?
[ "$rc" -le 1 ] || exit "$rc"  # 1: a member failed; the table lists it
members=()
for m in "$out"/*/; do [ -f "$m/board.csv" ] && members+=("${m%/}"); done
md=docs/results/controllers${variant:-_full}.md  # controllers.md is the overview, by hand
case $variant in
  _quick) title=" (quick scene)" ;;
  _window) title=" in the paper's scene and window" ;;
  *) title="" ;;
esac
{
  echo "# Controllers${title:- in the steady wave}"
  echo
  echo "Made by \`tools/controllers.sh${variant:+ --${variant#_}} --jobs $jobs\` on $(uname -n) ($(nproc) cores):"
  echo "\`$sweep\` over \`$scene\`, every member from the state with the board"
  if [ "$settle" = 0 ]; then when="over the whole time under control"; else when="after the first $settle s under control"; fi
  echo "held to its release (t = $release, \`$relaxed\`). Per member: mean |Z - Z~| $when,"
  echo "the steady offset (mean Z - Z~ over the last second), the"
  echo "largest oscillation (half the peak to peak of Z about its 1 s running mean), the"
  echo "lateral drift and how the run ended (tools/controllers.py)."
  echo
  /usr/bin/python3 tools/controllers.py "${members[@]}" --out "$out" --settle "$settle" \
    --title "$(basename "$scene" .json): controllers x Z~ (tools/controllers.sh${variant:+ --${variant#_}})" | grep '^|'
  echo
  echo "![Z(t)](controllers${variant}_runs/controllers_z.png)"
  echo
  echo "![theta^ and theta](controllers${variant}_runs/controllers_theta.png)"
  echo
  if [ -n "$steady" ]; then
    echo "## The wave"
    echo
    echo "Every member's wave against the issue's test (\`tools/steady_wave.py MEMBER --from $release --row\`):"
    echo "each 0.1 m gauge's 0.25 s running mean within 2h peak to peak, the fluid count within 2%,"
    echo "the run finished and its point balance closed."
    echo
    first=yes
    for member in "${members[@]}"; do
      /usr/bin/python3 tools/steady_wave.py "$member" --from "$release" --row ${first:+--row-header}
      first=""
    done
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
  fi
} >"$md"
echo "wrote $md"
