#!/usr/bin/env bash
# rerun_replaces_frames.sh SWELL SCENE WORK
# A new run into a folder that held a longer run leaves only its own frames:
# frames/ holds exactly the files particles.pvd lists, and a run that writes
# no frames leaves neither frames nor a particles.pvd of the old run.
set -u
swell=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
run() { "$swell" run "$scene" --out folder --quiet "$@" >/dev/null 2>err.txt || { cat err.txt; fail "swell run $*"; }; }
frames() { ls folder/frames 2>/dev/null | grep -c '^frame_.*\.vtu$'; }
listed() { grep -c '<DataSet' folder/particles.pvd; }

run --set /time/end=0.01 --set /output/every=0.001
[ "$(frames)" = 11 ] || fail "the long run wrote $(frames) frames, expected 11"
run --set /time/end=0.004 --set /output/every=0.002
[ "$(listed)" = 3 ] || fail "the short run's particles.pvd lists $(listed) frames, expected 3"
[ "$(frames)" = 3 ] || fail "after the short run frames/ holds $(frames) frames, expected the 3 it wrote"
run --set /time/end=0.004 --set /output/vtk=false
[ "$(frames)" = 0 ] || fail "a run without frames left $(frames) old frames"
[ -e folder/particles.pvd ] && fail "a run without frames left the old particles.pvd"
echo "a new run replaces the old frames: ok"
