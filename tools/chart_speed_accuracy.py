#!/usr/bin/env python3
"""Speed against accuracy for the dam break: the surge front's largest error
over T in [0.5, 3] against the run's wall time, across spacing, time step,
kernel, precision of the pair sums (hollow markers: single), the fixed step
against the CFL step (/time/step_rule "cfl", DualSPHysics's rule) and 2D
against 3D; the error against Martin & Moyce (1952) on the left,
against the finest run (2D cubic a/50, the converged answer of the model) on
the right. The left panel is bounded below by what the model leaves out (the
gate, the floor's friction: docs/decisions.md), the right one shows what each
bit of resolution buys.

    /usr/bin/python3 tools/chart_speed_accuracy.py --out docs/figures/speed_vs_accuracy.png

Each point is one `swell run` of scenes/dam_break/dam_break_{2d,3d}.json with
--set overrides (listed in the CSV written next to the PNG). The error is
max |Z_swell(T) - Z_data| / Z_data over the data's rows with 0.5 <= T <= 3,
Z_swell interpolated linearly in the front series (probes.csv, every step).
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

import chart_common

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
A = 0.1  # the column's width in the scenes [m]
G = 9.81

# (label, dimension, overrides). a/N = spacing; c tau / h in the labels' sense.
CONFIGS = [
    ("2D cubic a/12.5", 2, ["/fluid/spacing=0.008", "/time/step=0.00008"]),
    ("2D cubic a/25", 2, []),
    ("2D cubic a/25, tau/2", 2, ["/time/step=0.00002"]),
    ("2D cubic a/50", 2, ["/fluid/spacing=0.002", "/time/step=0.00002"]),
    ("2D Wendland a/25, h=1.3dx", 2, ["/fluid/kernel/type=wendland_c2", "/fluid/smoothing_ratio=1.3"]),
    ("2D Wendland a/50, h=1.3dx", 2, ["/fluid/kernel/type=wendland_c2", "/fluid/smoothing_ratio=1.3",
                                      "/fluid/spacing=0.002", "/time/step=0.00002"]),
    ("2D cubic a/25, single", 2, ["/fluid/precision=single"]),
    ("2D cubic a/50, single", 2, ["/fluid/spacing=0.002", "/time/step=0.00002", "/fluid/precision=single"]),
    ("2D cubic a/25, CFL 0.2", 2, ["/time/step_rule=cfl", "/time/step=0.001"]),
    ("2D cubic a/50, CFL 0.2", 2, ["/fluid/spacing=0.002", "/time/step_rule=cfl", "/time/step=0.001"]),
    ("2D cubic a/50, CFL 0.4", 2, ["/fluid/spacing=0.002", "/time/step_rule=cfl", "/time/cfl=0.4",
                                   "/time/step=0.001"]),
    ("3D cubic a/10", 3, ["/time/end=0.215"]),
    ("3D cubic a/10, CFL 0.2", 3, ["/time/end=0.215", "/time/step_rule=cfl", "/time/step=0.001"]),
    ("3D cubic a/15", 3, ["/fluid/spacing=0.006667", "/time/step=0.0000667", "/time/end=0.215"]),
    ("3D cubic a/15, single", 3, ["/fluid/spacing=0.006667", "/time/step=0.0000667", "/time/end=0.215",
                                  "/fluid/precision=single"]),
]


def data():
    rows = []
    with open(os.path.join(ROOT, "tests", "data", "martin_moyce_1952_surge_front.csv")) as f:
        for line in f:
            if line.startswith("#") or line.startswith("T"):
                continue
            t, z = line.strip().split(",")
            rows.append((float(t), float(z)))
    return rows


def interpolate(series, t):
    for (t0, z0), (t1, z1) in zip(series, series[1:]):
        if t0 <= t <= t1:
            return z0 + (z1 - z0) * (t - t0) / (t1 - t0) if t1 > t0 else z0
    raise ValueError(f"T = {t} outside the run")


def run(swell, dimension, overrides, threads, folder):
    scene = os.path.join(ROOT, "scenes", "dam_break", f"dam_break_{dimension}d.json")
    cmd = [swell, "run", scene, "--quiet", "--out", folder, "--set", "/output/vtk=false",
           "--set", "/probes/every=0"]
    for o in overrides:
        cmd += ["--set", o]
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    scale = (2 * G / A) ** 0.5
    front = []
    with open(os.path.join(folder, "probes.csv")) as f:
        for r in csv.DictReader(f):
            front.append((float(r["time"]) * scale, float(r["front_x"]) / A))
    errors = [abs(interpolate(front, t) - z) / z for t, z in data() if 0.5 <= t <= 3.0]
    return summary, max(errors), front


REFERENCE = "2D cubic a/50"


def difference(front, reference):
    times = [0.5 + 0.05 * k for k in range(51)]
    return max(abs(interpolate(front, t) - interpolate(reference, t)) / interpolate(reference, t)
               for t in times)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--swell", default=os.path.join(ROOT, "build", "bin", "swell"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "figures", "speed_vs_accuracy.png"))
    ap.add_argument("--from-csv", help="replot from the CSV a previous run wrote, without running")
    args = ap.parse_args()
    if args.from_csv:
        rows = chart_common.read_rows(args.from_csv, ["dimension", "wall_seconds", "max_front_error",
                                                      "difference_from_finest"])
        plot(rows, args.out, args.threads)
        return

    rows, fronts = [], {}
    with tempfile.TemporaryDirectory() as tmp:
        for k, (label, dim, overrides) in enumerate(CONFIGS):
            summary, error, front = run(args.swell, dim, overrides, args.threads, os.path.join(tmp, str(k)))
            fronts[label] = front
            rows.append({"label": label, "dimension": dim, "overrides": " ".join(overrides),
                         "points": summary["points"], "steps": summary["steps"],
                         "wall_seconds": summary["wall_seconds"], "max_front_error": error})
            print(f"{label:<28} {summary['points']:>7} points {summary['steps']:>6} steps "
                  f"{summary['wall_seconds']:8.2f} s  max front error {100 * error:5.1f}%", flush=True)
    for r in rows:
        r["difference_from_finest"] = difference(fronts[r["label"]], fronts[REFERENCE])

    chart_common.write_rows(rows, args.out)
    plot(rows, args.out, args.threads)


def plot(rows, out, threads):
    fig, (ax, bx) = chart_common.two_panels()
    for k, r in enumerate(rows):  # one colour per configuration in both panels
        marker = "o" if r["dimension"] == 2 else "s"
        if "CFL" in r["label"]:  # triangles: the CFL step
            marker = "^" if r["dimension"] == 2 else "v"
        style = chart_common.style(k, r["label"])
        ax.semilogx(r["wall_seconds"], 100 * r["max_front_error"], marker, label=r["label"], **style)
        if r["label"] != REFERENCE:
            bx.loglog(r["wall_seconds"], 100 * r["difference_from_finest"], marker, **style)
    ax.axhline(10, color="k", lw=0.6, ls="--")
    ax.text(ax.get_xlim()[0], 10.3, " 10% bound", fontsize=7)
    ax.set_xlabel(f"wall time [s], {threads} threads")
    ax.set_ylabel("largest front error, T in [0.5, 3] [%]")
    ax.set_title("against Martin & Moyce (1952)", fontsize=10)
    bx.set_xlabel(f"wall time [s], {threads} threads")
    bx.set_title(f"against the finest run ({REFERENCE})", fontsize=10)
    for a in (ax, bx):
        a.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=7)
    chart_common.save(fig, out, "Dam break: accuracy against cost")


if __name__ == "__main__":
    sys.exit(main())
