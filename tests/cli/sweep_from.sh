#!/usr/bin/env bash
# sweep_from.sh SWELL SCENE WORK
# A sweep with "from" starts every member from one checkpoint (a relaxed
# state, as the paper's Table 1 does): each member's run continues from the
# checkpoint's time with its own overrides, exactly as `swell run --from`
# would, and a checkpoint that is not there is refused before any member runs.
set -u
swell=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

"$swell" run "$scene" --set /time/end=0.02 --out relaxed --quiet 2>relax.err || { cat relax.err; fail "the relaxation failed"; }
cat >sweep.json <<EOF
{"scene": "$scene", "from": "relaxed/final.checkpoint",
 "set": {"/time/end": 0.03},
 "members": [{"name": "c20", "set": {"/fluid/eos/c": 20}},
             {"name": "c25", "set": {"/fluid/eos/c": 25}}]}
EOF
"$swell" sweep sweep.json --out sweep --quiet 2>sweep.err || { cat sweep.err; fail "the sweep failed"; }
for m in c20 c25; do
  grep -q '"from_checkpoint"' "sweep/$m/summary.json" || fail "$m: its summary names no checkpoint it started from"
  # The first row of its series is the checkpoint's time, not t = 0.
  first=$(sed -n 2p "sweep/$m/series.csv" | cut -d, -f1)
  [ "$first" = "0.02" ] || fail "$m: series starts at t = $first, not at the checkpoint's 0.02"
done
# The same member by hand: swell run --from with the member's override.
"$swell" run "$scene" --from relaxed/final.checkpoint --set /time/end=0.03 --set /fluid/eos/c=25 \
  --out by_hand --quiet 2>hand.err || { cat hand.err; fail "the run by hand failed"; }
cmp -s by_hand/series.csv sweep/c25/series.csv || fail "member c25 differs from swell run --from"
cmp -s sweep/c20/series.csv sweep/c25/series.csv && fail "members c20 and c25 are the same: the override did nothing"

sed 's|relaxed/final.checkpoint|relaxed/nothing.checkpoint|' sweep.json >missing.json
if "$swell" sweep missing.json --out missing --quiet 2>missing.err; then fail "a missing checkpoint was accepted"; fi
grep -q "missing.json: /from: cannot read the checkpoint .*nothing.checkpoint: no such file" missing.err ||
  { cat missing.err; fail "the refusal does not name the file, /from and the checkpoint"; }
[ -e missing ] && [ -n "$(ls missing 2>/dev/null | grep -v sweep_log)" ] && fail "members ran before the refusal"
echo "sweep from a checkpoint: ok"
