#!/usr/bin/env bash
# table1_reduced.sh SWELL REPO WORK
# The paper's Table 1 made small enough for CI: the quick surfing scene
# relaxed to t = 1.5, then 2 mu x 2 theta~ x 1 Z~ members, 0.5 s under
# control, with --jobs 2; tools/table1.py must give the paper's layout (rows
# mu, columns theta~, the cumulative-error row and column) and each cell must
# be the member's own summary (one Z~: the mean over Z~ is that member).
set -u
swell=$1 repo=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
scene=$repo/scenes/surfing/surfing_quick.json

"$swell" run "$scene" --set /time/end=1.5 --set /output/vtk=false --out relaxed --quiet 2>relax.err ||
  { cat relax.err; fail "the relaxation failed"; }
cat >sweep.json <<EOF2
{"scene": "$scene", "from": "relaxed/final.checkpoint",
 "set": {"/time/end": 2.0, "/output/vtk": false, "/output/final_checkpoint": false, "/probes/every": 0.01},
 "grid": {"/bodies/0/controller/mu": [2, 5],
          "/bodies/0/controller/target_theta": [-0.06, -0.07],
          "/bodies/0/controller/target_z": [-0.4]}}
EOF2
"$swell" sweep sweep.json --out sweep --jobs 2 >sweep.out 2>&1 || { cat sweep.out; fail "the sweep failed"; }
/usr/bin/python3 "$repo/tools/table1.py" sweep --out table/table1.md --check >table.out 2>&1 ||
  { cat table.out; fail "tools/table1.py failed"; }
for f in table1.md table1.csv table1_fig5.png table1_fig6.png table1_heatmap.png; do
  [ -s "table/$f" ] || fail "tools/table1.py wrote no table/$f"
done
/usr/bin/python3 - <<'EOF2' || fail "the table's layout or numbers are not the members'"
import json
lines = open("table/table1.md").read().split("**Ours")[1].split("**")[1].strip().splitlines()
assert lines[0].replace(" ", "") == "|mu\\theta~|-0.06|-0.07|C.E.|", lines[0]
rows = {l.split("|")[1].strip(): [c.strip() for c in l.split("|")[2:-1]] for l in lines[2:]}
assert list(rows) == ["2", "5", "C.E."], list(rows)
index = json.load(open("sweep/sweep.json"))["members"]
error = {}
for m in index:
    s = json.load(open(f"sweep/{m['name']}/summary.json"))
    assert s["status"] == "finished", (m["name"], s["status"])
    c = json.load(open(f"sweep/{m['name']}/scene.resolved.json"))["bodies"][0]["controller"]
    error[(c["mu"], c["target_theta"])] = s["bodies"]["board"]["mean_abs_tracking_error"]
for mu in (2, 5):
    for j, theta in enumerate((-0.06, -0.07)):
        assert rows[str(mu)][j] == f"{error[(mu, theta)]:.2e}", (mu, theta, rows[str(mu)][j], error[(mu, theta)])
    assert rows[str(mu)][2] == f"{error[(mu, -0.06)] + error[(mu, -0.07)]:.2e}", rows[str(mu)]
for j, theta in enumerate((-0.06, -0.07)):
    assert rows["C.E."][j] == f"{error[(2, theta)] + error[(5, theta)]:.2e}", rows["C.E."]
assert "**The paper's Table 1**" in open("table/table1.md").read()
EOF2
echo "table 1 reduced: ok"
