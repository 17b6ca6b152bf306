#!/usr/bin/env bash
# sweep_jobs.sh SWELL SCENE WORK
# The ways of running a sweep's members give the same member folders:
#  - `swell sweep` (one after the other, 2 threads each) and `--jobs 2` (two
#    processes of one thread each) write the same files, byte for byte, but
#    for what measures wall time (log.txt, the timings in summary.json);
#  - `--member K` alone writes member K's folder as the whole sweep does;
#  - a member that fails does not stop the others: it is listed in sweep.json
#    with its error, the exit code is 1, and `--collect` lists it too.
set -u
swell=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

# The summary without what depends on wall time.
untimed() {
  /usr/bin/python3 -c '
import json, sys
s = json.load(open(sys.argv[1]))
for k in ("wall_seconds", "particle_steps_per_second", "interactions_per_second", "phase_seconds"):
    s.pop(k, None)
print(json.dumps(s, sort_keys=True, indent=1))' "$1"
}
same_member() {  # same_member A B: every file but log.txt equal, the summary untimed
  local a=$1 b=$2 f
  [ -f "$a/summary.json" ] && [ -f "$b/summary.json" ] || fail "$a or $b has no summary"
  for f in $(cd "$a" && find . -type f ! -name log.txt ! -name summary.json | sort); do
    cmp -s "$a/$f" "$b/$f" || fail "$a/$f and $b/$f differ"
  done
  [ "$(cd "$a" && find . -type f | sort)" = "$(cd "$b" && find . -type f | sort)" ] ||
    fail "$a and $b hold different files"
  [ "$(untimed "$a/summary.json")" = "$(untimed "$b/summary.json")" ] ||
    fail "$a/summary.json and $b/summary.json differ in more than their timings"
}

# Three members; the third's time step is six times the stability limit, so
# it blows up a few steps in.
cat >sweep.json <<EOF2
{"scene": "$scene", "set": {"/time/end": 0.03},
 "members": [{"name": "mu2", "set": {"/bodies/0/controller/mu": 2}},
             {"name": "mu20", "set": {"/bodies/0/controller/mu": 20}},
             {"name": "blows_up", "set": {"/time/step": 0.003}}]}
EOF2

"$swell" sweep sweep.json --out one --threads 2 --quiet 2>one.err
[ $? -eq 1 ] || { cat one.err; fail "a sweep with a failing member did not exit with 1"; }
"$swell" sweep sweep.json --out two --jobs 2 >two.out 2>two.err
[ $? -eq 1 ] || { cat two.out two.err; fail "--jobs 2 with a failing member did not exit with 1"; }
for m in mu2 mu20; do
  grep -q '"status": "finished"' "one/$m/summary.json" || fail "member $m did not finish"
  same_member "one/$m" "two/$m"
done
cmp -s one/mu2/board.csv one/mu20/board.csv && fail "members mu2 and mu20 are the same: the override did nothing"
grep -q 'sweep: 3/3 done (1 failed), 0 running, 0 to go; elapsed' two.out ||
  { cat two.out; fail "--jobs 2 printed no final progress line with done, failed, running and to go"; }
for d in one two; do
  /usr/bin/python3 - "$d/sweep.json" <<'EOF2' || fail "$d/sweep.json does not list the failed member with its error"
import json, sys
m = {x["name"]: x for x in json.load(open(sys.argv[1]))["members"]}
assert m["mu2"]["status"] == "finished" and m["mu20"]["status"] == "finished", m
assert m["blows_up"]["status"] == "failed", m["blows_up"]
assert "exceeds the stability limit" in m["blows_up"]["error"], m["blows_up"]
EOF2
done

# One member alone, as a job array's task runs it.
"$swell" sweep sweep.json --out alone --member 1 --threads 1 --quiet 2>alone.err ||
  { cat alone.err; fail "--member 1 failed"; }
[ -d alone/mu20 ] && [ ! -e alone/mu2 ] && [ ! -e alone/blows_up ] || fail "--member 1 ran other members"
same_member one/mu20 alone/mu20
"$swell" sweep sweep.json --out alone --collect >collect.out; rc=$?
[ $rc -eq 1 ] || fail "--collect with members not run exited with $rc, not 1"
grep -q '^mu2: not run$' collect.out && grep -q '1 of 3 members finished' collect.out ||
  { cat collect.out; fail "--collect does not list the members not run"; }
"$swell" sweep sweep.json --out two --collect >collect2.out
grep -q '^blows_up: failed: .*exceeds the stability limit' collect2.out ||
  { cat collect2.out; fail "--collect does not list the failed member with its error"; }
"$swell" sweep sweep.json --member 3 --out alone 2>range.err && fail "--member 3 of 3 was accepted"
grep -q -- '--member 3: .*has 3 members; expected 0 to 2' range.err || { cat range.err; fail "--member out of range: unclear message"; }
echo "sweep jobs: ok"
