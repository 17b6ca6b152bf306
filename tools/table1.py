#!/usr/bin/env python3
"""The paper's Table 1, Figure 5 and Figure 6 from swell sweep folders, or
the table alone from the CSV of every member.

    /usr/bin/python3 tools/table1.py runs/table1 [runs/table1_extended] --out docs/results/table1.md
    /usr/bin/python3 tools/table1.py --members docs/results/members.csv --sweep table1 \
        [--sweep table1_extended] --out docs/results/table1.md

Each SWEEP_DIR is a folder `swell sweep` wrote (tools/table1.sh writes them
under runs/): sweep.json names every member and its overrides;
MEMBER/summary.json holds the member's error, the paper's mean |Z - Z~| over
every step after release (bodies/board/mean_abs_tracking_error), and
MEMBER/board.csv its Z(t). A member is placed by its controller's mu,
target_theta and target_z, read from its resolved scene
(MEMBER/scene.resolved.json), so the overrides may come in any form
(tools/results_members.py reads them). With --members the same figures come
from the CSV tools/results_members.py writes (docs/results/members.csv, the
rows of the sweeps named): the page's text and STEM.csv are those the
folders give, digit for digit; the figures need the members' board.csv and
are left as they are. Either way it takes seconds.

Writes, next to --out (a Markdown file):
  - the table in the paper's layout: rows mu, columns theta~, each cell the
    mean over Z~ of the members' errors, with the cumulative-error (C.E.) row
    and column; the paper's table (tests/data/septiawan_table1.csv) beside
    it, and the difference where both have the cell;
  - the best cell (smallest error) and the paper's choice (the theta~ and the
    mu of smallest C.E.), ours and the paper's;
  - STEM_fig5.png: error against Z~, a panel per theta~, a line per mu (the
    paper's Figure 5);
  - STEM_fig6.png: Z(t) at the theta~ of smallest C.E., a panel per Z~, a line
    per mu (the paper's Figure 6);
  - STEM_heatmap.png: the table as a heat map;
  - STEM.csv: every member's row (mu, theta~, Z~, error, status, steps, wall
    seconds), what the table is computed from.
A cell some of whose members have not finished is left out of the table and
its sums, and listed. --check compares every cell with the members'
summaries again and fails (exit 1) where they differ (used by the CI test;
sweep folders only).
Uses only Debian's python3-numpy and python3-matplotlib.
"""
import argparse
import csv
import json
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
PAPER = REPO / "tests" / "data" / "septiawan_table1.csv"
sys.path.insert(0, str(Path(__file__).resolve().parent))
import results_members  # noqa: E402  (a member's row, and the CSV of every member)


def read_paper():
    """{(mu, theta): error} from the transcribed table."""
    lines = [l for l in PAPER.read_text().splitlines() if l and not l.startswith("#")]
    rows = list(csv.reader(lines))
    thetas = [float(t) for t in rows[0][1:]]
    return {(float(r[0]), t): float(v) for r in rows[1:] for t, v in zip(thetas, r[1:])}


def table_row(r, folder=None):
    """A member as this table uses it, from its row (tools/results_members.py)."""
    placed = all(r[k] is not None for k in ("mu", "target_theta", "target_z"))
    return {"sweep": r["sweep"], "name": r["member"], "folder": folder, "status": r["status"],
            "mu": float(r["mu"]) if placed else None,
            "theta": float(r["target_theta"]) if placed else None,
            "z": float(r["target_z"]) if placed else None,
            "end": r["end"], "error": r["mean_abs_tracking_error"], "steps": r["steps"],
            "wall_seconds": r["wall_seconds"],
            "particle_steps_per_second": r["particle_steps_per_second"],
            "message": r["message"] or "", "machine": r["machine"], "started": r["started"]}


def read_members(folders):
    """Every member of every sweep folder."""
    members = []
    for folder in folders:
        members += [table_row(r, folder / r["member"]) for r in results_members.read_sweep(folder)]
    return members


def read_members_csv(path, sweeps):
    """The members of the sweeps named, from the CSV of every member."""
    rows = results_members.read_csv(path, set(sweeps))
    missing = [s for s in sweeps if not any(r["sweep"] == s for r in rows)]
    if missing:
        sys.exit(f"table1.py: {path} has no member of {', '.join(missing)}")
    order = {s: k for k, s in enumerate(sweeps)}
    return [table_row(r) for r in sorted(rows, key=lambda r: order[r["sweep"]])]


def cells_of(members):
    """{(mu, theta): {z: error}} of the finished members, and the cells with
    members that did not finish: {(mu, theta): [names]}."""
    cells, incomplete = {}, {}
    for m in members:
        if m["mu"] is None:
            continue
        key = (m["mu"], m["theta"])
        if m["status"] == "finished" and m["error"] is not None:
            cells.setdefault(key, {})[m["z"]] = m["error"]
        else:
            incomplete.setdefault(key, []).append(f'{m["sweep"]}/{m["name"]} ({m["status"]})')
    return cells, incomplete


def stop_of(message):
    """'board left through z = -0.8 at t = 2.11 s' or 'density guard at t =
    2.13 s' from a failed run's error, else its first 80 characters."""
    import re
    t = re.search(r"t = ([0-9.e+-]+) s", message or "")
    when = f" at t = {float(t.group(1)):.3g} s" if t else ""
    side = re.search(r"left the domain: .*?m, (above|below) ([xyz]) = ([0-9.e+-]+)", message or "")
    if side:
        return f"left through {side.group(2)} = {side.group(3)}{when}"
    if "density ratio" in (message or ""):
        return f"density guard{when}"
    return (message or "")[:80]


def lower_bound_table(members, zs):
    """{(mu, theta): mean over Z~} counting every member that has an error,
    finished or stopped (then its error up to the stop)."""
    cells = {}
    for m in members:
        if m["mu"] is not None and m["error"] is not None:
            cells.setdefault((m["mu"], m["theta"]), {})[m["z"]] = m["error"]
    return {k: float(np.mean([v[z] for z in zs])) for k, v in cells.items()
            if all(z in v for z in zs)}


def table_of(cells, incomplete, zs):
    """{(mu, theta): mean over Z~} for the complete cells only."""
    return {k: float(np.mean([v[z] for z in zs])) for k, v in cells.items()
            if k not in incomplete and all(z in v for z in zs)}


def fmt(x):
    return "" if x is None else f"{x:.2e}"


def markdown_table(values, mus, thetas, title, diff=False):
    out = [f"| mu \\ theta~ | " + " | ".join(f"{t:g}" for t in thetas) +
           (" |" if diff else " | C.E. |"),
           "|---" * (len(thetas) + (1 if diff else 2)) + "|"]
    for mu in mus:
        row = [values.get((mu, t)) for t in thetas]
        line = f"| {mu:g} | " + " | ".join(("+" if diff and x is not None and x >= 0 else "") +
                                           fmt(x) for x in row)
        if not diff:
            line += " | " + (fmt(sum(row)) if all(x is not None for x in row) else "")
        out.append(line + " |")
    if not diff:
        ce = [[values.get((mu, t)) for mu in mus] for t in thetas]
        out.append("| C.E. | " + " | ".join(fmt(sum(c)) if all(x is not None for x in c) else ""
                                           for c in ce) + " | |")
    return f"**{title}**\n\n" + "\n".join(out) + "\n"


def choice_of(values, mus, thetas):
    """The smallest cell, and the theta~ and mu of smallest cumulative error
    (the paper's way of choosing), over the complete rows and columns."""
    if not values:
        return None
    best = min(values, key=values.get)
    rows = {mu: sum(values[(mu, t)] for t in thetas) for mu in mus
            if all((mu, t) in values for t in thetas)}
    cols = {t: sum(values[(mu, t)] for mu in mus) for t in thetas
            if all((mu, t) in values for mu in mus)}
    return {"best": best, "best_error": values[best],
            "mu_ce": min(rows, key=rows.get) if rows else None,
            "theta_ce": min(cols, key=cols.get) if cols else None}


def read_board(folder):
    path = folder / "board.csv"
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


def plots(members, values, mus, thetas, zs, theta6, stem):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colours = {mu: plt.cm.viridis(i / max(1, len(mus) - 1)) for i, mu in enumerate(mus)}
    by_key = {(m["mu"], m["theta"], m["z"]): m for m in members if m["mu"] is not None}

    # Figure 5: error against Z~.
    cols = min(3 if len(thetas) <= 6 else 5, len(thetas))
    rows = (len(thetas) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.8 * rows), sharex=True,
                             sharey=True, squeeze=False)
    span = max(zs) - min(zs) or 0.1
    axes[0][0].set_xlim(min(zs) - 0.1 * span, max(zs) + 0.1 * span)
    for i, t in enumerate(thetas):
        ax = axes[i // cols][i % cols]
        for mu in mus:
            pts = [(z, by_key[(mu, t, z)]["error"]) for z in zs
                   if (mu, t, z) in by_key and by_key[(mu, t, z)]["status"] == "finished"]
            if pts:
                ax.plot(*zip(*pts), "o-", color=colours[mu], label=f"mu = {mu:g}", ms=3)
        ax.set_title(f"theta~ = {t:g}", fontsize=9)
        ax.set_xlabel("Z~")
        ax.grid(alpha=0.3)
    for j in range(len(thetas), rows * cols):
        axes[j // cols][j % cols].axis("off")
    axes[0][0].set_ylabel("mean |Z - Z~|")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("Error against the target Z~ (the paper's Figure 5)")
    fig.tight_layout()
    fig.savefig(f"{stem}_fig5.png", dpi=110)
    plt.close(fig)

    # Figure 6: Z(t) at the chosen theta~.
    fig, axes = plt.subplots(1, len(zs), figsize=(3.2 * len(zs), 3.0), sharey=True,
                             squeeze=False)
    for i, z in enumerate(zs):
        ax = axes[0][i]
        for mu in mus:
            m = by_key.get((mu, theta6, z))
            if not m or not (m["folder"] / "board.csv").exists():
                continue
            b = read_board(m["folder"])
            ax.plot(b["time"], b["z"], color=colours[mu], lw=1, label=f"mu = {mu:g}")
        ax.axhline(z, color="k", ls="--", lw=0.8)
        ax.set_title(f"Z~ = {z:g}", fontsize=9)
        ax.set_xlabel("t [s]")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("Z [m]")
    axes[0][0].legend(fontsize=7)
    fig.suptitle(f"The board's Z(t) for theta~ = {theta6:g} (the paper's Figure 6)")
    fig.tight_layout()
    fig.savefig(f"{stem}_fig6.png", dpi=110)
    plt.close(fig)

    # The table as a heat map.
    grid = np.array([[values.get((mu, t), np.nan) for t in thetas] for mu in mus])
    fig, ax = plt.subplots(figsize=(1.0 * len(thetas) + 2, 0.6 * len(mus) + 1.5))
    im = ax.imshow(grid, cmap="magma_r", aspect="auto")
    ax.set_xticks(range(len(thetas)), [f"{t:g}" for t in thetas])
    ax.set_yticks(range(len(mus)), [f"{mu:g}" for mu in mus])
    ax.set_xlabel("theta~")
    ax.set_ylabel("mu")
    for i in range(len(mus)):
        for j in range(len(thetas)):
            if np.isfinite(grid[i, j]):
                ax.text(j, i, f"{grid[i, j]:.3f}", ha="center", va="center", fontsize=7,
                        color="w" if grid[i, j] > np.nanmean(grid) else "k")
    fig.colorbar(im, ax=ax, label="mean over Z~ of mean |Z - Z~|")
    ax.set_title("Table 1 as a heat map")
    fig.tight_layout()
    fig.savefig(f"{stem}_heatmap.png", dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("sweeps", nargs="*", type=Path, help="sweep folders (runs/table1 ...)")
    parser.add_argument("--members", type=Path, metavar="CSV",
                        help="instead of sweep folders, the CSV of every member "
                        "(docs/results/members.csv) and the sweeps named by --sweep")
    parser.add_argument("--sweep", action="append", default=[], metavar="NAME",
                        help="with --members: a sweep whose members make the table (repeatable)")
    parser.add_argument("--out", type=Path, default=Path("docs/results/table1.md"))
    parser.add_argument("--command", default=None,
                        help="the command that ran the sweeps, for the page")
    parser.add_argument("--check", action="store_true",
                        help="fail unless every cell equals the mean of its members' summaries")
    parser.add_argument("--no-plots", action="store_true")
    parser.add_argument("--compare", action="append", default=[], metavar="LABEL=SWEEP",
                        help="a comparison row: the cells of another sweep beside ours "
                        "(its folder, or with --members its name)")
    args = parser.parse_args()
    if bool(args.sweeps) == bool(args.members):
        parser.error("give sweep folders or --members CSV --sweep NAME, one of the two")
    if args.members and not args.sweep:
        parser.error("--members needs --sweep NAME (table1, table1_extended, ...)")
    if args.members and args.check:
        parser.error("--check compares the table with the members' summary.json: give sweep folders")

    if args.members:
        members = read_members_csv(args.members, args.sweep)
        made_by = (f"tools/table1.py --members {args.members} "
                   + " ".join(f"--sweep {s}" for s in args.sweep) + f" --out {args.out}")
    else:
        members = read_members(args.sweeps)
        made_by = f"tools/table1.py {' '.join(map(str, args.sweeps))} --out {args.out}"
    placed = [m for m in members if m["mu"] is not None]
    if not placed:
        sys.exit("table1.py: no member with an ode_inclination controller in " +
                 ", ".join(map(str, args.sweeps or args.sweep)))
    mus = sorted({m["mu"] for m in placed})
    thetas = sorted({m["theta"] for m in placed}, reverse=True)
    zs = sorted({m["z"] for m in placed})
    cells, incomplete = cells_of(placed)
    values = table_of(cells, incomplete, zs)
    paper = read_paper()
    ours = choice_of(values, mus, thetas)
    paper_choice = choice_of(paper, sorted({k[0] for k in paper}),
                             sorted({k[1] for k in paper}, reverse=True))

    stem = str(args.out.with_suffix(""))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with open(f"{stem}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["sweep", "member", "mu", "theta", "z", "status", "error", "steps",
                    "wall_seconds", "particle_steps_per_second"])
        for m in placed:
            w.writerow([m["sweep"], m["name"], m["mu"], m["theta"], m["z"], m["status"],
                        m["error"], m["steps"], m["wall_seconds"], m["particle_steps_per_second"]])

    if args.check:
        bad = []
        for (mu, t), v in values.items():
            again = np.mean([json.loads((m["folder"] / "summary.json").read_text())["bodies"]
                             ["board"]["mean_abs_tracking_error"] for m in placed
                             if m["mu"] == mu and m["theta"] == t])
            if abs(again - v) > 1e-12 * max(1.0, abs(v)):
                bad.append(f"mu {mu:g}, theta~ {t:g}: table {v!r}, members {again!r}")
        if bad or not values:
            sys.exit("table1.py --check: " + ("; ".join(bad) if bad else "no complete cell"))

    wall = sum(m["wall_seconds"] or 0 for m in placed if m["status"] == "finished")
    rates = [m["particle_steps_per_second"] for m in placed
             if m["status"] == "finished" and m["particle_steps_per_second"]]
    done = sum(1 for m in placed if m["status"] == "finished")
    lines = [f"# Table 1: the paper's sweep, run by swell\n",
             f"Made by `{made_by}`"
             + (f" from the members `{args.command}` ran" if args.command else "") + ".\n",
             f"- Members: {done} of {len(placed)} finished; mu in {{{', '.join(f'{x:g}' for x in mus)}}}, "
             f"theta~ in {{{', '.join(f'{x:g}' for x in thetas)}}}, Z~ in {{{', '.join(f'{x:g}' for x in zs)}}}.",
             f"- Window: every member from the relaxed state at t = 1.5 s to t = "
             f"{sorted({m['end'] for m in placed if m['end'] is not None} or {float('nan')})[0]:g} s "
             "(scenes/surfing/README.md says why the paper's scene ends at 2.46 s); "
             "each member's error is the mean of |Z - Z~| over every step after release "
             "(summary.json, `bodies/board/mean_abs_tracking_error`), each cell the mean over Z~.",
             f"- Wall time: {wall / 3600:.2f} h of member runs in all"
             + (f", median {np.median(rates):.3g} particle-steps/s per member" if rates else "")
             + f"; members run {results_members.when(placed)} on "
             + (", ".join(sorted({m["machine"] for m in placed if m["machine"]})) or "?") + ".\n"]
    lines.append(markdown_table(values, mus, thetas, "Ours (mean over Z~ of mean |Z - Z~|)"))
    if incomplete:
        counts = {(mu, t): (sum(1 for m in placed if m["mu"] == mu and m["theta"] == t
                                     and m["status"] == "finished")) for mu in mus for t in thetas}
        lines.append("A cell is left out of the table above when one of its members did not "
                     f"finish. Members finished, of {len(zs)} per cell:\n")
        lines.append("| mu \\ theta~ | " + " | ".join(f"{t:g}" for t in thetas) + " |\n" +
                     "|---" * (len(thetas) + 1) + "|\n" + "\n".join(
                         f"| {mu:g} | " + " | ".join(f"{counts[(mu, t)]:.0f}" for t in thetas) + " |"
                         for mu in mus) + "\n")
        bound = lower_bound_table(placed, zs)
        lines.append(markdown_table(
            bound, mus, thetas, "Every member, a stopped one's error up to its stop "
            "(a lower bound of the window's)"))
        stopped = [m for m in placed if m["status"] not in ("finished", "not run", "running")]
        waiting = sum(1 for m in placed if m["status"] in ("not run", "running"))
        if waiting:
            lines.append(f"{waiting} member(s) not run yet (or running): the same command goes on "
                         "with them.\n")
        lines.append("<details><summary>Members that stopped "
                     f"({len(stopped)})</summary>\n\n| member | mu | theta~ | Z~ | status | stop |\n"
                     "|---|---|---|---|---|---|\n" + "\n".join(
                         f"| {m['sweep']}/{m['name']} | {m['mu']:g} | {m['theta']:g} | {m['z']:g} | "
                         f"{m['status']} | {stop_of(m.get('message', '')) if m['status'] == 'failed' else ''} |"
                         for m in stopped) + "\n\n</details>\n")
    for spec in args.compare:
        label, where = spec.split("=", 1)
        if args.members:
            other = read_members_csv(args.members, [where])
        else:
            other = read_members([Path(where)])
            where = results_members.sweep_name(where)
        other = [m for m in other if m["mu"] is not None]
        ocells, oincomplete = cells_of(other)
        ozs = sorted({m["z"] for m in other})
        ovalues = table_of(ocells, oincomplete, ozs)
        bound = lower_bound_table(other, ozs)
        rows = ["| cell | ours | " + label + " | the paper's |", "|---|---|---|---|"]
        for k in sorted({(m["mu"], m["theta"]) for m in other}):
            theirs = fmt(ovalues.get(k)) or (f"{bound[k]:.2e} (lower bound: " + ", ".join(
                f"{m['name']} {stop_of(m.get('message', ''))}" for m in other
                if (m["mu"], m["theta"]) == k and m["status"] != "finished") + ")"
                if k in bound else "not finished")
            rows.append(f"| mu = {k[0]:g}, theta~ = {k[1]:g} | {fmt(values.get(k)) or 'not finished'} | "
                        f"{theirs} | {fmt(paper.get(k))} |")
        lines.append(f"**Comparison row: {label}** (sweep {where}, Z~ in "
                     f"{{{', '.join(f'{z:g}' for z in ozs)}}})\n\n" + "\n".join(rows) + "\n")
    pmus = sorted({k[0] for k in paper})
    pthetas = sorted({k[1] for k in paper}, reverse=True)
    lines.append(markdown_table(paper, pmus, pthetas, "The paper's Table 1"))
    diff = {k: values[k] - paper[k] for k in values if k in paper}
    if diff:
        lines.append(markdown_table(diff, pmus, pthetas, "Ours minus the paper's", diff=True))
    if ours:
        lines.append(
            f"**Best cell**: ours mu = {ours['best'][0]:g}, theta~ = {ours['best'][1]:g}, "
            f"{ours['best_error']:.2e}; the paper's mu = {paper_choice['best'][0]:g}, "
            f"theta~ = {paper_choice['best'][1]:g}, {paper_choice['best_error']:.2e}. "
            f"By smallest cumulative error (the paper's choice): ours theta~ = "
            f"{ours['theta_ce'] if ours['theta_ce'] is None else format(ours['theta_ce'], 'g')}, "
            f"mu = {ours['mu_ce'] if ours['mu_ce'] is None else format(ours['mu_ce'], 'g')}; "
            f"the paper's theta~ = {paper_choice['theta_ce']:g}, mu = {paper_choice['mu_ce']:g}.\n")
    theta6 = ours["theta_ce"] if ours and ours["theta_ce"] is not None else (
        ours["best"][1] if ours else thetas[0])
    name = Path(stem).name
    drawn = not args.no_plots and not args.members  # the figures need the members' board.csv
    if drawn:
        plots(placed, values, mus, thetas, zs, theta6, stem)
    figures = [(title, f"{name}_{suffix}.png") for title, suffix in
               (("Figure 5", "fig5"), ("Figure 6", "fig6"), ("Heat map", "heatmap"))]
    if drawn or all((args.out.parent / f).exists() for _, f in figures):
        lines.append("\n\n".join(f"![{title}]({f})" for title, f in figures) + "\n")
    every = f"Every member's numbers: [{name}.csv]({name}.csv)"
    if (args.out.parent / "members.csv").exists():
        every += ("; every member of every sweep, with how it ran: [members.csv](members.csv) "
                  "(README.md says how to regenerate them)")
    lines.append(every + ".\n")
    args.out.write_text("\n".join(lines))
    print(f"wrote {args.out}" + (f" and {stem}_fig5.png, _fig6.png, _heatmap.png" if drawn else ""))
    if ours:
        print(f"best cell: mu = {ours['best'][0]:g}, theta~ = {ours['best'][1]:g}: "
              f"{ours['best_error']:.4e}")


if __name__ == "__main__":
    main()
