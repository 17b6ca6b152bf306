#!/usr/bin/env python3
"""SPHERIC benchmark Test 2 (Kleefsman et al. 2005): the 3D dam break onto a box.

    tools/spheric_test2.py scene --dx DX [--set KEY=VALUE ...] > SCENE.json
    tools/spheric_test2.py compare RUN [RUN ...] [--out DIR] [--labels A,B,...]
    tools/spheric_test2.py chart DIR/table.csv --out PNG   # speed against accuracy
    tools/spheric_test2.py join RUN_A RUN_B --out RUN   # a run continued with --from, as one
    tools/spheric_test2.py check          # the committed scenes are what `scene` writes

`scene` writes the case at spacing DX (scenes/spheric_test2/ holds the ones
run, written by it): the tank 3.22 x 1 x 1 m (x from the wall behind the box,
y across, z up), the water column 1.228 x 1 x 0.55 m against the far wall,
the box 0.161 x 0.403 x 0.161 m, the gauges H1-H4 and the sensors P1-P8 as
the benchmark's description places them (SPHERIC Test 2 release 1.1,
figures 6 and 7). The lattice fills whole spacings from each box's min, so
the box is placed from its front face (x = 0.8245, where P1-P4 sit, exact at
every spacing) and the water from the gate (x = 1.992, exact); what a
spacing cannot hold is said by `swell validate` (notes) and in the scene's
README.

`compare` reads each run's probes.csv and the measured series
(scenes/spheric_test2/data/), and writes, for each run: the mean absolute
error of H1-H4 over [0, 6] s, the peaks of P1 and P3 (5 ms means) and their
arrival times (the first time the pressure passes 1 kPa), the mean P1 over
[1, 2] s (the water standing against the box) and over [0.4, 0.6] s (the
impact), against the measured ones; a
Markdown table (DIR/table.md), a CSV (DIR/table.csv) and plots of every gauge
and sensor (DIR/heights.png, DIR/pressures.png), runs overlaid. The table
also gives when the front passes H3, H2 and H1 (their height first over 2 cm).
"""
import argparse
import csv
import json
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASE = os.path.join(ROOT, "scenes", "spheric_test2")
DATA = os.path.join(CASE, "data", "kleefsman_2005_test2.csv")

# The benchmark's geometry [m].
TANK = (3.22, 1.0, 1.0)
GATE, WATER_LENGTH, WATER_HEIGHT = 1.992, 1.228, 0.55
BOX_FRONT, BOX_LENGTH, BOX_WIDTH, BOX_HEIGHT = 0.8245, 0.161, 0.403, 0.161
GAUGES = {"H1": 0.496, "H2": 0.992, "H3": 1.488, "H4": 2.638}  # x, on the tank's centre line
SENSOR_Y_FROM_SIDE = 0.176  # P1-P8 lie 0.176 m from one side of the box (figure 7)
SENSOR_OFFSETS = (0.021, 0.061, 0.101, 0.141)  # up the front face; back from the front edge on top

SCENES = {0.04: "spheric_test2_dx0_04.json", 0.027: "spheric_test2_dx0_027.json",
          0.02: "spheric_test2_dx0_02.json"}


def cells(extent, dx):
    return max(1, int(round(extent / dx)))


def scene(dx):
    """The case at spacing dx, as a scene (a dict)."""
    r = lambda v: round(v, 6)
    n_box = (cells(BOX_LENGTH, dx), cells(BOX_WIDTH, dx), cells(BOX_HEIGHT, dx))
    box_min = (r(BOX_FRONT - n_box[0] * dx), r(0.5 - 0.5 * n_box[1] * dx), 0.0)
    box_max = (BOX_FRONT, r(0.5 + 0.5 * n_box[1] * dx), r(n_box[2] * dx))
    water_top = r(cells(WATER_HEIGHT, dx) * dx)
    sensor_y = r(box_min[1] + SENSOR_Y_FROM_SIDE)
    top = box_max[2]
    sensors = [{"point": [BOX_FRONT, sensor_y, z], "normal": [1, 0, 0]} for z in SENSOR_OFFSETS]
    sensors += [{"point": [r(BOX_FRONT - d), sensor_y, top], "normal": [0, 0, 1]}
                for d in SENSOR_OFFSETS]
    return {
        "name": "spheric_test2_dx%s" % ("%g" % dx).replace("0.", "0_"),
        "description": (
            "SPHERIC benchmark Test 2 (Kleefsman et al. 2005): a water column 1.228 x 1 x 0.55 m "
            "released in a tank 3.22 x 1 x 1 m onto a box 0.161 x 0.403 x 0.161 m; gauges H1-H4, "
            "pressure sensors P1-P4 on the box's front face and P5-P8 on its top. Spacing %g m; "
            "Wendland C2 with h = sqrt(3) dx, Tait with c = 45 m/s, Fourtakas density diffusion, "
            "inviscid, extrapolated wall pressure, the CFL step. Written by "
            "tools/spheric_test2.py scene --dx %g; scenes/spheric_test2/README.md." % (dx, dx)),
        "dimension": 3,
        "domain": {"min": [-0.2, -0.2, -0.2], "max": [3.42, 1.2, 1.2]},
        "gravity": [0, 0, -9.81],
        "fluid": {
            "rest_density": 1000,
            "spacing": dx,
            "smoothing_ratio": math.sqrt(3),
            "kernel": {"type": "wendland_c2"},
            "eos": {"type": "tait", "c": 45, "gamma": 7},
            "artificial_viscosity": 0,
            "density_diffusion": "fourtakas",
            "wall_density": "extrapolated",
            "blocks": [{"min": [GATE, 0, 0], "max": [TANK[0], TANK[1], water_top]}],
            "hydrostatic_surface": [0, 0, water_top],
        },
        "tanks": [{"min": [0, 0, 0], "max": list(TANK), "open_top": False}],
        "walls": [{"min": list(box_min), "max": list(box_max)}],
        "time": {"step": 0.001, "step_rule": "cfl", "end": 6.0},
        "output": {"every": 0.05},
        "probes": {
            "every": 0.001,
            "pressure": sensors,
            "height": [{"foot": [x, 0.5, 0], "up": "z", "length": 1.0} for x in GAUGES.values()],
        },
    }


def read_csv(path):
    with open(path) as f:
        rows = [line for line in f if not line.startswith("#")]
    reader = csv.DictReader(rows)
    columns = {name: [] for name in reader.fieldnames}
    for row in reader:
        for name in reader.fieldnames:
            columns[name].append(float(row[name]))
    return columns


def measured():
    d = read_csv(DATA)
    return d["t"], {k: d[k] for k in d if k != "t"}


def simulated(run):
    p = read_csv(os.path.join(run, "probes.csv"))
    series = {"P%d" % (k + 1): p["pressure_%d" % k] for k in range(8)}
    series.update({"H%d" % (k + 1): p["height_%d" % k] for k in range(4)})
    return p["time"], series


def interpolate(t, v, at):
    """v(t) linearly at each time of `at` (t increasing)."""
    out, j = [], 0
    for x in at:
        while j + 1 < len(t) and t[j + 1] < x:
            j += 1
        if j + 1 >= len(t):
            out.append(v[-1])
        elif x <= t[j]:
            out.append(v[j])
        else:
            w = (x - t[j]) / (t[j + 1] - t[j])
            out.append(v[j] + w * (v[j + 1] - v[j]))
    return out


def mean_abs_error(t_ref, ref, t, v, t0, t1):
    at = [x for x in t_ref if t0 <= x <= t1]
    r = [y for x, y in zip(t_ref, ref) if t0 <= x <= t1]
    s = interpolate(t, v, at)
    return sum(abs(a - b) for a, b in zip(s, r)) / len(r)


def peak(t, v, window=0.005, until=1.0):
    """The largest mean over `window` s before t = until, and its time (the window's centre)."""
    best, when, j, total = -math.inf, 0.0, 0, 0.0
    for i in range(len(t)):
        total += v[i]
        while t[i] - t[j] > window:
            total -= v[j]
            j += 1
        if t[i] > until:
            break
        if t[i] - t[0] >= window and total / (i - j + 1) > best:
            best, when = total / (i - j + 1), 0.5 * (t[i] + t[j])
    return best, when


def arrival(t, v, level=1000.0):
    for x, y in zip(t, v):
        if y > level:
            return x
    return math.nan


def mean_over(t, v, t0, t1):
    s = [y for x, y in zip(t, v) if t0 <= x <= t1]
    return sum(s) / len(s) if s else math.nan


def figures(t, s):
    """The table's figures of one series set (a run's or the experiment's)."""
    f = {}
    for name in ("P1", "P3"):
        f[name + "_peak"], f[name + "_peak_time"] = peak(t, s[name])
        f[name + "_arrival"] = arrival(t, s[name])
    f["P1_mean_1_2"] = mean_over(t, s["P1"], 1.0, 2.0)
    # The impact's mean (its impulse over 0.2 s): what a peak of a few points'
    # arrivals scatters around (docs/results/validation.md).
    f["P1_mean_impact"] = mean_over(t, s["P1"], 0.4, 0.6)
    for name in ("H3", "H2", "H1"):  # where the front passes, nearest the gate first
        f[name + "_arrival"] = arrival(t, s[name], 0.02)
    return f


def compare(runs, out, labels):
    t_ref, ref = measured()
    table = [("experiment", "", figures(t_ref, ref), {})]
    for run, label in zip(runs, labels):
        t, s = simulated(run)
        errors = {h: mean_abs_error(t_ref, ref[h], t, s[h], 0.0, min(6.0, t[-1]))
                  for h in ("H1", "H2", "H3", "H4")}
        summary = json.load(open(os.path.join(run, "summary.json")))
        table.append((label, run, figures(t, s), {**errors, "summary": summary}))
    os.makedirs(out, exist_ok=True)
    heads = ["run", "points", "H1-H4 mean abs error [m]", "H1", "H2", "H3", "H4",
             "P1 peak [kPa]", "P1 arrival [s]", "P3 peak [kPa]", "P3 arrival [s]",
             "mean P1 over [1, 2] s [kPa]", "mean P1 over [0.4, 0.6] s [kPa]", "H3 arrival [s]", "H2 arrival [s]", "H1 arrival [s]",
             "wall time [s]", "particle-steps/s"]
    lines = ["| " + " | ".join(heads) + " |", "|" + "---|" * len(heads)]
    rows = []
    for label, run, f, e in table:
        s = e.get("summary", {})
        h = [e.get(k) for k in ("H1", "H2", "H3", "H4")]
        mean_h = sum(h) / 4 if e else None
        row = [label, s.get("points", ""), mean_h] + h + [
            f["P1_peak"] / 1000, f["P1_arrival"], f["P3_peak"] / 1000, f["P3_arrival"],
            f["P1_mean_1_2"] / 1000, f["P1_mean_impact"] / 1000, f["H3_arrival"], f["H2_arrival"], f["H1_arrival"],
            s.get("wall_seconds", ""), s.get("particle_steps_per_second", "")]
        rows.append(row)
        fmt = lambda v: ("%.3g" % v) if isinstance(v, float) else ("" if v is None else str(v))
        lines.append("| " + " | ".join(fmt(v) for v in row) + " |")
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(out, "table.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(heads)
        w.writerows(rows)
    print("\n".join(lines))
    plot(t_ref, ref, [(label, *simulated(run)) for label, run in zip(labels, runs)], out)


def plot(t_ref, ref, runs, out):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("no matplotlib (tools/bootstrap.sh --plots): no plots", file=sys.stderr)
        return
    for names, file, unit, scale in ((("H1", "H2", "H3", "H4"), "heights.png", "m", 1),
                                     (tuple("P%d" % k for k in range(1, 9)), "pressures.png",
                                      "kPa", 1e-3)):
        rows = (len(names) + 1) // 2
        fig, axes = plt.subplots(rows, 2, figsize=(11, 2.4 * rows), sharex=True)
        for ax, name in zip(axes.flat, names):
            ax.plot(t_ref, [v * scale for v in ref[name]], color="black", lw=0.8, label="experiment")
            for label, t, s in runs:
                ax.plot(t, [v * scale for v in s[name]], lw=0.8, label=label)
            ax.set_title(name, fontsize=9)
            ax.set_ylabel(unit)
            ax.set_xlim(0, 6)
        axes.flat[0].legend(fontsize=7)
        for ax in axes[-1]:
            ax.set_xlabel("t [s]")
        fig.tight_layout()
        fig.savefig(os.path.join(out, file), dpi=120)
        plt.close(fig)
        print("wrote", os.path.join(out, file))


def chart(table, out):
    """Speed against accuracy: each run of a compare table, its wall time against its
    mean height error and its P1 peak's ratio to the measured one."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    with open(table) as f:
        rows = list(csv.DictReader(f))
    experiment = next(r for r in rows if r["run"] == "experiment")
    runs = [r for r in rows if r["run"] != "experiment" and r["wall time [s]"]]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for r in runs:
        t = float(r["wall time [s]"])
        style = "s" if r["run"].lower().startswith("dualsphysics") else "o"
        a.plot(t, float(r["H1-H4 mean abs error [m]"]), style, label=r["run"])
        b.plot(t, float(r["P1 peak [kPa]"]) / float(experiment["P1 peak [kPa]"]), style,
               label=r["run"])
    for ax in (a, b):
        ax.set_xscale("log")
        ax.set_xlabel("wall time to t = 6 s [s] (2 cores)")
        ax.grid(alpha=0.3)
    a.axhline(0.025, color="grey", ls="--", lw=0.8)
    a.set_ylabel("H1-H4 mean abs error over [0, 6] s [m]")
    b.axhline(1.3, color="grey", ls="--", lw=0.8)
    b.axhline(1.0, color="black", lw=0.5)
    b.set_ylabel("P1 peak (5 ms mean) / measured")
    a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote", out)


def join(first, second, out):
    """One run folder from a run and its continuation (`swell run --from
    FIRST/final.checkpoint`): probes.csv with the second's rows after the
    first's last time, summary.json with the steps and wall seconds summed."""
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(first, "probes.csv")) as f:
        rows = list(csv.reader(f))
    last = float(rows[-1][0])
    with open(os.path.join(second, "probes.csv")) as f:
        more = list(csv.reader(f))
    if more[0] != rows[0]:
        raise SystemExit("join: the two runs' probes.csv have different columns")
    rows += [r for r in more[1:] if float(r[0]) > last]
    with open(os.path.join(out, "probes.csv"), "w", newline="") as f:
        csv.writer(f).writerows(rows)
    a, b = (json.load(open(os.path.join(r, "summary.json"))) for r in (first, second))
    summary = dict(b)
    summary["steps"] = a["steps"] + b["steps"]
    summary["wall_seconds"] = a["wall_seconds"] + b["wall_seconds"]
    summary["particle_steps_per_second"] = (
        a["points"] * a["steps"] + b["points"] * b["steps"]) / summary["wall_seconds"]
    summary["joined_from"] = [first, second]
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    print("wrote", out, "to t =", rows[-1][0])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    s = sub.add_parser("scene")
    s.add_argument("--dx", type=float, required=True)
    c = sub.add_parser("compare")
    c.add_argument("runs", nargs="+")
    c.add_argument("--out", default="runs/spheric_test2_compare")
    c.add_argument("--labels")
    sub.add_parser("check")
    j = sub.add_parser("join")
    j.add_argument("first")
    j.add_argument("second")
    j.add_argument("--out", required=True)
    h = sub.add_parser("chart")
    h.add_argument("table")
    h.add_argument("--out", required=True)
    a = parser.parse_args()
    if a.command == "scene":
        print(json.dumps(scene(a.dx), indent=2))
    elif a.command == "compare":
        labels = a.labels.split(",") if a.labels else [os.path.basename(r.rstrip("/")) for r in a.runs]
        compare(a.runs, a.out, labels)
    elif a.command == "join":
        join(a.first, a.second, a.out)
    elif a.command == "chart":
        chart(a.table, a.out)
    else:
        stale = [name for dx, name in SCENES.items()
                 if json.load(open(os.path.join(CASE, name))) != scene(dx)]
        if stale:
            sys.exit("stale (write them again with tools/spheric_test2.py scene --dx DX): " +
                     ", ".join(stale))
        print("spheric_test2 scenes: ok")


if __name__ == "__main__":
    main()
