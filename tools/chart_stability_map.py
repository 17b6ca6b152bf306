#!/usr/bin/env python3
"""Where the method fails: a grid of time step (c tau / h) against sound speed
(c / |u|max), each cell one run, marked
    stable             finished, and the mean |rho/rho0 - 1| over the fluid stayed <= 1%
    too compressible   finished, but that mean went over 1% at some time
                       (the cells also show the largest |rho/rho0 - 1| of any point,
                       which an impact or a splash sets, not the Mach number)
    blown up           stopped by the run's guard (NaN, density out of band, points lost)
for each variant of the scene's physics: the reference (the paper's scheme),
artificial viscosity (alpha = 0.1), density diffusion (Fourtakas et al.'s
delta-SPH, delta = 0.1), and a row of wall models at one sound speed.

    /usr/bin/python3 tools/chart_stability_map.py dam_break --out docs/figures/stability_dam_break.png
    /usr/bin/python3 tools/chart_stability_map.py surfing --out docs/figures/stability_surfing.png
    # only some variants, the others' cells read back from the CSV beside the PNG:
    /usr/bin/python3 tools/chart_stability_map.py surfing --variants diffusion --reuse

|u|max is the flow's speed scale: sqrt(2 g H) for the dam break (H = 0.2 m),
the inflow's 2.5 m/s for the surfing scene (run to t = 0.5 s with the board held).
Runs go two at a time with one thread each; the CSV next to the PNG lists every
run's command line and outcome.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

CASES = {
    # scene, h [m], |u|max [m/s], end time [s], the wall models of its wall row
    "dam_break": ("scenes/dam_break/dam_break_2d.json", 0.004, (2 * 9.81 * 0.2) ** 0.5, 0.214,
                  ["continuity", "extrapolated", "rest"]),
    "surfing": ("scenes/surfing/surfing_quick.json", 0.03, 2.5, 0.5,
                ["extrapolated", "continuity", "rest"]),
}
# Each case's panels. The surfing scene's walls were the paper's rest-density
# walls until 2026-12-17; its first two panels keep those (runs of 2026-12-15).
PANELS = {
    "dam_break": ["reference", "viscosity", "diffusion"],
    "surfing": ["reference_rest", "viscosity_rest", "diffusion"],
}
STEP_RATIOS = [0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.4, 2.0]  # c tau / h
SPEED_RATIOS = [5, 7, 10, 14, 20]                   # c / |u|max
WALL_ROW_SPEED = 10                                  # the wall row's c / |u|max
# The panels: each variant's scene settings.
REST_WALLS = ['/fluid/wall_density="rest"', "/fluid/no_penetration=false"]
VARIANTS = {
    "reference": [],
    "viscosity": ["/fluid/artificial_viscosity=0.1"],
    "diffusion": ['/fluid/density_diffusion="fourtakas"'],
    "reference_rest": REST_WALLS,
    "viscosity_rest": REST_WALLS + ["/fluid/artificial_viscosity=0.1"],
}
TITLES = {
    "reference": "reference (the paper's scheme)",
    "viscosity": "artificial viscosity 0.1",
    "diffusion": "density diffusion 0.1 (Fourtakas)",
    "reference_rest": "reference, rest-density walls",
    "viscosity_rest": "viscosity 0.1, rest-density walls",
}


def variant_sets(case, variant):
    """The --set arguments of a variant; "walls:MODEL" is a wall model of the row."""
    if variant.startswith("walls:"):
        return [f'/fluid/wall_density="{variant[6:]}"']
    return VARIANTS[variant]


def cells_of(case, variant):
    if variant.startswith("walls:"):
        return [(s, WALL_ROW_SPEED) for s in STEP_RATIOS]
    return [(s, v) for v in SPEED_RATIOS for s in STEP_RATIOS]


def run_cell(swell, case, step_ratio, speed_ratio, variant, folder):
    scene, h, u, end, _ = CASES[case]
    c = speed_ratio * u
    tau = step_ratio * h / c
    sets = [f"/fluid/eos/c={c}", f"/time/step={tau}", f"/time/end={end}",
            "/output/vtk=false", f"/output/every={end / 50}"] + variant_sets(case, variant)
    cmd = [swell, "run", os.path.join(ROOT, scene), "--quiet", "--out", folder]
    for s in sets:
        cmd += ["--set", s]
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive")
    p = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deviation = worst = 0.0
    series = os.path.join(folder, "series.csv")
    if os.path.exists(series):
        with open(series) as f:
            for r in csv.DictReader(f):
                deviation = max(deviation, float(r["mean_density_deviation"]))
                worst = max(worst, float(r["max_density_deviation"]))
    if p.returncode != 0:
        outcome = "blown up"
    elif deviation > 0.01:
        outcome = "too compressible"
    else:
        outcome = "stable"
    return {"case": case, "variant": variant, "step_ratio": step_ratio, "speed_ratio": speed_ratio,
            "c": c, "tau": tau, "outcome": outcome, "mean_density_deviation": deviation,
            "max_density_deviation": worst,
            "command": " ".join(cmd[:3] + cmd[5:])}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", choices=sorted(CASES))
    ap.add_argument("--swell", default=os.path.join(ROOT, "build", "bin", "swell"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default=None)
    ap.add_argument("--variants", default=None,
                    help="comma-separated variants to run (default: all, and walls:MODEL for "
                         "each wall model of the case)")
    ap.add_argument("--reuse", action="store_true",
                    help="keep the other variants' cells from the CSV beside the PNG")
    args = ap.parse_args()
    out = args.out or os.path.join(ROOT, "docs", "figures", f"stability_{args.case}.png")
    base = os.path.splitext(out)[0]
    walls = [f"walls:{m}" for m in CASES[args.case][4]]
    variants = args.variants.split(",") if args.variants else PANELS[args.case] + walls

    rows = []
    if args.reuse and os.path.exists(base + ".csv"):
        with open(base + ".csv") as f:
            for r in csv.DictReader(f):
                if r["variant"] in variants:
                    continue
                for k in ("step_ratio", "speed_ratio", "c", "tau", "mean_density_deviation",
                          "max_density_deviation"):
                    r[k] = float(r[k])
                rows.append(r)
    cells = [(s, v, var) for var in variants for (s, v) in cells_of(args.case, var)]
    with tempfile.TemporaryDirectory() as tmp, \
            concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(run_cell, args.swell, args.case, s, v, var, os.path.join(tmp, str(k)))
                   for k, (s, v, var) in enumerate(cells)]
        for f in futures:
            r = f.result()
            rows.append(r)
            print(f"{r['variant']:<18} c tau/h {r['step_ratio']:<4} c/|u| {r['speed_ratio']:<3} "
                  f"{r['outcome']:<17} mean dev {100 * r['mean_density_deviation']:.2f}% "
                  f"max dev {100 * r['max_density_deviation']:.1f}%", flush=True)

    order = PANELS[args.case] + walls
    rows.sort(key=lambda r: (order.index(r["variant"]) if r["variant"] in order else len(order),
                             r["speed_ratio"], r["step_ratio"]))
    with open(base + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colours = {"stable": "#3a9a3a", "too compressible": "#e0b020", "blown up": "#c03030"}
    panels = [v for v in PANELS[args.case] if any(r["variant"] == v for r in rows)]
    wall_rows = [w for w in walls if any(r["variant"] == w for r in rows)]
    fig = plt.figure(figsize=(4.6 * len(panels), 4.2 + (1.2 + 0.5 * len(wall_rows) if wall_rows else 0)))
    grid = fig.add_gridspec(2 if wall_rows else 1, len(panels),
                            height_ratios=[4, 0.6 + 0.5 * len(wall_rows)] if wall_rows else [1])
    axes = [fig.add_subplot(grid[0, k]) for k in range(len(panels))]

    def cell(ax, x, y, r):
        ax.add_patch(plt.Rectangle((x - 0.45, y - 0.45), 0.9, 0.9, color=colours[r["outcome"]]))
        ax.text(x, y, f"{100 * r['mean_density_deviation']:.2f}%\n({100 * r['max_density_deviation']:.0f}%)",
                ha="center", va="center", fontsize=6)

    for ax, variant in zip(axes, panels):
        for r in rows:
            if r["variant"] == variant:
                cell(ax, STEP_RATIOS.index(r["step_ratio"]), SPEED_RATIOS.index(r["speed_ratio"]), r)
        ax.set_xlim(-0.5, len(STEP_RATIOS) - 0.5)
        ax.set_ylim(-0.5, len(SPEED_RATIOS) - 0.5)
        ax.set_xticks(range(len(STEP_RATIOS)), [str(s) for s in STEP_RATIOS])
        ax.set_yticks(range(len(SPEED_RATIOS)), [str(s) for s in SPEED_RATIOS])
        ax.set_xlabel("c tau / h")
        ax.set_title(f"{args.case}, {TITLES[variant]}:\nmean (max) |rho/rho0 - 1|", fontsize=9)
    if wall_rows:
        ax = fig.add_subplot(grid[1, :])
        for y, w in enumerate(wall_rows):
            for r in rows:
                if r["variant"] == w:
                    cell(ax, STEP_RATIOS.index(r["step_ratio"]), y, r)
        ax.set_xlim(-0.5, len(STEP_RATIOS) - 0.5)
        ax.set_ylim(-0.5, len(wall_rows) - 0.5)
        ax.set_xticks(range(len(STEP_RATIOS)), [str(s) for s in STEP_RATIOS])
        ax.set_yticks(range(len(wall_rows)), [w[6:] + " walls" for w in wall_rows])
        ax.set_xlabel("c tau / h")
        ax.set_title(f"wall models, reference scheme, c / |u|max = {WALL_ROW_SPEED}", fontsize=9)
    axes[0].set_ylabel("c / |u|max")
    handles = [plt.Rectangle((0, 0), 1, 1, color=c) for c in colours.values()]
    fig.legend(handles, list(colours), loc="lower center", ncol=3, fontsize=8)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(out, dpi=120)
    print(f"wrote {out} and {base}.csv")


if __name__ == "__main__":
    sys.exit(main())
