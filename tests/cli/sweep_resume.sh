#!/usr/bin/env bash
# sweep_resume.sh SWELL SCENE WORK
# `swell sweep` stopped by SIGTERM while its second member runs exits 3; the
# same command then skips the finished first member (its files untouched),
# resumes the second from its checkpoint and runs the third, and every
# member's outputs are byte-identical to an uninterrupted sweep's. A third
# call skips everything; a sweep file changed under an existing folder is
# refused.
set -u
swell=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

fail() { echo "FAIL: $*"; exit 1; }
write_sweep() {  # FILE, the long member's end time
  cat >"$1" <<EOF
{"scene": "$scene",
 "set": {"/probes/front": "x", "/output/final_checkpoint": true,
         "/output/checkpoint_every_steps": 10},
 "members": [{"name": "short", "set": {"/time/end": 0.02}},
             {"name": "long", "set": {"/time/end": $2}},
             {"name": "third", "set": {"/time/end": 0.03}}]}
EOF
}
write_sweep sweep.json 0.3
outputs=(series.csv probes.csv board.csv final.checkpoint)

"$swell" sweep sweep.json --out ref --quiet 2>ref.err || { cat ref.err; fail "the uninterrupted sweep failed"; }
for m in short long third; do
  grep -q '"status": "finished"' "ref/$m/summary.json" || fail "ref/$m did not finish"
done
grep -c '"status": "finished"' ref/sweep.json | grep -q '^3$' || fail "ref/sweep.json does not list 3 finished members"

# Start the sweep; freeze it once the long member has a rolling checkpoint.
interrupted=0
for try in 1 2 3 4 5; do
  rm -rf s
  "$swell" sweep sweep.json --out s --quiet 2>s.err &
  pid=$!
  deadline=$((SECONDS + 120))
  # compgen tests the glob itself: `ls` of its expansion fails whenever the
  # run rotates a rolling checkpoint away in between (every 10 steps, a few
  # milliseconds on a fast machine), which made every try miss.
  while kill -0 $pid 2>/dev/null && ! compgen -G "s/long/rolling_*.checkpoint" >/dev/null; do
    [ $SECONDS -lt $deadline ] || fail "no rolling checkpoint of the long member after 120 s"
    sleep 0.01
  done
  if kill -STOP $pid 2>/dev/null && [ ! -e s/long/summary.json ]; then
    kill -TERM $pid; kill -CONT $pid
    interrupted=1
    break
  fi
  kill -CONT $pid 2>/dev/null; wait $pid
  echo "note: the long member finished before it was frozen (try $try)"
done
[ $interrupted = 1 ] || fail "five sweeps ended before they could be interrupted"
wait $pid; rc=$?
[ $rc = 3 ] || { cat s.err; fail "SIGTERM: exit code $rc, expected 3"; }
grep -q '"status": "finished"' s/short/summary.json || fail "the short member did not finish before the signal"
grep -q '"status": "interrupted"' s/long/summary.json || fail "s/long/summary.json does not say interrupted"
[ -e s/third ] && fail "the third member started after the signal"
grep -q '"status": "interrupted"' s/sweep.json || fail "s/sweep.json does not list the interrupted member"
before=$(stat -c %y s/short/summary.json s/short/series.csv)
cp -a s s_jobs  # the same interrupted sweep, resumed below with --jobs 2

# Without --quiet: the sweep's info lines (what it did with each member) are read here.
"$swell" sweep sweep.json --out s 2>s2.err || { cat s2.err; fail "the resumed sweep failed"; }
grep -q "member 'short' (1/3): finished before, skipped" s2.err || { cat s2.err; fail "the short member was not skipped"; }
grep -q "member 'long' (2/3): resuming its run" s2.err || { cat s2.err; fail "the long member was not resumed"; }
grep -q "member 'third' (3/3): running" s2.err || { cat s2.err; fail "the third member did not run"; }
[ "$(stat -c %y s/short/summary.json s/short/series.csv)" = "$before" ] || fail "the short member's files were written again"
for m in short long third; do
  for f in "${outputs[@]}"; do
    cmp "ref/$m/$f" "s/$m/$f" || fail "s/$m/$f differs from the uninterrupted sweep's"
  done
done

grep -q "done: 1 ran, 1 resumed, 1 skipped, 0 failed" s2.err || { cat s2.err; fail "the resumed sweep's counts are wrong"; }

# Resumed with the members in processes of their own: the same counts, the same files.
"$swell" sweep sweep.json --out s_jobs --jobs 2 2>jobs.err || { cat jobs.err; fail "the sweep resumed with --jobs 2 failed"; }
grep -q "member 'long' (2/3): started, resuming its run" jobs.err || { cat jobs.err; fail "--jobs 2 did not say that it resumes the long member"; }
grep -q "done: 1 ran, 1 resumed, 1 skipped, 0 failed" jobs.err || { cat jobs.err; fail "--jobs 2 counted the resumed member as run"; }
for m in short long third; do
  for f in "${outputs[@]}"; do
    cmp "ref/$m/$f" "s_jobs/$m/$f" || fail "s_jobs/$m/$f differs from the uninterrupted sweep's"
  done
done

"$swell" sweep sweep.json --out s 2>s3.err || { cat s3.err; fail "the third call failed"; }
grep -q "done: 0 ran, 0 resumed, 3 skipped, 0 failed" s3.err || { cat s3.err; fail "the third call did not skip every member"; }

write_sweep changed.json 0.25
"$swell" sweep changed.json --out s --quiet 2>changed.err; rc=$?
[ $rc = 2 ] || { cat changed.err; fail "a changed sweep over an existing folder: exit code $rc, expected 2"; }
grep -q "sweep folder s/long holds a run of another scene: .*differs from member 'long'" changed.err ||
  { cat changed.err; fail "the changed sweep's refusal does not name the folder and member"; }
echo "ok"
