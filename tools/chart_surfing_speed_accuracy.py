#!/usr/bin/env python3
"""Speed against accuracy for the surfing scene (chart 1's second half): the
controller's mean |Z - Z~| over the controlled 1.5 s against the run's wall
time (left), and the mean |Z - Z_fine| against the finest run, the difference
that each bit of cost buys (right), across spacing, time step and precision of
the pair sums (hollow markers: single).

    /usr/bin/python3 tools/chart_surfing_speed_accuracy.py --out docs/figures/speed_vs_accuracy_surfing.png

Each point is one `swell run` of scenes/surfing/surfing_quick.json (the board
held until t = 1.5 s, then controlled to t = 3 s; spacing 0.03, a 0.6 m wide
periodic channel) with --set overrides, listed in the CSV written next to the
PNG. The finest run has spacing 0.02 (the paper's) in that channel; the time
steps keep c tau / h at 1/3 or below. Z and Z~ are the board's series
(board.csv, every 0.0075 s); the means are over its controlled rows.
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
SCENE = os.path.join(ROOT, "scenes", "surfing", "surfing_quick.json")
REFERENCE = "spacing 0.02"

# (label, overrides)
CONFIGS = [
    ("spacing 0.03", []),
    ("spacing 0.03, single", ["/fluid/precision=single"]),
    ("spacing 0.03, tau/2", ["/time/step=0.00025"]),
    ("spacing 0.02", ["/fluid/spacing=0.02", "/time/step=0.000333"]),
    ("spacing 0.02, single", ["/fluid/spacing=0.02", "/time/step=0.000333", "/fluid/precision=single"]),
]


def run(swell, overrides, threads, folder):
    command = [swell, "run", SCENE, "--out", folder, "--set", "/output/vtk=false"]
    for o in overrides:
        command += ["--set", o]
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    done = subprocess.run(command, env=env, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(command)} failed:\n{done.stderr.strip()}")
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    series = []  # (t, Z, Z - Z~) of the controlled rows
    with open(os.path.join(folder, "board.csv")) as f:
        for row in csv.DictReader(f):
            if row["held"] == "0":
                series.append((float(row["time"]), float(row["Z"]), float(row["tracking_error"])))
    return summary, series


def difference(series, reference):
    """Mean |Z - Z_fine| over the times both have (the same sampling times)."""
    fine = {round(t, 6): z for t, z, _ in reference}
    pairs = [(z, fine[round(t, 6)]) for t, z, _ in series if round(t, 6) in fine]
    return sum(abs(a - b) for a, b in pairs) / len(pairs)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--swell", default=os.path.join(ROOT, "build", "bin", "swell"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "figures", "speed_vs_accuracy_surfing.png"))
    ap.add_argument("--from-csv", help="replot from the CSV a previous run wrote, without running")
    args = ap.parse_args()
    if args.from_csv:
        rows = chart_common.read_rows(args.from_csv, ["wall_seconds", "mean_tracking_error",
                                                      "difference_from_finest"])
        plot(rows, args.out, args.threads)
        return

    rows, series = [], {}
    with tempfile.TemporaryDirectory() as tmp:
        for k, (label, overrides) in enumerate(CONFIGS):
            summary, s = run(args.swell, overrides, args.threads, os.path.join(tmp, str(k)))
            if not s:
                sys.exit(f"{label}: no controlled rows in board.csv")
            series[label] = s
            error = sum(abs(e) for _, _, e in s) / len(s)
            rows.append({"label": label, "overrides": " ".join(overrides), "points": summary["points"],
                         "steps": summary["steps"], "wall_seconds": summary["wall_seconds"],
                         "mean_tracking_error": error})
            print(f"{label:<24} {summary['points']:>7} points {summary['steps']:>6} steps "
                  f"{summary['wall_seconds']:8.2f} s  mean |Z - Z~| {error:.4f} m", flush=True)
    for r in rows:
        r["difference_from_finest"] = difference(series[r["label"]], series[REFERENCE])

    chart_common.write_rows(rows, args.out)
    plot(rows, args.out, args.threads)


def plot(rows, out, threads):
    fig, (ax, bx) = chart_common.two_panels()
    for k, r in enumerate(rows):
        style = chart_common.style(k, r["label"])
        ax.semilogx(r["wall_seconds"], 100 * r["mean_tracking_error"], "o", label=r["label"], **style)
        if r["label"] != REFERENCE:
            bx.semilogx(r["wall_seconds"], 100 * r["difference_from_finest"], "o", **style)
    for a in (ax, bx):
        a.set_xlabel(f"wall time [s], {threads} threads")
        a.grid(True, which="both", lw=0.3)
    ax.set_ylabel("mean |Z - Z~| under control [cm]")
    ax.set_title("the controller's error (the paper's Table 1 measure)", fontsize=10)
    bx.set_ylabel("mean |Z - Z_fine| [cm]")
    bx.set_title(f"against the finest run ({REFERENCE})", fontsize=10)
    ax.legend(fontsize=7)
    chart_common.save(fig, out, "Surfing (quick channel, 1.5 s under control): accuracy against cost")


if __name__ == "__main__":
    sys.exit(main())
