#!/usr/bin/env python3
"""tools/steady_wave.py judges a wave by the steady-wave test: run folders made here
with known gauges and counts. A wave whose gauges wander by well under 2h and
whose count stays within 2% is steady; one gauge that rises by 3h over the
interval, a count that grows by 3%, a run that failed, or a point balance that
does not close each make it not steady (--check exits 1, and --row says
which run and where).

    /usr/bin/python3 tests/tools/steady_wave_test.py WORK
"""
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
H = 0.02  # spacing 0.02, smoothing ratio 1: 2h = 0.04 m
GAUGES = 10


def make_run(folder, rise=0.0, count_growth=0.0, status="finished", closes=True):
    folder.mkdir(parents=True, exist_ok=True)
    boxes = [{"min": [-0.1, -0.3, -0.8 + 0.1 * k], "max": [0.1, 0.3, -0.7 + 0.1 * k]}
             for k in range(GAUGES)]
    scene = {"fluid": {"spacing": H, "smoothing_ratio": 1.0},
             "probes": {"every": 0.01, "surface": boxes}}
    (folder / "scene.resolved.json").write_text(json.dumps(scene))
    rng = np.random.default_rng(1)
    t = np.arange(0.0, 10.0 + 1e-9, 0.01)
    columns = [t]
    for k in range(GAUGES):
        # a level, 2 mm of noise and a 5 mm, 1 Hz swell: steady at 2h = 40 mm
        level = -0.12 + 0.01 * k + 0.002 * rng.standard_normal(t.size) + 0.005 * np.sin(2 * np.pi * t)
        if k == 4:
            level = level + rise * np.clip((t - 2.0) / 8.0, 0.0, 1.0)
        columns.append(level)
    header = "time," + ",".join(f"surface_{k}" for k in range(GAUGES))
    np.savetxt(folder / "probes.csv", np.column_stack(columns), delimiter=",", header=header,
               comments="")
    ts = np.arange(0.0, 10.0 + 1e-9, 0.05)
    count = 44700 + 200 * np.sin(3 * ts) + 44700 * count_growth * np.clip((ts - 2.0) / 8.0, 0, 1)
    np.savetxt(folder / "series.csv", np.column_stack([ts, np.round(count)]), delimiter=",",
               header="time,fluid_points", comments="", fmt="%.6g")
    (folder / "summary.json").write_text(json.dumps(
        {"status": status, "point_balance": {"closes": closes}}))
    return folder


def judge(folder):
    r = subprocess.run([sys.executable, str(REPO / "tools/steady_wave.py"), str(folder),
                        "--from", "2", "--to", "10", "--check", "--row"],
                       capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def main():
    work = Path(sys.argv[1])
    failures = []
    # (name, how the run differs, exit code, what the row must say)
    cases = [("steady", {}, 0, ["| 0.89% |", "| yes |"]),
             ("gauge_rises_3h", {"rise": 3 * H}, 1, ["| 0.05", "(-0.35)", "| NO |"]),
             ("count_grows_3pct", {"count_growth": 0.03}, 1, ["| 3.", "| NO |"]),
             ("run_failed", {"status": "failed"}, 1, ["| failed |", "| NO |"]),
             ("balance_open", {"closes": False}, 1, ["DOES NOT close", "| NO |"])]
    for name, knobs, expected_rc, expected_text in cases:
        rc, out = judge(make_run(work / name, **knobs))
        if rc != expected_rc or not all(text in out for text in expected_text):
            failures.append(f"{name}: exit {rc} (expected {expected_rc}), output {out.strip()!r} "
                            f"(expected to contain {expected_text!r})")
    for f in failures:
        print("steady_wave: FAIL", f)
    if failures:
        sys.exit(1)
    print("steady_wave: ok")


if __name__ == "__main__":
    main()
