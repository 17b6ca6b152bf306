#!/usr/bin/env python3
"""The dam-break surge front Z(T) of swell runs against Martin & Moyce (1952):
each run as it stands and with the data's time origin moved by the one delay
that fits best (least squares over T in [0.5, 3], searched in [0, 0.5]).

    /usr/bin/python3 tools/plot_dam_break_front.py runs/a12 runs/a25 runs/a50 --out docs/figures/dam_break_front.png

Each RUN is a swell run folder of a Martin & Moyce scene (scenes/dam_break/):
it reads RUN/probes.csv (front_x) and RUN/scene.resolved.json (the spacing,
for the label). The column width a is 0.1 m unless --width says otherwise.
Prints, per run, the worst relative error over T in [0.5, 3] as it stands, the
fitted delay (in T and in the experiment's milliseconds, a = 2.25 in), and
the worst error after the shift: the numbers behind the validation tests
(tests/validation/validation_test.cpp, DamBreak.*). Uses only Debian's
python3-numpy and python3-matplotlib.
"""
import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
EXPERIMENT_WIDTH = 0.05715  # m: Martin & Moyce's a = 2.25 in


def read_data():
    rows = []
    with open(ROOT / "tests" / "data" / "martin_moyce_1952_surge_front.csv") as f:
        for line in f:
            if line[0].isdigit():
                rows.append([float(x) for x in line.split(",")])
    return np.array(rows)


def read_front(run, width):
    with open(run / "probes.csv") as f:
        header = f.readline().strip().split(",")
    table = np.loadtxt(run / "probes.csv", delimiter=",", skiprows=1, ndmin=2)
    time = table[:, header.index("time")]
    front = table[:, header.index("front_x")]
    return time * np.sqrt(2 * 9.81 / width), front / width


def errors(T, Z, data, shift):
    window = (data[:, 0] >= 0.5) & (data[:, 0] <= 3.0)
    t, z = data[window, 0], data[window, 1]
    return (np.interp(t - shift, T, Z) - z) / z, np.interp(t - shift, T, Z) - z


def best_shift(T, Z, data):
    shifts = np.arange(0, 0.5005, 0.001)
    squares = [np.sum(errors(T, Z, data, s)[1] ** 2) for s in shifts]
    return shifts[int(np.argmin(squares))]


def label_of(run):
    try:
        scene = json.loads((run / "scene.resolved.json").read_text())
        label = f"{scene['dimension']}D, dx = {scene['fluid']['spacing'] * 1000:g} mm"
        diffusion = scene["fluid"].get("density_diffusion", "none")
        if diffusion != "none":  # the run's optional physics, so that runs side by side differ
            label += f", {diffusion} {scene['fluid']['density_diffusion_delta']:g}"
        if scene["fluid"].get("artificial_viscosity", 0) > 0:
            label += f", alpha {scene['fluid']['artificial_viscosity']:g}"
        return label
    except (OSError, KeyError, ValueError):
        return run.name


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--width", type=float, default=0.1, help="column width a of the runs (m)")
    parser.add_argument("--out", type=Path, default=Path("dam_break_front.png"))
    args = parser.parse_args()

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    data = read_data()
    figure, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for axis in (left, right):
        axis.plot(data[:, 0], data[:, 1], "ko", label="Martin & Moyce (1952)")
    print(f"{'run':32s} {'worst error':>12s} {'delay T':>8s} {'(ms)':>6s} {'worst shifted':>14s}")
    for run in args.runs:
        if not (run / "probes.csv").exists():
            sys.exit(f"{run}: no probes.csv (is it a finished dam-break run?)")
        T, Z = read_front(run, args.width)
        shift = best_shift(T, Z, data)
        raw = np.max(np.abs(errors(T, Z, data, 0)[0]))
        shifted = np.max(np.abs(errors(T, Z, data, shift)[0]))
        milliseconds = 1000 * shift / np.sqrt(2 * 9.81 / EXPERIMENT_WIDTH)
        label = label_of(run)
        print(f"{label:32s} {100 * raw:11.1f}% {shift:8.3f} {milliseconds:6.1f} {100 * shifted:13.1f}%")
        left.plot(T, Z, label=f"{label}: worst {100 * raw:.0f}%")
        right.plot(T + shift, Z, label=f"{label}: +{shift:.2f}, worst {100 * shifted:.0f}%")
    for axis, title in ((left, "as run (release at T = 0)"), (right, "data's origin moved by the fitted delay")):
        axis.axvspan(0.5, 3.0, color="0.93", zorder=0)
        axis.set_xlim(0, 3.5)
        axis.set_xlabel("T = t sqrt(2g/a)")
        axis.set_title(title, fontsize=10)
        axis.legend(fontsize=8, loc="upper left")
        axis.grid(alpha=0.3)
    left.set_ylabel("Z = x / a")
    figure.tight_layout()
    os.makedirs(args.out.parent, exist_ok=True)
    figure.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
