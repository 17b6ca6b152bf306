#!/usr/bin/env python3
"""A 2D wave flume with a piston wavemaker and a numerical beach, against
linear wave theory.

    tools/wave_tank.py scene --dx DX > SCENE.json
    tools/wave_tank.py compare RUN [RUN ...] [--out DIR] [--labels A,B,...] [--window T0,T1]
    tools/wave_tank.py check      # the committed scenes are what `scene` writes

The flume: water d = 0.5 m deep over x in [0, 8] m, a piston paddle on the
x = 0 face (plugin piston_wavemaker) making regular waves of height
H = 0.06 m and period T = 1.2 s (kd = 1.53, L = 2.05 m: intermediate depth,
steepness H/L = 0.029; the stroke H / 1.417 = 0.042 m), a damping zone over x in [5, 8] (damping_zone), a wall
at x = 8. Gauges (probes "height") every 0.5 m from x = 1 to 4.

`compare` reads each run's probes.csv over the window [7, 12] s, when the
waves have reached every gauge and before anything returns from the beach,
and gives at each gauge the wave height (the mean of crest minus the next
trough), the period (the mean up-crossing period), and from the gauges
together the phase speed (a straight line through the up-crossing times
against x), against linear theory: H, T, and c = L / T from the dispersion
relation omega^2 = g k tanh(k d); and the height's fall from the first gauge
to the last (x = 1 to 4 m), 1 - H(4) / H(1) of a straight line fitted to
the heights against x. Writes DIR/table.md, DIR/table.csv and
DIR/gauges.png.
"""
import argparse
import csv
import json
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASE = os.path.join(ROOT, "scenes", "wave_tank")
DEPTH, HEIGHT, PERIOD, LENGTH, BEACH = 0.5, 0.06, 1.2, 8.0, 5.0
GAUGES = [1.0 + 0.5 * k for k in range(7)]
WINDOW = (7.0, 12.0)
SCENES = {0.02: "wave_tank_dx0_02.json", 0.01: "wave_tank_dx0_01.json"}
G = 9.81


def theory():
    omega = 2 * math.pi / PERIOD
    k = omega * omega / G
    for _ in range(100):
        t = math.tanh(k * DEPTH)
        k -= (G * k * t - omega * omega) / (G * (t + k * DEPTH * (1 - t * t)))
    return {"k": k, "L": 2 * math.pi / k, "c": omega / k, "kd": k * DEPTH,
            "H_over_S": 2 * (math.cosh(2 * k * DEPTH) - 1) / (math.sinh(2 * k * DEPTH) + 2 * k * DEPTH)}


def scene(dx):
    layers = math.ceil(2 * math.sqrt(3) - 1e-9)  # the kernel's support, h = sqrt(3) dx
    wall = layers * dx
    return {
        "name": "wave_tank_dx%s" % ("%g" % dx).replace("0.", "0_"),
        "description": (
            "A 2D wave flume, water 0.5 m deep and 8 m long, regular waves of height 0.06 m and "
            "period 1.2 s from a piston paddle at x = 0 (linear wavemaker theory), a damping zone "
            "over x in [5, 8]; gauges every 0.5 m from x = 1 to 4. Spacing %g m. Written by "
            "tools/wave_tank.py scene --dx %g; scenes/wave_tank/README.md." % (dx, dx)),
        "dimension": 2,
        "domain": {"min": [0, -wall], "max": [LENGTH + wall, 1.0]},
        "gravity": [0, -G],
        "fluid": {
            "rest_density": 1000,
            "spacing": dx,
            "smoothing_ratio": math.sqrt(3),
            "kernel": {"type": "wendland_c2"},
            "eos": {"type": "tait", "c": 25, "gamma": 7},
            "artificial_viscosity": 0,
            "density_diffusion": "fourtakas",
            "wall_density": "extrapolated",
            "blocks": [{"min": [0, 0], "max": [LENGTH, DEPTH]}],
            "hydrostatic_surface": [0, DEPTH],
        },
        "walls": [
            {"min": [-0.2, -wall], "max": [LENGTH + wall, 0]},      # the floor, under the paddle too
            {"min": [LENGTH, 0], "max": [LENGTH + wall, 1.0]},      # the far wall
        ],
        "boundaries": [
            {"type": "piston_wavemaker", "face": "x-", "min": [0, 0], "max": [0, 1.0],
             "wave_height": HEIGHT, "period": PERIOD, "depth": DEPTH, "ramp": 2},
            {"type": "damping_zone", "min": [BEACH, -wall], "max": [LENGTH, 1.0],
             "direction": "x+", "strength": 2 * math.pi / PERIOD * 2},
        ],
        "time": {"step": 0.001, "step_rule": "cfl", "end": WINDOW[1]},
        "output": {"every": 0.1},
        "probes": {"every": 0.005,
                   "height": [{"foot": [x, 0], "up": "y", "length": 1.0} for x in GAUGES]},
    }


def read_probes(run):
    with open(os.path.join(run, "probes.csv")) as f:
        rows = list(csv.DictReader(f))
    t = [float(r["time"]) for r in rows]
    eta = [[float(r["height_%d" % k]) - DEPTH for r in rows] for k in range(len(GAUGES))]
    return t, eta


def upcrossings(t, v):
    mean = sum(v) / len(v)
    out = []
    for i in range(1, len(v)):
        if v[i - 1] < mean <= v[i]:
            out.append(t[i - 1] + (t[i] - t[i - 1]) * (mean - v[i - 1]) / (v[i] - v[i - 1]))
    return out, mean


def waves(t, v):
    """Heights (crest minus the next trough between up-crossings) and periods in the window."""
    sel = [(x, y) for x, y in zip(t, v) if WINDOW[0] <= x <= WINDOW[1]]
    ts, vs = [x for x, _ in sel], [y for _, y in sel]
    ups, _ = upcrossings(ts, vs)
    heights = []
    for a, b in zip(ups, ups[1:]):
        segment = [y for x, y in zip(ts, vs) if a <= x < b]
        if segment:
            heights.append(max(segment) - min(segment))
    periods = [b - a for a, b in zip(ups, ups[1:])]
    return heights, periods, ups


def fit_line(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    return sxy / sxx, my - sxy / sxx * mx


def analyse(run):
    t, eta = read_probes(run)
    rows, first_up = [], []
    for x, v in zip(GAUGES, eta):
        heights, periods, ups = waves(t, v)
        rows.append({"x": x, "H": sum(heights) / len(heights) if heights else math.nan,
                     "T": sum(periods) / len(periods) if periods else math.nan})
        first_up.append(ups)
    # The phase speed: the up-crossing times of one wave crest followed from gauge to gauge.
    # Take each gauge's up-crossing nearest to (x / c_theory + offset) of the first gauge's.
    c_t = theory()["c"]
    speeds = []
    for t0 in first_up[0][:-1]:
        times = [t0]
        for k in range(1, len(GAUGES)):
            guess = t0 + (GAUGES[k] - GAUGES[0]) / c_t
            near = min(first_up[k], key=lambda u: abs(u - guess)) if first_up[k] else math.nan
            # the same crest only: one that left the window is not replaced by the one before
            times.append(near if abs(near - guess) < 0.5 * PERIOD else math.nan)
        if all(not math.isnan(x) and WINDOW[0] <= x <= WINDOW[1] for x in times):
            slope, _ = fit_line(GAUGES, times)
            speeds.append(1 / slope)
    c = sum(speeds) / len(speeds) if speeds else math.nan
    return rows, c


def fall(rows):
    """1 - H(last) / H(first) of the straight line through the heights against x."""
    slope, intercept = fit_line([r["x"] for r in rows], [r["H"] for r in rows])
    return 1 - (intercept + slope * GAUGES[-1]) / (intercept + slope * GAUGES[0])


def compare(runs, out, labels):
    th = theory()
    os.makedirs(out, exist_ok=True)
    lines = ["theory: H = %.3f m, T = %.3f s, L = %.3f m, c = %.3f m/s, kd = %.3f; window [%g, %g] s" %
             (HEIGHT, PERIOD, th["L"], th["c"], th["kd"], WINDOW[0], WINDOW[1]), ""]
    heads = ["run"] + ["H at x = %g" % x for x in GAUGES] + ["mean H / theory", "mean T / theory",
                                                             "c / theory", "fall over 3 m (fit)",
                                                             "points", "wall time [s]"]
    lines += ["| " + " | ".join(heads) + " |", "|" + "---|" * len(heads)]
    table = []
    for run, label in zip(runs, labels):
        rows, c = analyse(run)
        summary = json.load(open(os.path.join(run, "summary.json")))
        mean_h = sum(r["H"] for r in rows) / len(rows)
        mean_t = sum(r["T"] for r in rows) / len(rows)
        row = [label] + [r["H"] for r in rows] + [mean_h / HEIGHT, mean_t / PERIOD, c / th["c"],
                                                  fall(rows), summary.get("points", ""),
                                                  summary.get("wall_seconds", "")]
        table.append(row)
        fmt = lambda v: ("%.4g" % v) if isinstance(v, float) else str(v)
        lines.append("| " + " | ".join(fmt(v) for v in row) + " |")
    open(os.path.join(out, "table.md"), "w").write("\n".join(lines) + "\n")
    with open(os.path.join(out, "table.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(heads)
        w.writerows(table)
    print("\n".join(lines))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, axes = plt.subplots(len(GAUGES), 1, figsize=(9, 1.3 * len(GAUGES)), sharex=True)
    omega, k = 2 * math.pi / PERIOD, th["k"]
    for ax, x, idx in zip(axes, GAUGES, range(len(GAUGES))):
        for run, label in zip(runs, labels):
            t, eta = read_probes(run)
            ax.plot(t, eta[idx], lw=0.8, label=label)
        ax.axhline(HEIGHT / 2, color="grey", lw=0.5, ls="--")
        ax.axhline(-HEIGHT / 2, color="grey", lw=0.5, ls="--")
        ax.set_ylabel("x = %g" % x, fontsize=8)
        ax.axvspan(*WINDOW, color="0.95")
    axes[0].legend(fontsize=7)
    axes[-1].set_xlabel("t [s]; eta [m]; dashed: +-H/2 of linear theory; shaded: the window")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "gauges.png"), dpi=110)
    print("wrote", os.path.join(out, "gauges.png"))


def set_window(text):
    global WINDOW
    WINDOW = tuple(float(v) for v in text.split(","))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    s = sub.add_parser("scene")
    s.add_argument("--dx", type=float, required=True)
    c = sub.add_parser("compare")
    c.add_argument("runs", nargs="+")
    c.add_argument("--out", default="runs/wave_tank_compare")
    c.add_argument("--labels")
    c.add_argument("--window", help="T0,T1: the time window [s], default 7,12")
    sub.add_parser("check")
    a = parser.parse_args()
    if a.command == "scene":
        print(json.dumps(scene(a.dx), indent=2))
    elif a.command == "compare":
        if a.window:
            set_window(a.window)
        labels = a.labels.split(",") if a.labels else [os.path.basename(r.rstrip("/")) for r in a.runs]
        compare(a.runs, a.out, labels)
    else:
        stale = [n for dx, n in SCENES.items() if json.load(open(os.path.join(CASE, n))) != scene(dx)]
        if stale:
            sys.exit("stale (write them again with tools/wave_tank.py scene --dx DX): " + ", ".join(stale))
        print("wave_tank scenes: ok")


if __name__ == "__main__":
    main()
