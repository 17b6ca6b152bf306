#!/usr/bin/env python3
"""How well each controller holds the board: issue 17's table of
controller x Z~ from run folders, with Z(t) and theta(t) plots.

    /usr/bin/python3 tools/controllers.py RUN [RUN ...] [--settle 1] [--out DIR] [--title T]

Each RUN is a swell run folder (board.csv, scene.resolved.json,
summary.json). The controller and Z~ are read from the resolved scene. For
each run, over the time under control (rows where the board is no longer
held):
- mean |Z - Z~| after the first --settle seconds under control (1 s: the
  issue's measure; the paper's Table 1 takes the whole window);
- steady offset: the mean of Z - Z~ over the last second;
- oscillation: half the largest peak to peak of Z about its own 1 s running
  mean after the first --settle seconds (a ringing board shows here, a slow
  drift does not), and the same over the first and the second half of that
  time, marked growing where the second is 1.5 times the first and over 5 mm;
- how the run ended (finished, or the guard's reason).
Writes DIR/controllers.csv, DIR/controllers_z.png (Z(t), one panel per Z~,
one line per controller) and DIR/controllers_theta.png (theta^ and theta),
and prints the table as Markdown. Uses Debian's python3-numpy and
python3-matplotlib.
"""
import argparse
import csv
import json
import sys
from pathlib import Path

import numpy as np


def controller_name(controller):
    """The controller's type, with what sets it apart from the type's defaults."""
    name = controller["type"]
    if name == "ode_inclination":
        return f"ode_inclination (theta~ = {controller['target_theta']:g})"
    if name == "integral_inclination":
        extra = f", gains {controller['gains']}" if "gains" in controller else ""
        return (f"integral_inclination (k_i = {controller['integral_gain']:g}, theta~ from "
                f"{controller['target_theta']:g}{extra})")
    if name == "lag_compensated_inclination":
        poles = ", ".join(f"{p:g}" for p in controller["poles"])
        return (f"lag_compensated_inclination (poles {poles}, theta~ from "
                f"{controller['target_theta']:g})")
    return name


def measure(run, settle):
    scene = json.loads((run / "scene.resolved.json").read_text())
    body = scene["bodies"][0]
    controller = body["controller"]
    with open(run / "board.csv") as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(run / "board.csv", delimiter=",", skiprows=1, ndmin=2)
    col = {n: data[:, i] for i, n in enumerate(header)}
    free = col["held"] == 0
    # The row of the release step still holds the controller's values from
    # before it ran (zeros): the series starts at the next.
    first = np.argmax(free)
    if free.any():
        free[first] = False
    if not free.any():
        sys.exit(f"controllers.py: {run}: the board is held in every row of board.csv")
    t, z = col["time"][free], col["Z"][free]
    target = controller["target_z"]
    released = t[0]
    late = t >= released + settle
    last = t >= t[-1] - 1.0
    summary = json.loads((run / "summary.json").read_text()) if (run / "summary.json").exists() else {}
    oscillation = float("nan")
    halves = (float("nan"), float("nan"))
    if late.sum() > 2:
        dt = np.median(np.diff(t))
        n = max(1, int(round(1.0 / dt)))
        if late.sum() > n:
            mean = np.convolve(z[late], np.ones(n) / n, mode="valid")
            wiggle = z[late][n // 2: n // 2 + len(mean)] - mean
            oscillation = 0.5 * float(np.ptp(wiggle))
            half = len(wiggle) // 2
            if half > 0:
                halves = (0.5 * float(np.ptp(wiggle[:half])), 0.5 * float(np.ptp(wiggle[half:])))
    status = summary.get("status", "no summary.json")
    return {
        "run": str(run),
        "controller": controller_name(controller),
        "target_z": target,
        "mean_abs_error": float(np.mean(np.abs(z[late] - target))) if late.any() else float("nan"),
        "steady_offset": float(np.mean(z[last] - target)),
        "oscillation": oscillation,
        "oscillation_halves": halves,
        "under_control": float(t[-1] - released),
        "status": status,
        "error": summary.get("error", ""),
        "t": t,
        "z": z,
        "theta_hat": col.get("theta_hat", np.full_like(t, np.nan))[free],
        "theta": col.get("theta", np.full_like(t, np.nan))[free],
        "x": col["x"][free] if "x" in col else None,
    }


def fmt(v, spec=".3f"):
    return "n/a" if v != v else format(v, spec)


def growth(halves):
    """The oscillation in the first and second half of the judged time; marked
    growing where the second is half as large again and above 5 mm (the noise
    of Z on the water is a few mm)."""
    first, second = halves
    if first != first or second != second:
        return "n/a"
    grows = second > 1.5 * first and second > 0.005
    return f"{first:.3f} / {second:.3f}{' (growing)' if grows else ''}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--settle", type=float, default=1.0)
    parser.add_argument("--out", type=Path)
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    rows = [measure(run, args.settle) for run in args.runs]
    controllers = list(dict.fromkeys(r["controller"] for r in rows))
    targets = sorted({r["target_z"] for r in rows})
    print(f"| controller | Z~ | mean abs(Z - Z~) after {args.settle:g} s | steady offset (last 1 s) "
          "| largest oscillation | oscillation, first / second half | lateral drift | under control "
          "| ended |")
    print("|---|---|---|---|---|---|---|---|---|")
    for c in controllers:
        for target in targets:
            for r in (r for r in rows if r["controller"] == c and r["target_z"] == target):
                drift = abs(r["x"][-1] - r["x"][0]) if r["x"] is not None else float("nan")
                ended = "finished" if r["status"] == "finished" else f"{r['status']}: {r['error'][:80]}"
                print(f"| {c} | {target:g} | {fmt(r['mean_abs_error'])} | {fmt(r['steady_offset'], '+.3f')} "
                      f"| {fmt(r['oscillation'])} | {growth(r['oscillation_halves'])} | {fmt(drift)} m "
                      f"| {r['under_control']:.2f} s | {ended} |")
    if not args.out:
        return
    args.out.mkdir(parents=True, exist_ok=True)
    with open(args.out / "controllers.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run", "controller", "target_z", "mean_abs_error", "steady_offset", "oscillation",
                    "under_control", "status"])
        for r in rows:
            w.writerow([r["run"], r["controller"], r["target_z"], r["mean_abs_error"], r["steady_offset"],
                        r["oscillation"], r["under_control"], r["status"]])
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    for what, ylabel, name in (("z", "Z [m]", "controllers_z.png"),
                               ("theta", "theta^ (solid), theta (dotted) [rad]", "controllers_theta.png")):
        fig, axes = plt.subplots(1, len(targets), figsize=(3.6 * len(targets), 3.4), squeeze=False,
                                 sharey=True)
        for ax, target in zip(axes[0], targets):
            for k, c in enumerate(controllers):
                for r in (r for r in rows if r["controller"] == c and r["target_z"] == target):
                    if what == "z":
                        ax.plot(r["t"], r["z"], color=f"C{k}", lw=1, label=c)
                    else:
                        ax.plot(r["t"], r["theta_hat"], color=f"C{k}", lw=1, label=c)
                        ax.plot(r["t"], r["theta"], color=f"C{k}", lw=0.8, ls=":")
            if what == "z":
                ax.axhline(target, color="k", lw=0.6, ls="--")
            ax.set_title(f"Z~ = {target:g}")
            ax.set_xlabel("t [s]")
        axes[0][0].set_ylabel(ylabel)
        axes[0][-1].legend(fontsize=6)
        if args.title:
            fig.suptitle(args.title)
        fig.tight_layout()
        fig.savefig(args.out / name, dpi=120)
        plt.close(fig)
    print(f"wrote {args.out}/controllers.csv, controllers_z.png, controllers_theta.png")


if __name__ == "__main__":
    main()
