#!/usr/bin/env bash
# slurm_sweep_test.sh SWELL SCENE SLURM_TOOL WORK
#
# `swell sweep --slurm` through a real Slurm scheduler: the one-node cluster
# of tools/slurm_one_node.sh (SLURM_TOOL), started here if it is not running
# (and stopped again at the end if it was started here).
#
# For a sweep of three members of SCENE (a small channel with a body, so that
# every kind of output is written), and for a sweep whose middle member blows
# up:
#   1. the plain `swell sweep` gives the reference folder;
#   2. `swell sweep --slurm` writes members.sbatch (a job array with one task
#      per member, its srun line naming swell, the sweep and the folder by
#      absolute path), collect.sbatch and submit.sh;
#   3. submit.sh is run (sbatch) and both jobs are waited for;
#   4. every member folder equals the reference's byte for byte, apart from
#      the timing content named above mask_timing below; sweep.json, written
#      by the collect job, lists each member's status; the collect job ran and
#      exited 0 (1 for the failing sweep, whose failed member does not stop
#      the others and whose error the collect step prints);
#   5. submit.sh once more: every member is skipped (its files untouched) and
#      the collect job exits 0 again;
#   6. a longer member cancelled (scancel) while it runs says "interrupted",
#      and submit.sh once more resumes it to the plain sweep's files.
#
# Each wait for jobs gives up after $SWELL_SLURM_TEST_JOB_TIMEOUT seconds
# (default 300) and prints the queue.
#
# Where no cluster can be had (Slurm not installed, not root, the daemons do
# not start), the test says so loudly and runs the generated scripts itself:
# members.sbatch once per task with SLURM_ARRAY_TASK_ID=k under bash (an
# `srun` on PATH that runs its command), then collect.sbatch, and makes the
# same comparisons. The scheduler is then not tested, the scripts still are.
# SWELL_SLURM_TEST_REQUIRE=1 makes that a failure instead (CI sets it when it
# has started the cluster, so that a silent fallback cannot pass for a test
# of the scheduler); SWELL_SLURM_TEST_FALLBACK=1 takes the fallback even where
# a cluster could be had (to test the fallback itself).
set -u
swell=$(realpath "$1") scene=$(realpath "$2") tool=$(realpath "$3") work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
work=$(pwd -P)
job_timeout=${SWELL_SLURM_TEST_JOB_TIMEOUT:-300}

fail() { echo "FAIL: $*"; exit 1; }
note() { echo "slurm_sweep_test: $*"; }

# --- The sweeps ----------------------------------------------------------------
# Frames, probes, the body's series and a final checkpoint: every file a member
# folder can hold is compared. Each member takes well under a second.
common='"/probes/front": "x", "/output/every": 0.01, "/output/vtk": true, "/output/final_checkpoint": true'
cat >good.json <<EOF
{"scene": "$scene",
 "set": {$common},
 "members": [{"name": "short", "set": {"/time/end": 0.02}},
             {"name": "faster_sound", "set": {"/time/end": 0.03, "/fluid/eos/c": 25}},
             {"name": "longer", "set": {"/time/end": 0.04}}]}
EOF
# The middle member's time step is over six times the stability limit: its run
# stops at step 6 with "run stopped at step ..." (exit 1), at run time, after
# every member's scene was found valid.
cat >failing.json <<EOF
{"scene": "$scene",
 "set": {$common},
 "members": [{"name": "ok_a", "set": {"/time/end": 0.02}},
             {"name": "blows_up", "set": {"/time/step": 0.003, "/time/end": 0.5}},
             {"name": "ok_c", "set": {"/time/end": 0.03}}]}
EOF
good_members=(short faster_sound longer)
failing_members=(ok_a blows_up ok_c)

# --- The scheduler, or the fallback ----------------------------------------------
eval "$("$tool" env)"
# One such test at a time per cluster (two builds' ctest at once): one would
# stop the cluster it started while the other's jobs run.
cluster_dir=$(dirname "$SLURM_CONF")
mkdir -p "$cluster_dir" && exec 9>"$cluster_dir/test.lock" && flock -w 900 9 || fail "cannot lock $cluster_dir/test.lock (another slurm test holds it?)"
mode=fallback why=""
if [ "${SWELL_SLURM_TEST_FALLBACK:-0}" = 1 ]; then
  why="SWELL_SLURM_TEST_FALLBACK=1 asks for the fallback"
elif ! command -v sbatch >/dev/null || ! command -v slurmctld >/dev/null; then
  why="Slurm is not installed (tools/slurm_one_node.sh install)"
elif "$tool" status >cluster_status.txt 2>&1; then
  mode=slurm
elif "$tool" start >cluster_start.txt 2>&1 9>&-; then  # the daemons must not hold the lock
  mode=slurm
  trap '"$tool" stop >/dev/null 2>&1' EXIT
else
  why="tools/slurm_one_node.sh start failed:
$(cat cluster_start.txt)"
fi
if [ $mode = slurm ]; then
  note "mode: real Slurm, the one-node cluster ($SLURM_CONF)"
else
  echo "################################################################################"
  echo "## slurm_sweep_test: NO SLURM CLUSTER: $why"
  echo "## FALLBACK: the generated job scripts are run here with bash, task by task;"
  echo "## the scheduler itself is NOT tested."
  echo "################################################################################"
  [ "${SWELL_SLURM_TEST_REQUIRE:-0}" = 1 ] && fail "SWELL_SLURM_TEST_REQUIRE=1 and no cluster"
  mkdir -p fallback-bin
  # srun's options come before the command: everything up to the first
  # absolute path (the generated line names swell by its absolute path).
  cat >fallback-bin/srun <<'EOF'
#!/usr/bin/env bash
while [ $# -gt 0 ] && [[ $1 != /* ]]; do shift; done
[ $# -gt 0 ] || { echo "srun (fallback): no command with an absolute path in the srun line" >&2; exit 2; }
exec "$@"
EOF
  chmod +x fallback-bin/srun
fi

# --- Timing content -------------------------------------------------------------
# What differs between two runs of the same member in the same folder, found by
# running a sweep twice and diffing every file (series.csv, board.csv,
# probes.csv, particles.pvd, frames/*.vtu, final.checkpoint and
# scene.resolved.json came out identical; also with 1 and 2 threads):
#   log.txt       the "[YYYY-MM-DD HH:MM:SS.mmm] " stamp that begins every line,
#                 and in the last line, "N steps in X s (Y particle-steps/s);
#                 results in DIR", X and Y;
#   summary.json  the values of "wall_seconds", "particle_steps_per_second",
#                 "interactions_per_second" and of every entry of
#                 "phase_seconds" (its phase names are compared).
# These are replaced by "<timing>" (and must be there, in their format) and the
# rest is compared byte for byte. Nothing else is excluded: the folder paths in
# log.txt are the same because the reference and the Slurm run use the same
# folder, one after the other (the reference is moved away first).
mask_timing() {  # FILE: prints it with its timing content replaced
  /usr/bin/python3 - "$1" <<'EOF'
import re, sys
path = sys.argv[1]
text = open(path, encoding="utf-8", errors="surrogateescape").read()
number = r"-?[0-9]+(?:\.[0-9]+)?(?:[eE][-+]?[0-9]+)?"
if path.endswith("log.txt"):
    text = re.sub(r"(?m)^\[\d{4}-\d\d-\d\d \d\d:\d\d:\d\d\.\d{3}\] ", "[<timing>] ", text)
    text = re.sub(r"(?m)^(\[<timing>\] info: \d+ steps in )" + number + r"( s \()" + number +
                  r"( particle-steps/s\); results in )", r"\1<timing>\2<timing>\3", text)
elif path.endswith("summary.json"):
    text = re.sub(r'("(?:wall_seconds|particle_steps_per_second|interactions_per_second)": )' + number,
                  r"\1<timing>", text)
    block = re.search(r'"phase_seconds": \{[^{}]*\}', text)
    if block:
        masked = re.sub(r'(": )' + number, r"\1<timing>", block.group(0))
        text = text[:block.start()] + masked + text[block.end():]
sys.stdout.write(text)
EOF
}

compare_folders() {  # REFERENCE GOT MEMBER...
  local ref=$1 got=$2 m f
  shift 2
  for m in "$@"; do
    [ -d "$got/$m" ] || fail "$got/$m: no member folder (the task for member '$m' did not run?)"
    diff <(cd "$ref/$m" && find . -type f -printf '%P\n' | sort) <(cd "$got/$m" && find . -type f -printf '%P\n' | sort) >files.diff ||
      { cat files.diff; fail "$got/$m holds other files than the plain sweep's $ref/$m (< plain, > Slurm)"; }
    while read -r f; do
      case $f in
        log.txt | summary.json)
          mask_timing "$ref/$m/$f" >ref.masked && mask_timing "$got/$m/$f" >got.masked || fail "cannot read $got/$m/$f"
          grep -q '<timing>' got.masked || fail "$got/$m/$f: none of the timing content this test masks is there (has the format changed?)"
          diff ref.masked got.masked >content.diff ||
            { head -n 40 content.diff; fail "$got/$m/$f differs from the plain sweep's, timing content aside (< plain, > Slurm)"; } ;;
        *) cmp "$ref/$m/$f" "$got/$m/$f" || fail "$got/$m/$f differs from the plain sweep's" ;;
      esac
    done < <(cd "$ref/$m" && find . -type f -printf '%P\n' | sort)
  done
}

statuses() {  # SWEEP_JSON: "name status" per member, in order
  /usr/bin/python3 -c '
import json, sys
for m in json.load(open(sys.argv[1]))["members"]:
    print(m["name"], m.get("status"))' "$1"
}

# --- The generated scripts ----------------------------------------------------------
check_scripts() {  # SWEEP FOLDER N
  local sweep=$work/$1 dir=$work/$2 n=$3 s=$work/$2/slurm line words i
  for f in members.sbatch collect.sbatch submit.sh; do
    [ -s "$s/$f" ] || fail "swell sweep --slurm wrote no $s/$f"
  done
  grep -qx "#SBATCH --array=0-$((n - 1))" "$s/members.sbatch" ||
    { cat "$s/members.sbatch"; fail "$s/members.sbatch lacks the line '#SBATCH --array=0-$((n - 1))' ($n members)"; }
  line=$(grep -E '^[[:space:]]*srun[[:space:]]' "$s/members.sbatch")
  [ "$(wc -l <<<"$line")" = 1 ] && [ -n "$line" ] ||
    { cat "$s/members.sbatch"; fail "$s/members.sbatch: expected one srun line, found ${line:-none}"; }
  # The line's words as bash reads them (quotes and all), for task 7.
  mapfile -t words < <(SLURM_ARRAY_TASK_ID=7 SLURM_CPUS_PER_TASK=1 bash -c "set -- $line; printf '%s\n' \"\$@\"")
  for ((i = 1; i < ${#words[@]}; ++i)); do [[ ${words[i]} == /* ]] && break; done
  [ "$(realpath "${words[i]:-none}" 2>/dev/null)" = "$swell" ] ||
    fail "the srun line does not run $swell by its absolute path: $line"
  local rest=" ${words[*]:i+1} "
  [[ $rest == " sweep $sweep "* ]] || fail "the srun line does not run 'sweep $sweep': $line"
  [[ $rest == *" --out $dir "* ]] || fail "the srun line does not write into --out $dir: $line"
  [[ $rest == *" --member 7 "* ]] || fail "the srun line does not pass --member \$SLURM_ARRAY_TASK_ID: $line"
  [[ $rest == *" --quiet "* ]] || fail "the srun line lacks --quiet: $line"
  grep -q -- "--collect" "$s/collect.sbatch" || fail "$s/collect.sbatch does not run --collect"
  grep -q "sbatch .*--dependency=afterany:" "$s/submit.sh" || fail "$s/submit.sh does not submit the collect job after the array (afterany)"
}

# --- Running them -------------------------------------------------------------------
job_field() {  # FIELD: from one line of `scontrol -o show job`, on stdin
  tr ' ' '\n' | sed -n "s/^$1=//p" | head -n 1
}

# Runs FOLDER/slurm/submit.sh; sets `array` and `collect`, the two jobs' ids.
submit() {  # FOLDER
  local dir=$work/$1
  (cd "$work" && bash "$dir/slurm/submit.sh") >"$1.submit.out" 2>&1 ||
    { cat "$1.submit.out"; fail "$dir/slurm/submit.sh failed"; }
  # The ids submit.sh printed that are jobs of this folder's scripts. An
  # earlier run of this test left jobs of the same scripts in the controller's
  # memory (MinJobAge) whose ids may appear in the output too ("0-2"): the
  # newest of each wins, as ids only grow.
  local id record
  array="" collect=""
  for id in $(grep -oE '[0-9]+' "$1.submit.out" | sort -n -u); do
    record=$(scontrol -o show job "$id" 2>/dev/null | head -n 1)
    case $(job_field Command <<<"$record") in
      "$dir/slurm/members.sbatch") [ "$(job_field ArrayJobId <<<"$record")" = "$id" ] && array=$id ;;
      "$dir/slurm/collect.sbatch") collect=$id ;;
    esac
  done
  [ -n "$array" ] || { cat "$1.submit.out"; fail "submit.sh printed no id of a job array of $dir/slurm/members.sbatch"; }
  [ -n "$collect" ] || { cat "$1.submit.out"; fail "submit.sh printed no id of a job of $dir/slurm/collect.sbatch"; }
  note "$1: job array $array, collect job $collect"
}

# Waits for the jobs of the last submit; writes FOLDER.tasks (each task's exit
# code, "k rc" a line), FOLDER.collect.out and FOLDER.collect.rc (the collect
# job's output and exit code).
wait_for_jobs() {  # FOLDER N
  local n=$2 deadline k record
  deadline=$((SECONDS + job_timeout))
  while [ -n "$(squeue -h -j "$array,$collect" -o %i 2>/dev/null)" ]; do
    if [ $SECONDS -ge $deadline ]; then
      squeue; scontrol show job "$array" "$collect"
      fail "the jobs $array and $collect did not end in ${job_timeout} s"
    fi
    sleep 1
  done
  : >"$1.tasks"
  for ((k = 0; k < n; ++k)); do
    record=$(scontrol -o show job "${array}_$k" 2>/dev/null)
    [ -n "$record" ] || fail "Slurm knows no task ${array}_$k"
    note "$1: task $k: $(job_field JobState <<<"$record"), exit $(job_field ExitCode <<<"$record")"
    echo "$k $(job_field ExitCode <<<"$record" | cut -d: -f1)" >>"$1.tasks"
  done
  local out err
  record=$(scontrol -o show job "$collect")
  note "$1: collect: $(job_field JobState <<<"$record"), exit $(job_field ExitCode <<<"$record")"
  job_field ExitCode <<<"$record" | cut -d: -f1 >"$1.collect.rc"
  out=$(job_field StdOut <<<"$record") err=$(job_field StdErr <<<"$record")
  { cat "$out" 2>/dev/null; [ "$err" != "$out" ] && cat "$err" 2>/dev/null; } >"$1.collect.out"
  [ "$(job_field JobState <<<"$record")" != CANCELLED ] || fail "the collect job was cancelled (its dependency?)"
}

submit_and_wait() {  # FOLDER N
  submit "$1" && wait_for_jobs "$@"
}

# The same without a scheduler: the scripts' bodies under bash.
run_by_hand() {  # FOLDER N
  local dir=$work/$1 n=$2 k cpus rc
  cpus=$(sed -n 's/^#SBATCH --cpus-per-task=\([0-9]*\).*/\1/p' "$dir/slurm/members.sbatch")
  : >"$1.tasks"
  for ((k = 0; k < n; ++k)); do
    (cd "$work" && PATH="$work/fallback-bin:$PATH" SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_JOB_ID=1 \
       SLURM_JOB_ID=$((k + 2)) SLURM_CPUS_PER_TASK=${cpus:-1} SLURM_SUBMIT_DIR=$work \
       bash "$dir/slurm/members.sbatch") >"$1.task$k.out" 2>&1
    rc=$?
    note "$1: task $k (by hand): exit $rc"
    echo "$k $rc" >>"$1.tasks"
  done
  (cd "$work" && PATH="$work/fallback-bin:$PATH" SLURM_JOB_ID=$((n + 2)) SLURM_SUBMIT_DIR=$work \
     bash "$dir/slurm/collect.sbatch") >"$1.collect.out" 2>&1
  echo $? >"$1.collect.rc"
  note "$1: collect (by hand): exit $(cat "$1.collect.rc")"
}

through_slurm() {  # FOLDER N
  if [ $mode = slurm ]; then submit_and_wait "$@"; else run_by_hand "$@"; fi
}

# --- The sweep whose members all finish ---------------------------------------------
start=$SECONDS
"$swell" sweep good.json --out "$work/good" --quiet 2>good.plain.err || { cat good.plain.err; fail "the plain sweep failed"; }
mv good good.plain
"$swell" sweep good.json --slurm --out "$work/good" --threads 1 >good.generate.out 2>&1 ||
  { cat good.generate.out; fail "swell sweep --slurm failed"; }
grep -q "submit.sh" good.generate.out || { cat good.generate.out; fail "swell sweep --slurm does not say how to submit"; }
check_scripts good.json good 3
[ -e good/sweep.json ] && fail "swell sweep --slurm wrote good/sweep.json before any member ran"
through_slurm good 3
while read -r k rc; do
  [ "$rc" = 0 ] || { cat good.task$k.out 2>/dev/null; fail "the task of member $k (${good_members[k]}) exited $rc"; }
done <good.tasks
compare_folders good.plain good "${good_members[@]}"
[ -e good/sweep.json ] || { cat good.collect.out; fail "the collect step wrote no good/sweep.json"; }
[ "$(statuses good/sweep.json)" = "$(printf '%s finished\n' "${good_members[@]}")" ] ||
  { cat good/sweep.json; fail "good/sweep.json does not list every member finished, in order"; }
cmp good.plain/sweep.json good/sweep.json || fail "good/sweep.json differs from the plain sweep's"
[ "$(cat good.collect.rc)" = 0 ] || { cat good.collect.out; fail "the collect step exited $(cat good.collect.rc), expected 0"; }
note "good sweep: every member equals the plain sweep's, collect exit 0 ($((SECONDS - start)) s)"

# Submitted again: nothing is run twice.
member_files() { (cd good && find "${good_members[@]}" -type f -printf '%p %T@ %s\n' | sort); }
before=$(member_files)
start=$SECONDS
through_slurm good 3
while read -r k rc; do [ "$rc" = 0 ] || fail "resubmitted: the task of member $k exited $rc"; done <good.tasks
[ "$(member_files)" = "$before" ] || fail "resubmitted, a finished member's files were written again"
[ "$(cat good.collect.rc)" = 0 ] || { cat good.collect.out; fail "resubmitted: the collect step exited $(cat good.collect.rc)"; }
note "good sweep resubmitted: every member skipped, collect exit 0 ($((SECONDS - start)) s)"

# --- The sweep with a failing member --------------------------------------------------
start=$SECONDS
"$swell" sweep failing.json --out "$work/failing" --quiet 2>failing.plain.err
rc=$?
[ $rc = 1 ] || { cat failing.plain.err; fail "the plain failing sweep exited $rc, expected 1"; }
mv failing failing.plain
"$swell" sweep failing.json --slurm --out "$work/failing" --threads 1 >failing.generate.out 2>&1 ||
  { cat failing.generate.out; fail "swell sweep --slurm failed for the failing sweep"; }
check_scripts failing.json failing 3
through_slurm failing 3
[ "$(cat failing.tasks)" = "$(printf '0 0\n1 1\n2 0')" ] ||
  { cat failing.tasks; fail "expected the tasks of members 0 and 2 to exit 0 and that of blows_up 1 (above: task, exit)"; }
compare_folders failing.plain failing "${failing_members[@]}"
[ "$(statuses failing/sweep.json)" = "$(printf 'ok_a finished\nblows_up failed\nok_c finished')" ] ||
  { cat failing/sweep.json; fail "failing/sweep.json does not list blows_up failed and the others finished"; }
cmp failing.plain/sweep.json failing/sweep.json || fail "failing/sweep.json differs from the plain sweep's"
[ "$(cat failing.collect.rc)" = 1 ] || { cat failing.collect.out; fail "the collect step exited $(cat failing.collect.rc), expected 1"; }
grep -q "blows_up.*run stopped at step 6, t = 0.018 s" failing.collect.out ||
  { cat failing.collect.out; fail "the collect step's output does not list blows_up with its error"; }
grep -qE "ok_[ac].*(fail|error|run stopped)" failing.collect.out &&
  { cat failing.collect.out; fail "the collect step lists a member that finished as failed"; }
note "failing sweep: blows_up failed alone, the others equal the plain sweep's, collect exit 1 ($((SECONDS - start)) s)"

# --- Cancelled under Slurm, resumed by submitting again ---------------------------------
# scancel does what a time limit does (with members.sbatch's --signal, a
# little earlier): SIGTERM to the task's swell through srun, SIGKILL KillWait
# seconds later. The member must save its state and say "interrupted"; the
# array submitted again resumes it, and it ends as the plain sweep's member.
# Only with a scheduler: without one, the same resume is cli.sweep_interrupt_and_resume.
if [ $mode = slurm ]; then
  start=$SECONDS
  cat >long.json <<EOF
{"scene": "$scene",
 "set": {$common, "/output/checkpoint_every_steps": 10},
 "members": [{"name": "long", "set": {"/time/end": 0.6}}]}
EOF
  "$swell" sweep long.json --out "$work/long" --quiet 2>long.plain.err || { cat long.plain.err; fail "the plain long sweep failed"; }
  mv long long.plain
  status=""
  for try in 1 2 3; do
    rm -rf long
    "$swell" sweep long.json --slurm --out "$work/long" --threads 1 >long.generate.out 2>&1 ||
      { cat long.generate.out; fail "swell sweep --slurm failed for the long sweep"; }
    submit long
    # Cancelled as soon as it has a rolling checkpoint (10 steps in; it runs 1200).
    deadline=$((SECONDS + job_timeout))
    until compgen -G "long/long/rolling_*.checkpoint" >/dev/null || [ -e long/long/summary.json ]; do
      [ $SECONDS -lt $deadline ] || { squeue; fail "the long member wrote no rolling checkpoint in ${job_timeout} s"; }
      sleep 0.01
    done
    scancel "$array" || fail "scancel $array failed"
    wait_for_jobs long 1
    status=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["status"])' long/long/summary.json 2>/dev/null)
    [ "$status" = interrupted ] && break
    note "try $try: the long member was '${status:-without a summary}' when scancel reached it"
  done
  [ "$status" = interrupted ] || fail "three tries, and the long member was never interrupted by scancel"
  grep -q '"interrupted_by": "SIGTERM"' long/long/summary.json || fail "long/long/summary.json does not name SIGTERM"
  compgen -G "long/long/rolling_*.checkpoint" >/dev/null || fail "the cancelled member left no rolling checkpoint"
  [ "$(statuses long/sweep.json)" = "long interrupted" ] || { cat long/sweep.json; fail "long/sweep.json does not list the member interrupted"; }
  [ "$(cat long.collect.rc)" = 1 ] || { cat long.collect.out; fail "after the cancel, the collect step exited $(cat long.collect.rc), expected 1"; }
  grep -q "^long: interrupted" long.collect.out || { cat long.collect.out; fail "the collect step does not list the member interrupted"; }
  submit_and_wait long 1
  [ "$(cat long.tasks)" = "0 0" ] || fail "submitted again, the long member's task exited $(cut -d' ' -f2 long.tasks)"
  grep -q "member 'long' (1/1): resuming its run" long/sweep_log.txt || { cat long/sweep_log.txt; fail "submitted again, the long member was not resumed"; }
  [ "$(statuses long/sweep.json)" = "long finished" ] || { cat long/sweep.json; fail "resumed, long/sweep.json does not list the member finished"; }
  [ "$(cat long.collect.rc)" = 0 ] || { cat long.collect.out; fail "resumed, the collect step exited $(cat long.collect.rc)"; }
  # A resumed run's log and summary tell of the resumption (and its summary
  # counts this run's steps): every other file must be the plain sweep's.
  diff <(cd long.plain/long && find . -type f -printf '%P\n' | sort) <(cd long/long && find . -type f -printf '%P\n' | sort) ||
    fail "the resumed member holds other files than the plain sweep's (< plain, > resumed)"
  while read -r f; do
    cmp "long.plain/long/$f" "long/long/$f" || fail "long/long/$f of the resumed member differs from the plain sweep's"
  done < <(cd long.plain/long && find . -type f ! -name log.txt ! -name summary.json -printf '%P\n')
  note "long sweep: cancelled, interrupted by SIGTERM, resumed when submitted again, equal to the plain sweep's ($((SECONDS - start)) s)"
else
  note "no scheduler: the cancel-and-resume part is skipped (cli.sweep_interrupt_and_resume covers resuming)"
fi

echo "slurm sweep ($mode): ok"
