#!/usr/bin/env bash
# interrupt_resume.sh SWELL SCENE WORK
# Interruption and resume, end to end: a run stopped by SIGTERM exits 3 with a
# rolling checkpoint and summary "interrupted"; `swell run --resume` then
# finishes it, and every output (series.csv, probes.csv, the body's CSV, the
# .pvd, the frames, final.checkpoint) is byte-identical to an uninterrupted
# run's. Then the same after SIGKILL (no clean stop: rows written after the
# last checkpoint must be cut) with the newest checkpoint damaged (the resume
# falls back to the older one). Finally the refusals of --resume.
#
# Timing: the signal may arrive at any step; the test does not care which.
# It only needs the run not to have finished before the signal, so it
# freezes the run (SIGSTOP) once the first rolling checkpoint exists, checks
# it is still running, and only then sends the signal and lets it go on.
set -u
swell=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

fail() { echo "FAIL: $*"; exit 1; }
# 600 steps, a frame every 10, probes and the board's series every step, a
# rolling checkpoint every 10 steps (about a second on one core, most of it
# writing): after the first checkpoint it has 590 steps to go when frozen.
sets=(--set /time/end=0.3 --set /output/every=0.005 --set /output/vtk=true
      --set /output/final_checkpoint=true --set /probes/front=x
      --set /output/checkpoint_every_steps=10 --quiet)
outputs=(series.csv probes.csv board.csv particles.pvd final.checkpoint)

newest_step() {  # the newest rolling checkpoint's step in folder $1, or -1
  local f step=-1
  for f in "$1"/rolling_*.checkpoint; do
    [ -e "$f" ] || continue
    f=${f##*/rolling_}; f=$((10#${f%.checkpoint}))
    [ "$f" -gt "$step" ] && step=$f
  done
  echo "$step"
}

# Starts a run into folder $1 and freezes it once a rolling checkpoint is
# there (with $2: two, and probes.csv has a row after the newest). Sets
# $pid; returns 1 when the run ended before it could be frozen (a machine so
# fast that it outran the polling: the caller starts it again).
start_and_freeze() {
  local folder=$1 want_rows_after=${2:-} deadline=$((SECONDS + 120))
  rm -rf "$folder"
  "$swell" run "$scene" "${sets[@]}" --out "$folder" 2>"$folder.err" &
  pid=$!
  while :; do
    [ $SECONDS -lt $deadline ] || fail "no rolling checkpoint in $folder after 120 s"
    if ! kill -0 $pid 2>/dev/null; then wait $pid; return 1; fi
    if [ "$(newest_step "$folder")" -ge 0 ]; then
      kill -STOP $pid
      local last; last=$(tail -n 1 "$folder/probes.csv" | cut -d, -f2)
      if [ -e "$folder/summary.json" ]; then  # it finished as it was frozen
        kill -CONT $pid; wait $pid; return 1
      fi
      local count; count=$(ls "$folder"/rolling_*.checkpoint 2>/dev/null | wc -l)
      if [ -z "$want_rows_after" ] || { [ "$count" -ge 2 ] && [ "${last:-0}" -gt "$(newest_step "$folder")" ]; }; then
        return 0
      fi
      kill -CONT $pid
    fi
    sleep 0.01
  done
}

freeze_a_run() {  # as start_and_freeze, up to five tries
  local try
  for try in 1 2 3 4 5; do
    start_and_freeze "$@" && return 0
    echo "note: the run into $1 ended before it was frozen (try $try)"
  done
  fail "five runs into $1 ended before they could be interrupted"
}

compare_with_reference() {  # folder $1 against ref/
  local f
  for f in "${outputs[@]}"; do
    cmp "ref/$f" "$1/$f" || fail "$1/$f differs from the uninterrupted run's"
  done
  diff -r ref/frames "$1/frames" >/dev/null || fail "$1/frames differs from the uninterrupted run's"
  [ "$(newest_step "$1")" = -1 ] || fail "$1 still holds rolling checkpoints after it finished"
  grep -q '"status": "finished"' "$1/summary.json" || fail "$1/summary.json does not say finished"
}

# --- the uninterrupted reference
"$swell" run "$scene" "${sets[@]}" --out ref 2>ref.err || { cat ref.err; fail "reference run failed"; }
[ "$(newest_step ref)" = -1 ] || fail "a finished run kept its rolling checkpoints"

# --- SIGTERM at whatever step the run is at
freeze_a_run term
kill -TERM $pid; kill -CONT $pid
wait $pid; rc=$?
[ $rc = 3 ] || { cat term.err; fail "SIGTERM: exit code $rc, expected 3"; }
grep -q '"status": "interrupted"' term/summary.json || fail "term/summary.json does not say interrupted"
grep -q '"interrupted_by": "SIGTERM"' term/summary.json || fail "term/summary.json does not name SIGTERM"
[ -e term/final.checkpoint ] && fail "an interrupted run wrote final.checkpoint"
stopped=$(newest_step term)
echo "SIGTERM stopped the run at step $stopped"
# The clean stop's checkpoint is the state after the last step's rows: no row after it.
last=$(tail -n 1 term/probes.csv | cut -d, -f2)
[ "$last" = "$stopped" ] || fail "probes.csv ends at step $last, the checkpoint is at step $stopped"
"$swell" run --resume term --quiet 2>term_resume.err || { cat term_resume.err; fail "resume after SIGTERM failed"; }
compare_with_reference term

# --- SIGKILL: rows after the newest checkpoint, and that checkpoint damaged
freeze_a_run kill rows_after
kill -KILL $pid; wait $pid 2>/dev/null
newest=$(newest_step kill)
last=$(tail -n 1 kill/probes.csv | cut -d, -f2)
echo "SIGKILL at step $last, newest rolling checkpoint at step $newest"
[ "$last" -gt "$newest" ] || fail "no rows after the newest checkpoint to cut back"
file=$(printf 'kill/rolling_%09d.checkpoint' "$newest")
size=$(stat -c %s "$file")
printf 'X' | dd of="$file" bs=1 seek=$((size / 2)) conv=notrunc status=none
"$swell" run --resume kill 2>kill_resume.err || { cat kill_resume.err; fail "resume after SIGKILL failed"; }
grep -q "skipped a rolling checkpoint: checkpoint .*rolling_.*checksum does not match" kill_resume.err ||
  { cat kill_resume.err; fail "the damaged checkpoint was not reported as skipped"; }
compare_with_reference kill

# --- refusals: exit 2 and a message naming the file, what was expected and found
refuse() {  # PATTERN, then swell's arguments
  local pattern=$1; shift
  "$swell" "$@" >/dev/null 2>refusal.err; local rc=$?
  [ $rc = 2 ] || { cat refusal.err; fail "swell $*: exit code $rc, expected 2"; }
  grep -Eq -- "$pattern" refusal.err || { cat refusal.err; fail "swell $*: message does not match /$pattern/"; }
}
refuse "cannot resume ref: ref/summary.json says the run finished; expected an interrupted run" run --resume ref
mkdir -p empty
refuse "cannot resume empty: expected empty/scene.resolved.json .*found no such file" run --resume empty
mkdir -p nocheckpoint && cp ref/scene.resolved.json nocheckpoint/
refuse "cannot resume nocheckpoint: expected a rolling checkpoint .*found none" run --resume nocheckpoint
refuse "cannot resume nowhere: expected a run folder, found no folder" run --resume nowhere
refuse "takes the scene from DIR; found a scene file" run --resume ref "$scene"
refuse "--set, --from and --out do not go with it" run --resume ref --set /time/end=1
echo "ok"
