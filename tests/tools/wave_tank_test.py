#!/usr/bin/env python3
"""tools/wave_tank.py against waves whose figures are known.

1. The committed scenes are what `scene` writes (`check`).
2. Linear theory's own wave, eta = H/2 sin(k x - omega t), written as a
   run's gauges, comes back with its height, its period and its phase speed;
   the same wave 10% lower and 5% slower comes back so.

    /usr/bin/python3 tests/tools/wave_tank_test.py WORK
"""
import csv
import json
import math
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools"))
import wave_tank as wt  # noqa: E402


def make_run(folder, height, speed_factor=1.0, fall=0.0):
    folder.mkdir(parents=True, exist_ok=True)
    th = wt.theory()
    omega = 2 * math.pi / wt.PERIOD
    k = omega / (th["c"] * speed_factor)
    with open(folder / "probes.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", "step"] + ["height_%d" % i for i in range(len(wt.GAUGES))])
        for n in range(0, 2401):
            t = n * 0.005
            w.writerow([t, n] + [wt.DEPTH + 0.5 * height * (1 - fall * (x - 1) / 3) *
                                 math.sin(k * x - omega * t) for x in wt.GAUGES])
    (folder / "summary.json").write_text(json.dumps({"points": 1, "wall_seconds": 1.0}))


def main():
    work = Path(sys.argv[1])
    subprocess.run([sys.executable, str(REPO / "tools/wave_tank.py"), "check"], check=True)
    make_run(work / "theory", wt.HEIGHT)
    make_run(work / "weak", 0.9 * wt.HEIGHT, 0.95)
    rows, c = wt.analyse(str(work / "theory"))
    th = wt.theory()
    for r in rows:
        assert abs(r["H"] / wt.HEIGHT - 1) < 0.002, r
        assert abs(r["T"] / wt.PERIOD - 1) < 0.001, r
    assert abs(c / th["c"] - 1) < 0.002, c
    rows, c = wt.analyse(str(work / "weak"))
    for r in rows:
        assert abs(r["H"] / wt.HEIGHT - 0.9) < 0.002, r
    assert abs(c / th["c"] - 0.95) < 0.003, c
    # A height falling linearly by 9% from x = 1 to 4: the fit gives the 9%.
    make_run(work / "falling", wt.HEIGHT, fall=0.09)
    rows, _ = wt.analyse(str(work / "falling"))
    assert abs(wt.fall(rows) - 0.09) < 0.002, wt.fall(rows)
    rows, _ = wt.analyse(str(work / "theory"))
    assert abs(wt.fall(rows)) < 0.002, wt.fall(rows)
    print("wave_tank: ok")


if __name__ == "__main__":
    main()
