#!/usr/bin/env python3
"""When the surfing flow's hydraulic jump reaches the inflow: the free-surface
height over the face from a run's wave gauges, and the arrival time by the
rule of scenes/surfing/README.md.

    swell run scenes/surfing/surfing.json --set /time/end=3.3 \
        --set "/probes/surface=$(/usr/bin/python3 tools/plot_jump_arrival.py --gauges)" --out runs/arrival
    /usr/bin/python3 tools/plot_jump_arrival.py runs/arrival --out docs/figures/surfing_jump_arrival.png

--gauges prints the /probes/surface list used: boxes 0.1 m long in z from
the inflow face (z = -0.8) to z = 0.8, across the whole width and depth. The
arrival is the first time after the relaxation (t > 1.5) that the first box's
height (centred on z = -0.75), averaged over 0.02 s, is more than 2h above
the inflow depth (y = -0.12). The average is needed because the box's
reading jumps by one layer of points (0.031 m) each time the inflow admits
one (every h / V = 0.008 s); 0.02 s spans two or three of them. Writes the
gauges' heights as a CSV beside the PNG. Uses Debian's python3-numpy and
python3-matplotlib.
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

INFLOW_SURFACE = -0.12
H = 0.02
WINDOW = 0.02


def gauges():
    return [{"min": [-0.5, -0.3, round(-0.8 + 0.1 * k, 2)],
             "max": [0.5, 0.3, round(-0.7 + 0.1 * k, 2)]} for k in range(16)]


def arrival(t, s):
    """Centred 0.02 s mean of the first gauge; the first time after 1.5 s it
    passes INFLOW_SURFACE + 2h, or None."""
    dt = np.median(np.diff(t))
    n = max(1, int(round(WINDOW / dt)))
    mean = np.convolve(s, np.ones(n) / n, mode="same")
    above = np.nonzero((mean > INFLOW_SURFACE + 2 * H) & (t > 1.5))[0]
    return (float(t[above[0]]) if len(above) else None), mean


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run", nargs="?", type=Path)
    parser.add_argument("--out", type=Path, default=Path("surfing_jump_arrival.png"))
    parser.add_argument("--gauges", action="store_true", help="print the gauges' JSON and exit")
    args = parser.parse_args()
    if args.gauges:
        print(json.dumps(gauges(), separators=(",", ":")))
        return
    if args.run is None:
        sys.exit("plot_jump_arrival.py: give a run folder (or --gauges)")
    data = np.genfromtxt(args.run / "probes.csv", delimiter=",", names=True)
    t = data["time"]
    names = [n for n in data.dtype.names if n.startswith("surface_")]
    centres = [-0.75 + 0.1 * int(n.split("_")[1]) for n in names]
    t_arrival, mean = arrival(t, data[names[0]])
    print(f"arrival at the inflow (z = -0.75): t = {t_arrival} s; "
          f"the window ends 0.1 s before: t = {t_arrival - 0.1 if t_arrival else None}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    a.plot(t, data[names[0]], color="0.7", lw=0.6, label="z = -0.75, as sampled")
    a.plot(t, mean, color="C0", lw=1.2, label=f"z = -0.75, {WINDOW:g} s mean")
    for k, colour in ((2, "C1"), (4, "C2"), (6, "C4")):
        a.plot(t, data[names[k]], lw=0.8, color=colour, label=f"z = {centres[k]:g}")
    a.axhline(INFLOW_SURFACE + 2 * H, color="k", ls=":", lw=0.8, label="inflow depth + 2h")
    if t_arrival:
        a.axvline(t_arrival, color="C3", lw=0.8, label=f"arrival {t_arrival:.3f} s")
        a.axvline(t_arrival - 0.1, color="C3", ls="--", lw=0.8, label=f"window end {t_arrival - 0.1:.3f} s")
    a.axvline(1.5, color="0.5", ls="--", lw=0.8)
    a.set_xlabel("t [s]")
    a.set_ylabel("free-surface height y [m]")
    a.legend(fontsize=7)
    a.set_title("Gauges on the face")
    for tt in (1.5, 2.0, 2.25, 2.5, 2.6):
        i = int(np.argmin(abs(t - tt)))
        b.plot(centres, [data[n][i] for n in names], "o-", ms=3, label=f"t = {t[i]:.2f}")
    b.set_xlabel("z [m]")
    b.set_ylabel("free-surface height y [m]")
    b.set_title("Profile: the jump travels upstream")
    b.legend(fontsize=7)
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=110)
    csv = args.out.with_suffix(".csv")
    np.savetxt(csv, np.column_stack([t] + [data[n] for n in names]), delimiter=",", fmt="%.6g",
               header="time," + ",".join(f"surface_z{c:+.2f}" for c in centres), comments="")
    print(f"wrote {args.out} and {csv}")


if __name__ == "__main__":
    main()
