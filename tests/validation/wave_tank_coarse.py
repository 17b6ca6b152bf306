#!/usr/bin/env python3
"""The wave flume at its coarse spacing (0.02 m) against linear wave theory:
regular waves from the piston, H = 0.06 m, T = 1.2 s in water 0.5 m deep.

    wave_tank_coarse.py SWELL WORK

Bounds, from the run measured on 2026-12-22 (docs/results/validation.md)
and margins for another compiler or CPU:
  - the wave height at the first gauge (x = 1 m) within 5% of H (measured
    1.008 H), and the mean over the seven gauges within 0.92-1.02 H (0.972:
    the waves lose 6% of their height over 3 m at three points per height,
    inviscid; with the artificial viscosity 0.01 the scene had before, 0.941);
  - the period within 1% of T (1.000) and the phase speed within 4% of
    linear theory's 1.707 m/s (1.013: the finite height's speed-up is about
    1% by Stokes's third order; the rest is the method's).
"""
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "tools"))
import wave_tank as wt  # noqa: E402


def main():
    swell, work = sys.argv[1], sys.argv[2]
    run = os.path.join(work, "run")
    scene = os.path.join(REPO, "scenes", "wave_tank", "wave_tank_dx0_02.json")
    subprocess.run([swell, "run", scene, "--set", "/output/vtk=false",
                    "--set", "/output/final_checkpoint=false", "--out", run, "--quiet"],
                   check=True)
    rows, c = wt.analyse(run)
    th = wt.theory()
    first = rows[0]["H"] / wt.HEIGHT
    mean_h = sum(r["H"] for r in rows) / len(rows) / wt.HEIGHT
    mean_t = sum(r["T"] for r in rows) / len(rows) / wt.PERIOD
    speed = c / th["c"]
    print("H at x = 1: %.3f H; mean H %.3f H; T %.4f T; c %.3f c" % (first, mean_h, mean_t, speed))
    failed = []
    if not abs(first - 1) < 0.05:
        failed.append("the height at x = 1 is %.3f H, expected within 5%% of H" % first)
    if not 0.92 <= mean_h <= 1.02:
        failed.append("the mean height is %.3f H, expected 0.92-1.02 H" % mean_h)
    if not abs(mean_t - 1) < 0.01:
        failed.append("the period is %.4f T, expected within 1%%" % mean_t)
    if not abs(speed - 1) < 0.04:
        failed.append("the phase speed is %.3f of linear theory's, expected within 4%%" % speed)
    for f in failed:
        print("FAIL: " + f)
    if not failed:
        print("wave_tank coarse: ok")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
