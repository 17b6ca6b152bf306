#!/usr/bin/env python3
"""tools/spheric_test2.py against series whose figures are known.

1. The committed scenes are what `scene` writes (`check`).
2. A made-up run whose probes read the experiment's own series has no height
   error and the experiment's peaks, arrivals and mean; the same series 0.05 s
   later, 2 cm higher and 20% stronger gives those errors back: a mean height
   error near 0.02 m, arrivals 0.05 s later, peaks 1.2 times the measured.
3. `join` of a run cut at t = 2 s and its continuation gives the whole run's
   figures, and the steps and wall seconds of both.

    /usr/bin/python3 tests/tools/spheric_test2_test.py WORK
"""
import csv
import json
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools"))
import spheric_test2 as s2  # noqa: E402


def make_run(folder, delay=0.0, rise=0.0, gain=1.0, start=-1.0, end=6.5):
    folder.mkdir(parents=True, exist_ok=True)
    t, ref = s2.measured()
    names = ["time", "step"] + ["pressure_%d" % k for k in range(8)] + \
            ["height_%d" % k for k in range(4)]
    with open(folder / "probes.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        for i, x in enumerate(t):
            if x + delay > end:
                break
            if x + delay < start:
                continue
            row = [x + delay, i] + [gain * ref["P%d" % (k + 1)][i] for k in range(8)]
            row += [ref["H%d" % (k + 1)][i] + rise for k in range(4)]
            w.writerow(row)
    (folder / "summary.json").write_text(json.dumps({"points": 1, "wall_seconds": 1.0, "steps": 10,
                                                     "particle_steps_per_second": 1.0}))


def figures_of(table, label):
    with open(table) as f:
        for row in csv.DictReader(f):
            if row["run"] == label:
                return row
    raise SystemExit(f"no row {label} in {table}")


def main():
    work = Path(sys.argv[1])
    subprocess.run([sys.executable, str(REPO / "tools/spheric_test2.py"), "check"], check=True)
    make_run(work / "same")
    make_run(work / "late", delay=0.05, rise=0.02, gain=1.2)
    out = work / "compare"
    subprocess.run([sys.executable, str(REPO / "tools/spheric_test2.py"), "compare",
                    str(work / "same"), str(work / "late"), "--out", str(out),
                    "--labels", "same,late"], check=True, stdout=subprocess.DEVNULL)
    table = out / "table.csv"
    experiment, same, late = (figures_of(table, k) for k in ("experiment", "same", "late"))
    h = "H1-H4 mean abs error [m]"
    assert float(same[h]) < 1e-9, same[h]
    for key in ("P1 peak [kPa]", "P1 arrival [s]", "P3 peak [kPa]", "mean P1 over [1, 2] s [kPa]"):
        assert abs(float(same[key]) - float(experiment[key])) < 1e-9, (key, same[key])
    # 2 cm higher, 0.05 s late: the error is 2 cm plus what the delay adds.
    assert 0.02 <= float(late[h]) < 0.03, late[h]
    assert abs(float(late["P1 arrival [s]"]) - float(experiment["P1 arrival [s]"]) - 0.05) < 0.002
    assert abs(float(late["P1 peak [kPa]"]) / float(experiment["P1 peak [kPa]"]) - 1.2) < 1e-6
    # The experiment's figures themselves, as the issue quotes them.
    assert abs(float(experiment["P1 peak [kPa]"]) - 10.6) < 0.1, experiment["P1 peak [kPa]"]
    assert abs(float(experiment["P1 arrival [s]"]) - 0.394) < 0.002
    # A run to t = 2 and its continuation from there (its first row repeats t = 2).
    make_run(work / "to2", end=2.0)
    make_run(work / "from2", start=2.0)
    subprocess.run([sys.executable, str(REPO / "tools/spheric_test2.py"), "join",
                    str(work / "to2"), str(work / "from2"), "--out", str(work / "joined")],
                   check=True, stdout=subprocess.DEVNULL)
    subprocess.run([sys.executable, str(REPO / "tools/spheric_test2.py"), "compare",
                    str(work / "same"), str(work / "joined"), "--out", str(work / "compare2"),
                    "--labels", "same,joined"], check=True, stdout=subprocess.DEVNULL)
    same, joined = (figures_of(work / "compare2" / "table.csv", k) for k in ("same", "joined"))
    for key in same:
        if key not in ("run", "wall time [s]", "particle-steps/s"):
            assert same[key] == joined[key], (key, same[key], joined[key])
    assert float(joined["wall time [s]"]) == 2.0, joined["wall time [s]"]
    print("spheric_test2: ok")


if __name__ == "__main__":
    main()
