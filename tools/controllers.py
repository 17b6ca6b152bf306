#!/usr/bin/env python3
"""How well each controller holds the board: a table of controller x Z~
from run folders, with Z(t) and theta(t) plots, or a results page.

    /usr/bin/python3 tools/controllers.py RUN [RUN ...] [--settle 1] [--out DIR] [--title T]
    /usr/bin/python3 tools/controllers.py --page MD --runs SWEEP_DIR [--command C] [--title T]
    /usr/bin/python3 tools/controllers.py --page MD --members CSV --sweep NAME [--command C]

Each RUN is a swell run folder (board.csv, scene.resolved.json,
summary.json). The controller and Z~ are read from the resolved scene. For
each run, over the time under control (rows where the board is no longer
held):
- mean |Z - Z~| after the first --settle seconds under control (1 s: the
  steady wave's measure; the paper's Table 1 takes the whole window);
- steady offset: the mean of Z - Z~ over the last second;
- oscillation: half the largest peak to peak of Z about its own 1 s running
  mean after the first --settle seconds (a ringing board shows here, a slow
  drift does not), and the same over the first and the second half of that
  time, marked growing where the second is 1.5 times the first and over 5 mm;
- how the run ended (finished, or the guard's reason).
Prints the table as Markdown; --out DIR writes DIR/controllers.csv,
DIR/controllers_z.png (Z(t), one panel per Z~, one line per controller)
and DIR/controllers_theta.png (theta^ and theta).

--page writes a results page (docs/results/controllers_full.md and the
like, as tools/controllers.sh does): the table of every member of one sweep
and, in a steady wave (scenes/surfing/steady_wave*.json), every member's
wave against the steady-wave test (tools/steady_wave.py) with the surface of
paper_Z-04 and integral_Z-04. From the sweep folder (--runs runs/NAME) it
also draws the figures next to the page (STEM_z.png, STEM_theta.png,
STEM_wave_MEMBER.png); from the CSV of every member (--members
docs/results/members.csv, tools/results_members.py) it rebuilds the page's
text alone and leaves the figures as they are (they need the members'
series). The measures are tools/results_members.py's, settle included (1 s
in a steady wave, 0 otherwise). Uses Debian's python3-numpy and
python3-matplotlib.
"""
import argparse
import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import results_members  # noqa: E402  (the measures, and the CSV of every member)
import steady_wave  # noqa: E402  (the wave's limits)

controller_name = results_members.controller_label
# A page's title after "# Controllers", by sweep.
TITLES = {"controllers": " in the steady wave", "controllers_quick": " (quick scene)",
          "controllers_window": " in the paper's scene and window"}
# The members whose surface a steady-wave page shows gauge by gauge.
WAVE_DETAIL = ("paper_Z-04", "integral_Z-04")


def measure(run, settle):
    """One run folder's row: its controller, Z~, status and the measures,
    with the series under control ("series") for the plots."""
    scene = json.loads((run / "scene.resolved.json").read_text())
    controller = scene["bodies"][0]["controller"]
    target = controller["target_z"]
    figures = results_members.board_figures(run, target, settle)
    if figures is None:
        sys.exit(f"controllers.py: {run}: the board is held in every row of board.csv")
    summary = json.loads((run / "summary.json").read_text()) if (run / "summary.json").exists() else {}
    row = dict(figures, member=run.name, run=str(run), controller_label=controller_name(controller),
               target_z=target, status=summary.get("status", "no summary.json"),
               message=summary.get("error", ""))
    return row


def fmt(v, spec=".3f"):
    return "n/a" if v is None or v != v else format(v, spec)


def growth(first, second):
    """The oscillation in the first and second half of the judged time; marked
    growing where the second is half as large again and above 5 mm (the noise
    of Z on the water is a few mm)."""
    if first is None or second is None or first != first or second != second:
        return "n/a"
    grows = second > 1.5 * first and second > 0.005
    return f"{first:.3f} / {second:.3f}{' (growing)' if grows else ''}"


def table(rows, settle):
    """The Markdown table: one row per run, by controller (as met) and Z~."""
    controllers = list(dict.fromkeys(r["controller_label"] for r in rows))
    targets = sorted({r["target_z"] for r in rows})
    out = [f"| controller | Z~ | mean abs(Z - Z~) after {settle:g} s | steady offset (last 1 s) "
           "| largest oscillation | oscillation, first / second half | lateral drift | under control "
           "| ended |",
           "|---|---|---|---|---|---|---|---|---|"]
    for c in controllers:
        for target in targets:
            for r in (r for r in rows if r["controller_label"] == c and r["target_z"] == target):
                ended = ("finished" if r["status"] == "finished"
                         else f"{r['status']}: {(r['message'] or '')[:80]}")
                out.append(
                    f"| {c} | {target:g} | {fmt(r['mean_abs_error_after_settle'])} "
                    f"| {fmt(r['steady_offset'], '+.3f')} | {fmt(r['oscillation'])} "
                    f"| {growth(r['oscillation_first_half'], r['oscillation_second_half'])} "
                    f"| {fmt(r['lateral_drift'])} m | {r['under_control']:.2f} s | {ended} |")
    return out


def plots(rows, out_z, out_theta, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    controllers = list(dict.fromkeys(r["controller_label"] for r in rows))
    targets = sorted({r["target_z"] for r in rows})
    for what, ylabel, path in (("z", "Z [m]", out_z),
                               ("theta", "theta^ (solid), theta (dotted) [rad]", out_theta)):
        fig, axes = plt.subplots(1, len(targets), figsize=(3.6 * len(targets), 3.4), squeeze=False,
                                 sharey=True)
        for ax, target in zip(axes[0], targets):
            for k, c in enumerate(controllers):
                for r in (r for r in rows if r["controller_label"] == c and r["target_z"] == target):
                    s = r["series"]
                    if what == "z":
                        ax.plot(s["t"], s["z"], color=f"C{k}", lw=1, label=c)
                    else:
                        ax.plot(s["t"], s["theta_hat"], color=f"C{k}", lw=1, label=c)
                        ax.plot(s["t"], s["theta"], color=f"C{k}", lw=0.8, ls=":")
            if what == "z":
                ax.axhline(target, color="k", lw=0.6, ls="--")
            ax.set_title(f"Z~ = {target:g}")
            ax.set_xlabel("t [s]")
        axes[0][0].set_ylabel(ylabel)
        axes[0][-1].legend(fontsize=6)
        if title:
            fig.suptitle(title)
        fig.tight_layout()
        fig.savefig(path, dpi=120)
        plt.close(fig)


def wave_state(r):
    """How the run ended, as tools/steady_wave.py prints it."""
    return (r["status"] or "no summary.json") + (f" ({r['message']})" if r["message"] else "")


def wave_row_header():
    return ["| run | over | largest gauge peak to peak (at z) | limit 2h | fluid count peak to peak "
            "| run ended | point balance | steady |",
            "|---|---|---|---|---|---|---|---|"]


def wave_row(r):
    """A member's row of the wave table (tools/steady_wave.py --row)."""
    share = r["fluid_count_peak_to_peak"] / r["fluid_count_mean"]
    return (f"| {r['member']} | [{r['wave_from']:g}, {r['wave_to']:g}] s "
            f"| {r['wave_worst_peak_to_peak']:.4f} m ({r['wave_worst_z']:+.2f}) "
            f"| {r['wave_limit']:.3f} m | {100 * share:.2f}% | {wave_state(r)} | "
            f"{'closes' if r['point_balance_closes'] else 'DOES NOT close'} | "
            f"{'yes' if r['wave_steady'] else 'NO'} |")


def wave_detail(r, run):
    """A member's surface gauge by gauge (tools/steady_wave.py RUN)."""
    limit = r["wave_limit"]
    out = [f"{run}: the surface over [{r['wave_from']}, {r['wave_to']}] s, "
           f"{steady_wave.RUNNING_MEAN} s running mean, limit 2h = {limit:.3f} m",
           "| z | mean height | min | max | peak to peak | < 2h |",
           "|---|---|---|---|---|---|"]
    for z, mean, low, high, ptp in zip(r["gauge_z"], r["gauge_mean"], r["gauge_min"], r["gauge_max"],
                                       r["gauge_peak_to_peak"]):
        out.append(f"| {z:+.2f} | {mean:+.3f} | {low:+.3f} | {high:+.3f} | {ptp:.4f} | "
                   f"{'yes' if ptp < limit else 'NO'} |")
    share = r["fluid_count_peak_to_peak"] / r["fluid_count_mean"]
    tolerance = steady_wave.COUNT_TOLERANCE
    out.append(f"fluid count: mean {r['fluid_count_mean']:.0f}, peak to peak "
               f"{r['fluid_count_peak_to_peak']:.0f} ({100 * share:.2f}%, limit {100 * tolerance:.0f}%): "
               f"{'yes' if share < tolerance else 'NO'}")
    out.append(f"run: {wave_state(r)}; point balance "
               f"{'closes' if r['point_balance_closes'] else 'DOES NOT close'}")
    out.append("steady" if r["wave_steady"] else "NOT steady")
    return out


def page(rows, sweep, command, stem, runs_folder):
    """The page's lines, from the rows of one sweep's members."""
    name = Path(stem).name
    first = rows[0]
    scene = f"scenes/surfing/{first['scene']}.json"
    settle = first["settle"] if first["settle"] is not None else results_members.settle_of(first["scene"])
    release = first["release"]
    start = first["start_state"] or "?"
    relaxed = str(Path(start).parent) if start.endswith("final.checkpoint") else start
    machines = ", ".join(sorted({r["machine"] for r in rows if r["machine"]})) or "?"
    when = ("over the whole time under control" if settle == 0
            else f"after the first {settle:g} s under control")
    lines = [f"# Controllers{TITLES.get(sweep, f' ({sweep})')}", "",
             f"Made by `{command}` on {machines}, {results_members.when(rows)}:",
             f"`scenes/surfing/{sweep}.sweep.json` over `{scene}`, every member from the state with "
             "the board",
             f"held to its release (t = {release}, `{relaxed}`). Per member: mean |Z - Z~| {when},",
             "the steady offset (mean Z - Z~ over the last second), the",
             "largest oscillation (half the peak to peak of Z about its 1 s running mean), the",
             "lateral drift and how the run ended (tools/controllers.py). Every member's figures: "
             "[members.csv](members.csv), the rows of sweep "
             f"`{sweep}`.", ""]
    lines += table(rows, settle)
    lines += ["", f"![Z(t)]({name}_z.png)", "", f"![theta^ and theta]({name}_theta.png)", ""]
    steady = first["scene"].startswith("steady_wave") and all(r["wave_limit"] is not None for r in rows)
    if steady:
        lines += ["## The wave", "",
                  f"Every member's wave against the steady-wave test (`tools/steady_wave.py MEMBER "
                  f"--from {release} --row`):",
                  "each 0.1 m gauge's 0.25 s running mean within 2h peak to peak, the fluid count "
                  "within 2%,",
                  "the run finished and its point balance closed.", ""]
        lines += wave_row_header() + [wave_row(r) for r in rows]
        lines.append("")
        for member in WAVE_DETAIL:
            r = next((r for r in rows if r["member"] == member), None)
            if r is None:
                continue
            run = f"{runs_folder}/{member}"
            lines += [f"`tools/steady_wave.py {run} --from {release}`:", ""]
            lines += [l if l.startswith("|") else l + "  " for l in wave_detail(r, run)]
            lines += ["", f"![the surface]({name}_wave_{member}.png)", ""]
    return lines


def write_page(args):
    if args.runs:
        rows = results_members.read_sweep(args.runs, board=True)
        sweep = results_members.sweep_name(args.runs)
        runs_folder = str(args.runs).rstrip("/")
    else:
        sweep = args.sweep
        rows = results_members.read_csv(args.members, {sweep})
        runs_folder = f"runs/{sweep}"
        if not rows:
            sys.exit(f"controllers.py: {args.members} has no member of sweep {sweep}")
    missing = [r["member"] for r in rows if r["under_control"] is None]
    if missing:
        sys.exit(f"controllers.py: no board series under control for {', '.join(missing)} of "
                 f"sweep {sweep}; expected every member run")
    rows.sort(key=lambda r: r["member"])  # the pages list members by name
    if args.command:
        command = args.command
    else:
        variant = sweep[len("controllers_"):] if sweep.startswith("controllers_") else ""
        jobs = max((r["jobs"] for r in rows if r["jobs"]), default=1)
        command = f"tools/controllers.sh{' --' + variant if variant else ''} --jobs {jobs}"
    stem = str(args.page.with_suffix(""))
    args.page.parent.mkdir(parents=True, exist_ok=True)
    lines = page(rows, sweep, command, stem, runs_folder)
    args.page.write_text("\n".join(lines) + "\n")
    print(f"wrote {args.page}")
    if args.runs:
        plots(rows, f"{stem}_z.png", f"{stem}_theta.png", args.title)
        drawn = [f"{stem}_z.png", f"{stem}_theta.png"]
        if rows[0]["scene"].startswith("steady_wave"):
            for member in WAVE_DETAIL:
                if (args.runs / member).is_dir():
                    subprocess.run([sys.executable, str(Path(__file__).resolve().parent / "steady_wave.py"),
                                    str(args.runs / member), "--from", str(rows[0]["release"]),
                                    "--out", f"{stem}_wave_{member}.png"],
                                   check=True, stdout=subprocess.DEVNULL)
                    drawn.append(f"{stem}_wave_{member}.png")
        print("wrote " + ", ".join(drawn))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="*", type=Path, help="run folders, for the table alone")
    parser.add_argument("--settle", type=float, default=1.0)
    parser.add_argument("--out", type=Path, help="with RUNs: where controllers.csv and the plots go")
    parser.add_argument("--title", default="", help="the plots' title")
    parser.add_argument("--page", type=Path, help="write a results page (MD) for one sweep")
    parser.add_argument("--runs", dest="sweep_dir", type=Path, metavar="SWEEP_DIR",
                        help="with --page: the sweep's folder (runs/NAME)")
    parser.add_argument("--members", type=Path, metavar="CSV",
                        help="with --page: the CSV of every member, and --sweep NAME")
    parser.add_argument("--sweep", help="with --members: the sweep")
    parser.add_argument("--command", help="with --page: the command that ran the sweep")
    args = parser.parse_args()
    if args.page:
        if args.runs or bool(args.sweep_dir) == bool(args.members) or (args.members and not args.sweep):
            parser.error("--page takes --runs SWEEP_DIR, or --members CSV --sweep NAME (and no RUN)")
        args.runs = args.sweep_dir
        write_page(args)
        return
    if not args.runs:
        parser.error("give run folders, or --page")
    rows = [measure(run, args.settle) for run in args.runs]
    print("\n".join(table(rows, args.settle)))
    if not args.out:
        return
    args.out.mkdir(parents=True, exist_ok=True)
    with open(args.out / "controllers.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run", "controller", "target_z", "mean_abs_error", "steady_offset", "oscillation",
                    "under_control", "status"])
        for r in rows:
            w.writerow([r["run"], r["controller_label"], r["target_z"], r["mean_abs_error_after_settle"],
                        r["steady_offset"], r["oscillation"], r["under_control"], r["status"]])
    plots(rows, args.out / "controllers_z.png", args.out / "controllers_theta.png", args.title)
    print(f"wrote {args.out}/controllers.csv, controllers_z.png, controllers_theta.png")


if __name__ == "__main__":
    main()
