#!/usr/bin/env bash
# refused_writes_nothing.sh SWELL SCENES WORK
# A scene refused as bad input (exit code 2) leaves nothing behind: no run
# folder, nothing outside runs/ for a name that is a path, and a folder that
# held a finished run keeps its files as they were. One case per class of
# refusal, from the loader (memory, geometry, names, nesting, duplicate keys)
# to what only the built simulation or its state can say (a plugin's set-up,
# --strict, a checkpoint that does not fit).
set -u
swell=$1 scenes=$2 work=$3
rm -rf "$work" && mkdir -p "$work/cwd" && cd "$work/cwd" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
valid="$scenes/valid_small_2d.json" channel="$scenes/channel_body_2d.json"

refused() {  # FOLDER, then swell's arguments: exit code 2, FOLDER not made
  local folder=$1; shift
  "$swell" "$@" >out.txt 2>err.txt; local rc=$?
  [ $rc = 2 ] || { cat err.txt; fail "swell $*: exit code $rc, expected 2"; }
  [ "$(wc -l <err.txt)" = 1 ] || { cat err.txt; fail "swell $*: expected one line on stderr"; }
  [ -e "$folder" ] && { ls -la "$folder"; fail "swell $*: refused, but $folder was made"; }
  return 0
}
end=(--set /time/end=0.002)
refused new run "$valid" "${end[@]}" --set /fluid/spacing=1e-7 --out new
refused new run "$valid" "${end[@]}" "--set=/fluid/blocks/0/max=[0.2,0.5]" --out new
refused new run "$valid" "${end[@]}" "--set=/probes/pressure=[{\"point\":[1,1]}]" --out new
refused new run "$scenes/broken/duplicate_key.json" --out new
refused new run "$scenes/broken/nested_too_deep.json" --out new
refused new run "$channel" "${end[@]}" "--set=/boundaries/0/min=[-0.4,0.3]" "--set=/boundaries/0/max=[-0.4,0.5]" --out new
refused new run "$valid" --set /time/step=0.005 --set /time/end=0.1 --strict --out new
refused new run "$valid" "${end[@]}" --from "$valid" --out new
# A name that is a path, without --out: nothing in runs/, nothing beside it.
refused runs run "$scenes/broken/name_is_a_path.json"
[ -z "$(ls -A "$work" | grep -v '^cwd$')" ] || fail "something was written next to the work folder"
[ -z "$(ls -A . | grep -v -e '^out.txt$' -e '^err.txt$')" ] || { ls -A .; fail "something was written in the working folder"; }

# An existing run folder: a refused run into it changes nothing.
"$swell" run "$valid" "${end[@]}" --quiet --out done 2>err.txt || { cat err.txt; fail "the valid run failed"; }
before=$(cd done && find . -type f -exec stat -c '%n %s %Y' {} + | sort; ls -la --time-style=full-iso . | sort)
sleep 0.01
"$swell" run "$valid" "${end[@]}" --set /fluid/spacing=1e-7 --out done >/dev/null 2>&1; rc=$?
[ $rc = 2 ] || fail "a refused run into an existing folder: exit code $rc, expected 2"
"$swell" run "$valid" "${end[@]}" --set /time/step=0.005 --strict --out done >/dev/null 2>&1; rc=$?
[ $rc = 2 ] || fail "a --strict refusal into an existing folder: exit code $rc, expected 2"
after=$(cd done && find . -type f -exec stat -c '%n %s %Y' {} + | sort; ls -la --time-style=full-iso . | sort)
[ "$before" = "$after" ] || { diff <(echo "$before") <(echo "$after"); fail "a refused run changed the existing folder"; }
echo "refused scenes write nothing: ok"
