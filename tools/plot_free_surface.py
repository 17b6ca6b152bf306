#!/usr/bin/env python3
"""The free surface of a channel flow over time: for each frame of a run, the
height of the water (the 99th percentile of the fluid points' "up"
coordinate) and its mean stream-wise velocity in bins along the stream, one
line per frame coloured by time. Shows whether the surfing scene's flow is
steady or, as it is, a hydraulic jump travelling upstream.

    /usr/bin/python3 tools/plot_free_surface.py runs/surfing --out docs/figures/surfing_free_surface.png

RUN is a swell run folder with .vtu frames (RUN/frames/). --along and --up
name the axes (default z and y: the surfing scene's frame); --every takes one
frame in N. Prints the table behind the figure. Uses only Debian's
python3-numpy and python3-matplotlib.
"""
import argparse
import glob
import os
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from swell_vtu import read_vtu  # noqa: E402

AXES = {"x": 0, "y": 1, "z": 2}
FLUID = 0  # the store's kind code for fluid points


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run", type=Path)
    parser.add_argument("--along", default="z", choices=AXES)
    parser.add_argument("--up", default="y", choices=AXES)
    parser.add_argument("--bin", type=float, default=0.05, help="bin length along the stream (m)")
    parser.add_argument("--every", type=int, default=1)
    parser.add_argument("--out", type=Path, default=Path("free_surface.png"))
    args = parser.parse_args()

    files = sorted(glob.glob(str(args.run / "frames" / "*.vtu")))[:: args.every]
    if not files:
        sys.exit(f"{args.run}: no frames (run with /output/vtk true and /output/every > 0)")
    along, up = AXES[args.along], AXES[args.up]

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    frames = [read_vtu(f) for f in files]
    low = min(f["position"][f["kind"] == FLUID, along].min() for f in frames)
    high = max(f["position"][f["kind"] == FLUID, along].max() for f in frames)
    edges = np.arange(np.floor(low / args.bin) * args.bin, high + args.bin, args.bin)
    centres = 0.5 * (edges[1:] + edges[:-1])
    figure, (top, bottom) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    colours = plt.cm.viridis(np.linspace(0, 1, len(frames)))
    print(f"{'t':>6s}  surface height per bin ({args.along} from {centres[0]:.3f}, step {args.bin})")
    for frame, colour in zip(frames, colours):
        fluid = frame["kind"] == FLUID
        position, velocity = frame["position"][fluid], frame["velocity"][fluid]
        which = np.digitize(position[:, along], edges) - 1
        height = np.full(len(centres), np.nan)
        speed = np.full(len(centres), np.nan)
        for k in range(len(centres)):
            inside = which == k
            if inside.sum() >= 10:
                height[k] = np.percentile(position[inside, up], 99)
                speed[k] = velocity[inside, along].mean()
        label = f"t = {frame['time']:.2f} s"
        top.plot(centres, height, color=colour, label=label)
        bottom.plot(centres, speed, color=colour)
        print(f"{frame['time']:6.2f}  " + " ".join("  nan " if np.isnan(h) else f"{h:6.3f}" for h in height))
    top.set_ylabel(f"surface {args.up} (m, 99th percentile)")
    bottom.set_ylabel(f"mean u_{args.along} (m/s)")
    bottom.set_xlabel(f"{args.along} (m)")
    top.legend(fontsize=7, ncol=4)
    for axis in (top, bottom):
        axis.grid(alpha=0.3)
    figure.tight_layout()
    os.makedirs(args.out.parent, exist_ok=True)
    figure.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
