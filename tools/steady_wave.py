#!/usr/bin/env python3
"""Does a run's wave stand still? The test of the steady wave, from a
run of scenes/surfing/steady_wave.json (or its quick variant):

    /usr/bin/python3 tools/steady_wave.py RUN [--from 2] [--to 10] [--out FIG.png] [--check] [--row]

- the free surface: each wave gauge of the scene (/probes/surface, one box
  per 0.1 m of z on the face) smoothed by a 0.25 s running mean; its peak to
  peak over [from, to] must stay under 2h (h from the resolved scene);
- the fluid count (series.csv) over the same interval: its peak to peak
  under 2% of its mean;
- the run finished (no guard failure) and its point balance closed
  (summary.json).

Prints a table and the verdict (--row: one Markdown row of a table of runs,
its header with --row-header); --check exits 1 if any of it fails. --out
draws the gauges' smoothed heights against time and the surface profile's
range against z. Uses Debian's python3-numpy and python3-matplotlib.
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

RUNNING_MEAN = 0.25  # s
COUNT_TOLERANCE = 0.02


def running_mean(t, s, width):
    dt = np.median(np.diff(t))
    n = max(1, int(round(width / dt)))
    kernel = np.ones(n) / n
    return np.convolve(s, kernel, mode="valid"), t[n // 2: n // 2 + len(s) - n + 1]


def analyse(run, start, end):
    scene = json.loads((run / "scene.resolved.json").read_text())
    h = scene["fluid"]["spacing"] * scene["fluid"]["smoothing_ratio"]
    boxes = scene.get("probes", {}).get("surface", [])
    if not boxes:
        sys.exit(f"steady_wave.py: {run}/scene.resolved.json has no /probes/surface gauges")
    gauges = np.genfromtxt(run / "probes.csv", delimiter=",", names=True)
    t = gauges["time"]
    rows = []
    for k, box in enumerate(boxes):
        smooth, ts = running_mean(t, gauges[f"surface_{k}"], RUNNING_MEAN)
        inside = (ts >= start) & (ts <= end)
        if not inside.any():
            sys.exit(f"steady_wave.py: {run} has no gauge readings in [{start}, {end}] s")
        z = 0.5 * (box["min"][2] + box["max"][2])
        part = smooth[inside]
        rows.append({"z": z, "mean": float(part.mean()), "min": float(part.min()),
                     "max": float(part.max()), "peak_to_peak": float(np.ptp(part))})
    series = np.genfromtxt(run / "series.csv", delimiter=",", names=True)
    inside = (series["time"] >= start) & (series["time"] <= end)
    count = series["fluid_points"][inside]
    summary = json.loads((run / "summary.json").read_text()) if (run / "summary.json").exists() else {}
    return {
        "h": h,
        "gauges": rows,
        "count_mean": float(count.mean()),
        "count_peak_to_peak": float(np.ptp(count)),
        "finished": summary.get("status") == "finished",
        "state": summary.get("status", "no summary.json") + (
            f" ({summary['error']})" if "error" in summary else ""),
        "balance_closes": bool(summary.get("point_balance", {}).get("closes", False)),
        "gauge_t": t,
        "gauge_raw": {k: gauges[f"surface_{k}"] for k in range(len(boxes))},
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run", type=Path)
    parser.add_argument("--from", dest="start", type=float, default=2.0)
    parser.add_argument("--to", dest="end", type=float, default=10.0)
    parser.add_argument("--out", type=Path)
    parser.add_argument("--check", action="store_true")
    parser.add_argument("--row", action="store_true")
    parser.add_argument("--row-header", action="store_true")
    args = parser.parse_args()
    if args.row_header:
        print("| run | over | largest gauge peak to peak (at z) | limit 2h | fluid count peak to peak "
              "| run ended | point balance | steady |")
        print("|---|---|---|---|---|---|---|---|")
    data_end = float(np.genfromtxt(args.run / "probes.csv", delimiter=",", names=True)["time"][-1])
    args.end = min(args.end, data_end)  # a shorter run is judged over what it has
    a = analyse(args.run, args.start, args.end)
    h = a["h"]
    share = a["count_peak_to_peak"] / a["count_mean"]
    steady = (all(g["peak_to_peak"] < 2 * h for g in a["gauges"]) and share < COUNT_TOLERANCE
              and a["finished"] and a["balance_closes"])
    if args.row:
        worst = max(a["gauges"], key=lambda g: g["peak_to_peak"])
        print(f"| {args.run.name} | [{args.start:g}, {args.end:g}] s | {worst['peak_to_peak']:.4f} m "
              f"({worst['z']:+.2f}) | {2 * h:.3f} m | {100 * share:.2f}% | {a['state']} | "
              f"{'closes' if a['balance_closes'] else 'DOES NOT close'} | "
              f"{'yes' if steady else 'NO'} |")
        if args.check and not steady:
            sys.exit(1)
        return
    print(f"{args.run}: the surface over [{args.start}, {args.end}] s, {RUNNING_MEAN} s running "
          f"mean, limit 2h = {2 * h:.3f} m")
    print("| z | mean height | min | max | peak to peak | < 2h |")
    print("|---|---|---|---|---|---|")
    for g in a["gauges"]:
        ok = g["peak_to_peak"] < 2 * h
        print(f"| {g['z']:+.2f} | {g['mean']:+.3f} | {g['min']:+.3f} | {g['max']:+.3f} | "
              f"{g['peak_to_peak']:.4f} | {'yes' if ok else 'NO'} |")
    ok_count = share < COUNT_TOLERANCE
    print(f"fluid count: mean {a['count_mean']:.0f}, peak to peak {a['count_peak_to_peak']:.0f} "
          f"({100 * share:.2f}%, limit {100 * COUNT_TOLERANCE:.0f}%): {'yes' if ok_count else 'NO'}")
    print(f"run: {a['state']}; point balance {'closes' if a['balance_closes'] else 'DOES NOT close'}")
    print("steady" if steady else "NOT steady")
    if args.out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
        t = a["gauge_t"]
        for k, g in enumerate(a["gauges"]):
            smooth, ts = running_mean(t, a["gauge_raw"][k], RUNNING_MEAN)
            left.plot(ts, smooth, lw=1, label=f"z = {g['z']:+.2f}")
        left.axvspan(args.start, args.end, color="0.92", zorder=0)
        left.set_xlabel("t [s]")
        left.set_ylabel(f"surface height, {RUNNING_MEAN} s mean [m]")
        left.legend(fontsize=6, ncol=2)
        z = [g["z"] for g in a["gauges"]]
        right.fill_between(z, [g["min"] for g in a["gauges"]], [g["max"] for g in a["gauges"]],
                           color="C0", alpha=0.4, label="range over the interval")
        right.plot(z, [g["mean"] for g in a["gauges"]], "C0", label="mean")
        right.set_xlabel("z [m]")
        right.set_ylabel("surface height [m]")
        right.legend(fontsize=8)
        fig.suptitle(f"{args.run.name}: the surface over [{args.start}, {args.end}] s")
        fig.tight_layout()
        fig.savefig(args.out, dpi=120)
        print(f"wrote {args.out}")
    if args.check and not steady:
        sys.exit(1)


if __name__ == "__main__":
    main()
