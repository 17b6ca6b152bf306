#!/usr/bin/env python3
"""Every member of the result sweeps, one row each: docs/results/members.csv.

    /usr/bin/python3 tools/results_members.py [SWEEP_DIR ...] [--csv docs/results/members.csv]
    /usr/bin/python3 tools/results_members.py --columns     # the columns, as a Markdown table
    /usr/bin/python3 tools/results_members.py --times       # each sweep's time, from the CSV

Each SWEEP_DIR is a folder `swell sweep` wrote (tools/table1.sh and
tools/controllers.sh write them under runs/: runs/table1, runs/controllers,
...); without any, every folder runs/NAME of the sweeps in SWEEPS that
exists. The sweep's name is the folder's name (a trailing `_runs` dropped).
The rows of the sweeps given replace those sweeps' rows in the CSV; the rows
of other sweeps are kept, so rerunning one sweep updates only its rows.

A row holds what varies from member to member (read from the member's
resolved scene, or from the sweep's overrides for a member not run yet),
how the run went (summary.json), how the sweep ran it (sweep_log.txt: jobs
and threads), and the figures the results pages are made of:
- the paper's error, mean |Z - Z~| over every step after release
  (summary.json, what tools/table1.py averages into Table 1's cells);
- tools/controllers.py's measures from board.csv (after the first `settle`
  seconds under control: 1 s in a steady wave, 0 otherwise);
- tools/steady_wave.py's test of the wave from probes.csv and series.csv,
  over [release, end] (members whose scene has surface gauges).
So tools/table1.py --members and tools/controllers.py --members rebuild
their tables from the CSV alone; the figures need the run folders (the
members' series). Numbers are written in full (Python's repr) so that a
table rebuilt from the CSV is the one made from the folders, digit for
digit; a list (one value per wave gauge) is space-separated; an empty cell
is a figure the member does not have. Uses Debian's python3-numpy.
"""
import argparse
import csv
import json
import os
import platform
import re
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))
import steady_wave  # noqa: E402  (its analysis of a run's wave)

# The sweeps whose members the results pages use, in the CSV's order.
SWEEPS = ["table1", "table1_extended", "table1_rest_walls",
          "controllers", "controllers_quick", "controllers_window"]
DEFAULT_CSV = REPO / "docs" / "results" / "members.csv"
WAVE_TO = 10.0  # tools/steady_wave.py's default end of the judged interval, s

# (name, type, meaning). Types: text, int, float, bool (true/false), floats
# (space-separated, one per wave gauge).
COLUMNS = [
    ("sweep", "text", "the sweep: its folder's name (runs/NAME) and scenes/surfing/NAME.sweep.json"),
    ("member", "text", "the member's name (its folder in the sweep's)"),
    ("scene", "text", "the resolved scene's name (scenes/surfing/NAME.json)"),
    ("controller", "text", "the board's controller type"),
    ("controller_label", "text", "the controller as tools/controllers.py names it"),
    ("mu", "float", "the controller's mu"),
    ("target_theta", "float", "theta~ (for integral and lag-compensated controllers: where it starts)"),
    ("target_z", "float", "Z~, the target position along z"),
    ("integral_gain", "float", "k_i of integral_inclination"),
    ("mu_v", "float", "mu_v of lag_compensated_inclination"),
    ("mu_z", "float", "mu_z of lag_compensated_inclination"),
    ("lag_time", "float", "lag_time of lag_compensated_inclination, s"),
    ("poles", "floats", "the poles of lag_compensated_inclination"),
    ("spacing", "float", "/fluid/spacing, m"),
    ("time_step", "float", "/time/step, s"),
    ("wall_density", "text", "/fluid/wall_density"),
    ("no_penetration", "bool", "/fluid/no_penetration"),
    ("release", "float", "/bodies/0/hold_until: when the board is released, s"),
    ("end", "float", "/time/end, s"),
    ("start_state", "text", "the checkpoint the member started from"),
    ("start_state_sha256", "text", "its SHA-256, where the sweep folder keeps it (relaxed.sha256)"),
    ("status", "text", "finished, failed, interrupted, running or not run"),
    ("message", "text", "why a member stopped (its error)"),
    ("steps", "int", "steps the member ran"),
    ("step_at_start", "int", "the step of the state it started from"),
    ("simulated_time", "float", "the time it reached, s"),
    ("wall_seconds", "float", "wall time of the member's run, s"),
    ("particle_steps_per_second", "float", "points x steps per wall second"),
    ("jobs", "int", "members at once in the sweep call that ran it (swell sweep --jobs)"),
    ("threads", "int", "threads per member, where the sweep's log says (a --jobs 1 call runs "
     "members with OpenMP's default: one thread per core)"),
    ("started", "text", "when the member's run began (its last start or resume in sweep_log.txt)"),
    ("machine", "text", "where the CSV's rows were made (the tools make them right after the sweep)"),
    ("points", "int", "points at the end"),
    ("fluid_at_start", "int", "fluid points at the start"),
    ("fluid_at_end", "int", "fluid points at the end"),
    ("point_balance_closes", "bool", "start + in - out = end"),
    ("wall_crossings", "int", "fluid points found inside a wall"),
    ("wall_held_back", "int", "fluid points /fluid/no_penetration held back"),
    ("max_density_deviation", "float", "largest |rho/rho0 - 1|"),
    ("controlled_steps", "int", "steps under control"),
    ("mean_abs_tracking_error", "float",
     "mean |Z - Z~| over every step after release (the paper's error; Table 1's cells average it over Z~)"),
    ("settle", "float", "seconds under control left out of mean_abs_error_after_settle and the oscillations"),
    ("mean_abs_error_after_settle", "float", "mean |Z - Z~| over board.csv's rows after the first settle s"),
    ("steady_offset", "float", "mean Z - Z~ over the last second"),
    ("oscillation", "float", "half the largest peak to peak of Z about its 1 s running mean, after settle, m"),
    ("oscillation_first_half", "float", "the same over the first half of that time, m"),
    ("oscillation_second_half", "float", "and over the second half, m"),
    ("lateral_drift", "float", "|x at the end - x at release|, m"),
    ("under_control", "float", "time under control, s"),
    ("theta_last_second", "float", "mean commanded theta over the last second, rad"),
    ("theta_hat_last_second", "float", "mean theta^ (the board's inclination) over the last second, rad"),
    ("T_last_second", "float", "mean T (the feet's split) over the last second"),
    ("wave_from", "float", "start of the interval the wave is judged over, s (the release)"),
    ("wave_to", "float", "its end, s"),
    ("wave_limit", "float", "2h, the gauges' limit, m"),
    ("wave_worst_peak_to_peak", "float", "the largest gauge's peak to peak of its 0.25 s running mean, m"),
    ("wave_worst_z", "float", "that gauge's z, m"),
    ("fluid_count_mean", "float", "mean fluid count over the interval"),
    ("fluid_count_peak_to_peak", "float", "its peak to peak"),
    ("wave_steady", "bool", "tools/steady_wave.py's verdict: gauges, count, finished, balance"),
    ("gauge_z", "floats", "each surface gauge's z, m"),
    ("gauge_mean", "floats", "each gauge's mean height over the interval (0.25 s running mean), m"),
    ("gauge_min", "floats", "its least, m"),
    ("gauge_max", "floats", "its greatest, m"),
    ("gauge_peak_to_peak", "floats", "its peak to peak, m"),
]
NAMES = [c[0] for c in COLUMNS]
TYPES = {c[0]: c[1] for c in COLUMNS}


def sweep_name(folder):
    name = Path(folder).name
    return name[: -len("_runs")] if name.endswith("_runs") else name


def machine():
    """'vm: 2 cores, AMD EPYC': the host, its cores and CPU."""
    model = "?"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{platform.node()}: {os.cpu_count()} cores, {model}"


def settle_of(scene_name):
    """The seconds under control the controllers' measures leave out: the
    first second in a steady wave (the steady wave's measure), none in the paper's
    window (Table 1 judges all of it). tools/controllers.sh uses the same."""
    return 1.0 if scene_name.startswith("steady_wave") else 0.0


def sweep_calls(folder):
    """{member: (jobs, threads, started)} from sweep_log.txt: the call of
    `swell sweep` that last ran or resumed each member, and when. A --jobs call
    logs 'N members at once, M threads each'; a call without it ran one at a
    time (threads: OpenMP's default, None here). Jobs and threads are None for
    a member logged before any call's first line."""
    log = Path(folder) / "sweep_log.txt"
    calls = {}
    if not log.exists():
        return calls
    call = {"jobs": None, "threads": None}
    for line in log.read_text(errors="replace").splitlines():
        if re.search(r"info: sweep .* members? into ", line):
            call = {"jobs": 1, "threads": None}
            continue
        m = re.search(r"info: (\d+) members? at once, (\d+) threads? each", line)
        if m:
            call["jobs"], call["threads"] = int(m.group(1)), int(m.group(2))
            continue
        m = re.search(r"^\[(\d{4}-\d\d-\d\d) (\d\d:\d\d:\d\d)[^]]*\] info: member '([^']+)' "
                      r"\(\d+/\d+\): (running|resuming its run)", line)
        if m:
            calls[m.group(3)] = (call, f"{m.group(1)}T{m.group(2)}")
    return {k: (c["jobs"], c["threads"], started) for k, (c, started) in calls.items()}


def when(rows):
    """'2026-12-17' or '2026-12-17 to 2026-12-18': the days the rows' members
    started on."""
    days = sorted({r["started"][:10] for r in rows if r.get("started")})
    if not days:
        return "on a day not logged"
    return days[0] if len(days) == 1 else f"{days[0]} to {days[-1]}"


def controller_label(c):
    """The controller's type, with what sets it apart from the type's defaults
    (tools/controllers.py's rows)."""
    name = c.get("type", "")
    if name == "ode_inclination":
        return f"ode_inclination (theta~ = {c['target_theta']:g})"
    if name == "integral_inclination":
        extra = f", gains {c['gains']}" if "gains" in c else ""
        return (f"integral_inclination (k_i = {c['integral_gain']:g}, theta~ from "
                f"{c['target_theta']:g}{extra})")
    if name == "lag_compensated_inclination":
        poles = ", ".join(f"{p:g}" for p in c["poles"])
        return f"lag_compensated_inclination (poles {poles}, theta~ from {c['target_theta']:g})"
    return name


def read_board(run):
    with open(run / "board.csv") as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(run / "board.csv", delimiter=",", skiprows=1, ndmin=2)
    return {n: data[:, i] for i, n in enumerate(header)}


def board_figures(run, target, settle):
    """tools/controllers.py's measures of one run's board.csv, over the time
    under control, and the series they come from; None where the board is
    held in every row."""
    col = read_board(run)
    free = col["held"] == 0
    # The row of the release step still holds the controller's values from
    # before it ran (zeros): the series starts at the next.
    first = np.argmax(free)
    if free.any():
        free[first] = False
    if not free.any():
        return None
    t, z = col["time"][free], col["Z"][free]
    released = t[0]
    late = t >= released + settle
    last = t >= t[-1] - 1.0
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
    x = col["x"][free] if "x" in col else None
    series = {n: col[n][free] if n in col else np.full_like(t, np.nan)
              for n in ("theta", "theta_hat", "T")}
    return {
        "settle": settle,
        "mean_abs_error_after_settle": float(np.mean(np.abs(z[late] - target))) if late.any()
        else float("nan"),
        "steady_offset": float(np.mean(z[last] - target)),
        "oscillation": oscillation,
        "oscillation_first_half": halves[0],
        "oscillation_second_half": halves[1],
        "lateral_drift": float(abs(x[-1] - x[0])) if x is not None else float("nan"),
        "under_control": float(t[-1] - released),
        "theta_last_second": float(np.mean(series["theta"][last])),
        "theta_hat_last_second": float(np.mean(series["theta_hat"][last])),
        "T_last_second": float(np.mean(series["T"][last])),
        "series": {"t": t, "z": z, "theta_hat": series["theta_hat"], "theta": series["theta"], "x": x},
    }


def wave_figures(run, scene, release):
    """tools/steady_wave.py's test over [release, min(10 s, the last gauge
    reading)], as its --row and table print it."""
    if not scene.get("probes", {}).get("surface") or not (run / "probes.csv").exists():
        return {}
    times = np.genfromtxt(run / "probes.csv", delimiter=",", names=True)["time"]
    end = min(WAVE_TO, float(np.atleast_1d(times)[-1]))
    try:
        a = steady_wave.analyse(run, release, end)
    except SystemExit:  # no readings in the interval
        return {}
    h = a["h"]
    share = a["count_peak_to_peak"] / a["count_mean"]
    worst = max(a["gauges"], key=lambda g: g["peak_to_peak"])
    steady = (all(g["peak_to_peak"] < 2 * h for g in a["gauges"])
              and share < steady_wave.COUNT_TOLERANCE and a["finished"] and a["balance_closes"])
    return {
        "wave_from": float(release), "wave_to": float(end), "wave_limit": 2 * h,
        "wave_worst_peak_to_peak": worst["peak_to_peak"], "wave_worst_z": worst["z"],
        "fluid_count_mean": a["count_mean"], "fluid_count_peak_to_peak": a["count_peak_to_peak"],
        "wave_steady": bool(steady),
        "gauge_z": [g["z"] for g in a["gauges"]],
        "gauge_mean": [g["mean"] for g in a["gauges"]],
        "gauge_min": [g["min"] for g in a["gauges"]],
        "gauge_max": [g["max"] for g in a["gauges"]],
        "gauge_peak_to_peak": [g["peak_to_peak"] for g in a["gauges"]],
    }


def start_state(path):
    """The checkpoint a member started from, relative to the repository
    where it lies inside it."""
    if not path:
        return None
    p = Path(os.path.normpath(path))
    try:
        return str(p.relative_to(REPO))
    except ValueError:
        return str(p)


def member_row(folder, entry, calls, sha, where, board=True):
    """One member's row (a dict of NAMES; None where it has no value). With
    board, the row also holds "series": the board's series under control."""
    path = Path(folder) / entry["name"]
    row = dict.fromkeys(NAMES)
    row.update(sweep=sweep_name(folder), member=entry["name"], status=entry.get("status"),
               message=entry.get("error") or None, machine=where, start_state_sha256=sha)
    row["jobs"], row["threads"], row["started"] = calls.get(entry["name"], (None, None, None))
    scene = None
    try:
        scene = json.loads((path / "scene.resolved.json").read_text())
    except (OSError, ValueError):
        pass
    if scene is not None:
        body = scene["bodies"][0]
        c = body.get("controller", {})
        fluid = scene.get("fluid", {})
        row.update(scene=scene.get("name"), controller=c.get("type"),
                   controller_label=controller_label(c) if c else None,
                   spacing=fluid.get("spacing"), time_step=scene.get("time", {}).get("step"),
                   wall_density=fluid.get("wall_density"), no_penetration=fluid.get("no_penetration"),
                   release=body.get("hold_until"), end=scene.get("time", {}).get("end"))
        for k in ("mu", "target_theta", "target_z", "integral_gain", "mu_v", "mu_z", "lag_time", "poles"):
            if k in c:
                row[k] = c[k]
    else:
        # Not run yet: what the sweep's overrides say.
        o = entry.get("set", {})
        key = "/bodies/0/controller"
        c = o.get(key, {}) if isinstance(o.get(key), dict) else {}
        for k in ("mu", "target_theta", "target_z", "integral_gain", "mu_v", "mu_z", "lag_time", "poles"):
            if f"{key}/{k}" in o:
                row[k] = o[f"{key}/{k}"]
            elif k in c:
                row[k] = c[k]
        if "type" in c:
            row["controller"] = c["type"]
    summary = None
    try:
        summary = json.loads((path / "summary.json").read_text())
    except (OSError, ValueError):
        pass
    if summary is not None:
        board_summary = summary.get("bodies", {}).get("board", {})
        balance = summary.get("point_balance", {})
        row.update(status=summary.get("status"), message=summary.get("error") or None,
                   steps=summary.get("steps"), step_at_start=summary.get("step_at_start"),
                   simulated_time=summary.get("simulated_time"),
                   wall_seconds=summary.get("wall_seconds"),
                   particle_steps_per_second=summary.get("particle_steps_per_second"),
                   points=summary.get("points"),
                   fluid_at_start=balance.get("fluid_at_start"), fluid_at_end=balance.get("fluid_at_end"),
                   point_balance_closes=balance.get("closes"),
                   wall_crossings=summary.get("wall_crossings", {}).get("total"),
                   wall_held_back=summary.get("wall_held_back", {}).get("total"),
                   max_density_deviation=summary.get("max_density_deviation"),
                   controlled_steps=board_summary.get("controlled_steps"),
                   mean_abs_tracking_error=board_summary.get("mean_abs_tracking_error"),
                   start_state=start_state(summary.get("from_checkpoint")))
    if scene is not None and (path / "board.csv").exists() and row["target_z"] is not None:
        figures = board_figures(path, row["target_z"], settle_of(row["scene"] or ""))
        if figures:
            series = figures.pop("series")
            row.update(figures)
            if board:
                row["series"] = series
    if scene is not None and row["release"] is not None:
        row.update(wave_figures(path, scene, float(row["release"])))
    return typed(row)


def typed(row):
    """The row's values as the CSV gives them back (2 in a scene is 2.0 in a
    float column), so that a page made from the folders is the page made
    from the CSV."""
    for name, kind in TYPES.items():
        v = row.get(name)
        if v is None:
            continue
        if kind == "float":
            row[name] = float(v)
        elif kind == "int":
            row[name] = int(v)
        elif kind == "floats":
            row[name] = [float(x) for x in v]
        elif kind == "bool":
            row[name] = bool(v)
        else:
            row[name] = str(v)
    return row


def read_sweep(folder, where=None, board=False):
    """Every member of one sweep folder, in sweep.json's order."""
    folder = Path(folder)
    index = json.loads((folder / "sweep.json").read_text())
    calls = sweep_calls(folder)
    sha_file = folder / "relaxed.sha256"
    sha = sha_file.read_text().strip() if sha_file.exists() else None
    where = where or machine()
    return [member_row(folder, m, calls, sha, where, board) for m in index["members"]]


def cell(value, kind):
    if value is None:
        return ""
    if kind == "bool":
        return "true" if value else "false"
    if kind == "floats":
        return " ".join(repr(float(v)) for v in value)
    if kind == "float":
        return repr(float(value))
    return str(value)


def parse(text, kind):
    if text == "":
        return None
    if kind == "int":
        return int(text)
    if kind == "float":
        return float(text)
    if kind == "bool":
        return text == "true"
    if kind == "floats":
        return [float(v) for v in text.split()]
    return text


def write_csv(rows, path):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(NAMES)
        for r in rows:
            w.writerow([cell(r.get(n), TYPES[n]) for n in NAMES])


def read_csv(path, sweeps=None):
    """The CSV's rows (typed: None for an empty cell), of the sweeps named
    (all without)."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [n for n in ("sweep", "member") if n not in (reader.fieldnames or [])]
        if missing:
            sys.exit(f"results_members.py: {path}: no column {', '.join(missing)}")
        rows = [{n: parse(r.get(n, ""), TYPES.get(n, "text")) for n in reader.fieldnames}
                for r in reader]
    if sweeps is not None:
        rows = [r for r in rows if r["sweep"] in sweeps]
    return rows


def merge(old, new):
    """The old rows with those of the new rows' sweeps replaced; sweeps in
    SWEEPS' order, then any other in the order met."""
    replaced = {r["sweep"] for r in new}
    rows = [r for r in old if r["sweep"] not in replaced] + new
    order = {s: k for k, s in enumerate(SWEEPS)}
    first_seen = {}
    for r in rows:
        first_seen.setdefault(r["sweep"], len(first_seen))
    return sorted(rows, key=lambda r: (order.get(r["sweep"], len(SWEEPS)), first_seen[r["sweep"]]))


def print_times(rows):
    """Per sweep: its members, how they ran (jobs x threads), the sum of their
    wall seconds, their work (particle-steps: points x steps, from each
    member's rate and wall time) and the median rate of those that finished."""
    print("| sweep | members (finished) | jobs x threads | member runs in all | particle-steps "
          "| median particle-steps/s of a finished member |")
    print("|---|---|---|---|---|---|")
    for sweep in dict.fromkeys(r["sweep"] for r in rows):
        rs = [r for r in rows if r["sweep"] == sweep]
        ran = [r for r in rs if r["wall_seconds"] is not None]
        wall = sum(r["wall_seconds"] for r in ran)
        work = sum(r["wall_seconds"] * (r["particle_steps_per_second"] or 0) for r in ran)
        rates = [r["particle_steps_per_second"] for r in ran
                 if r["status"] == "finished" and r["particle_steps_per_second"]]
        how = ", ".join(f"{j or '?'} x {t or '?'}" for j, t in dict.fromkeys((r["jobs"], r["threads"])
                                                                               for r in ran))
        print(f"| {sweep} | {len(rs)} ({sum(r['status'] == 'finished' for r in rs)}) | {how} "
              f"| {wall:.0f} s ({wall / 3600:.2f} h) | {work:.3g} "
              f"| {np.median(rates) if rates else float('nan'):.3g} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("sweeps", nargs="*", type=Path, help="sweep folders (default: runs/NAME)")
    parser.add_argument("--csv", type=Path, default=DEFAULT_CSV)
    parser.add_argument("--machine", help="where the members ran (default: this machine)")
    parser.add_argument("--columns", action="store_true", help="print the columns as Markdown")
    parser.add_argument("--times", action="store_true",
                        help="print each sweep's time from the CSV (members' wall seconds and work)")
    args = parser.parse_args()
    if args.columns:
        print("| column | meaning |\n|---|---|")
        for name, _, meaning in COLUMNS:
            print(f"| `{name}` | {meaning} |")
        return
    if args.times:
        print_times(read_csv(args.csv))
        return
    folders = args.sweeps or [REPO / "runs" / s for s in SWEEPS if (REPO / "runs" / s / "sweep.json").exists()]
    if not folders:
        sys.exit("results_members.py: no sweep folder given and none of runs/" +
                 ", runs/".join(SWEEPS) + " has a sweep.json")
    new = []
    for folder in folders:
        if not (folder / "sweep.json").exists():
            sys.exit(f"results_members.py: {folder} has no sweep.json; expected a folder of swell sweep")
        new += read_sweep(folder, args.machine)
    old = read_csv(args.csv) if args.csv.exists() else []
    rows = merge(old, new)
    write_csv(rows, args.csv)
    names = ", ".join(dict.fromkeys(r["sweep"] for r in new))
    print(f"wrote {args.csv}: {len(rows)} members ({len(new)} from {names})")


if __name__ == "__main__":
    main()
