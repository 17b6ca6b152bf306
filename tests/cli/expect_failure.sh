#!/usr/bin/env bash
# expect_failure.sh CODE PATTERN -- COMMAND [ARGS...]
# Runs COMMAND and passes when it exits with CODE and its last line on stderr
# is one line matching the extended regular expression PATTERN (or, for a
# broken scene, "@FILE": "swell: error: SCENE:LINE:COL: " then the pattern in
# FILE, where SCENE is the scene argument). A crash
# (signal, sanitizer report) never passes: its exit code is not CODE.
set -u
code=$1 pattern=$2
shift 2
[ "$1" = "--" ] && shift
if [ "${pattern:0:1}" = "@" ]; then
  scene=${!#}  # the last argument
  pattern="^swell: error: ${scene//./\\.}:[0-9]+:[0-9]+: $(head -n 1 "${pattern:1}")"
fi
err=$(mktemp)
trap 'rm -f "$err"' EXIT
"$@" >/dev/null 2>"$err"
rc=$?
last=$(tail -n 1 "$err")
if [ "$rc" != "$code" ]; then
  echo "FAIL: exit code $rc, expected $code"; echo "--- stderr:"; cat "$err"; exit 1
fi
if ! printf '%s\n' "$last" | grep -Eq -- "$pattern"; then
  echo "FAIL: last stderr line does not match /$pattern/"; echo "--- stderr:"; cat "$err"; exit 1
fi
if grep -q "AddressSanitizer\|runtime error:" "$err"; then
  echo "FAIL: sanitizer report"; cat "$err"; exit 1
fi
echo "ok: exit $rc: $last"
