#!/usr/bin/env python3
"""tools/results_members.py against made-up sweep folders whose figures are
known, and the pages made from its CSV against the pages made from the
folders:

- a Table 1 sweep of four members (two finished, one failed, one not run)
  and a controllers sweep of two members in a steady wave, each with a
  board whose Z sits a known distance from Z~, gauges and a fluid count;
- every row's figures: the summary's, the sweep log's jobs and threads, the
  board's (mean |Z - Z~| after the first second, offset, drift, time under
  control) and the wave's (gauges, count, verdict);
- numbers come back from the CSV digit for digit, and a second sweep's rows
  are added, and a sweep run again replaces only its own rows;
- tools/table1.py and tools/controllers.py --page write the same page from
  the CSV as from the folders (but for the line that says how it was made),
  the wave row is tools/steady_wave.py's own, and tools/table1.sh --from-csv
  and tools/controllers.sh --from-csv write the pages from the CSV alone.

    /usr/bin/python3 tests/tools/results_members_test.py WORK
"""
import csv
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
TOOLS = REPO / "tools"
sys.path.insert(0, str(TOOLS))
import results_members  # noqa: E402

GAUGES = 4
failures = []


def check(what, ok, detail=""):
    if not ok:
        failures.append(f"{what}{': ' + detail if detail else ''}")


def write_member(folder, controller, scene_name, status="finished", error=None, offset=0.01,
                 release=1.5, end=3.5, drift=0.02, steady=True, summary_error=0.05, wall=100.0):
    """A member's run folder: the board held until release, then Z = Z~ +
    offset (x moving by drift); gauges at levels that stand still (or one
    rising by 0.1 m when not steady); a fluid count that stays at 1000."""
    folder.mkdir(parents=True)
    boxes = [{"min": [-0.1, -0.3, -0.8 + 0.1 * k], "max": [0.1, 0.3, -0.7 + 0.1 * k]}
             for k in range(GAUGES)]
    scene = {"name": scene_name, "time": {"step": 0.0005, "end": end},
             "fluid": {"spacing": 0.02, "smoothing_ratio": 1.0, "wall_density": "extrapolated",
                       "no_penetration": True},
             "bodies": [{"hold_until": release, "controller": controller}],
             "probes": {"every": 0.01, "surface": boxes}}
    (folder / "scene.resolved.json").write_text(json.dumps(scene))
    t = np.round(np.arange(0.0, end + 1e-9, 0.01), 10)
    held = (t <= release).astype(float)
    z = np.where(held == 1, -0.27, controller["target_z"] + offset)
    x = np.where(held == 1, 0.0, drift * (t - release) / (end - release))
    theta = np.full_like(t, -0.15)
    header = "time,x,z,Z,held,theta,theta_hat,T"  # z: the position, Z: the controller's
    np.savetxt(folder / "board.csv", np.column_stack([t, x, z, z, held, theta, theta + 0.05, 0.1 + 0 * t]),
               delimiter=",", header=header, comments="", fmt="%.10g")
    levels = [np.full_like(t, -0.1 + 0.01 * k) for k in range(GAUGES)]
    if not steady:
        levels[1] = levels[1] + 0.1 * np.clip((t - release) / (end - release), 0, 1)
    np.savetxt(folder / "probes.csv", np.column_stack([t] + levels), delimiter=",",
               header="time," + ",".join(f"surface_{k}" for k in range(GAUGES)), comments="",
               fmt="%.10g")
    ts = np.arange(0.0, end + 1e-9, 0.05)
    np.savetxt(folder / "series.csv", np.column_stack([ts, np.full_like(ts, 1000)]), delimiter=",",
               header="time,fluid_points", comments="", fmt="%.6g")
    summary = {"status": status, "steps": 4000, "step_at_start": 3000, "simulated_time": end,
               "wall_seconds": wall, "particle_steps_per_second": 1.25e6, "points": 5000,
               "from_checkpoint": str(REPO / "scenes/surfing/../../runs/made_up/final.checkpoint"),
               "point_balance": {"closes": True, "fluid_at_start": 990, "fluid_at_end": 1000},
               "wall_crossings": {"total": 0}, "wall_held_back": {"total": 3},
               "max_density_deviation": 0.02,
               "bodies": {"board": {"controlled_steps": 4000, "mean_abs_tracking_error": summary_error}}}
    if error:
        summary["error"] = error
    (folder / "summary.json").write_text(json.dumps(summary))


def ode(mu, theta, z):
    return {"type": "ode_inclination", "mu": mu, "target_theta": theta, "target_z": z}


def integral(z):
    return {"type": "integral_inclination", "mu": 5, "integral_gain": 1.0, "target_theta": -0.17,
            "target_z": z}


def write_sweep(folder, members, log_jobs):
    """sweep.json of members [(name, controller, status)] and a sweep log."""
    folder.mkdir(parents=True)
    key = "/bodies/0/controller/"
    index = [{"name": n, "status": s, "set": {key + k: c[k] for k in ("mu", "target_theta", "target_z")}}
             for n, c, s in members]
    (folder / "sweep.json").write_text(json.dumps({"members": index}))
    log = ["[2026-12-17 10:00:00.000] info: sweep x.sweep.json over x.json: 4 members into " + str(folder)]
    if log_jobs:
        log.append("[2026-12-17 10:00:00.001] info: 2 members at once, 1 thread each")
    log += [f"[2026-12-17 10:00:01.000] info: member '{n}' (1/4): running" for n, _, s in members
            if s != "not run"]
    (folder / "sweep_log.txt").write_text("\n".join(log) + "\n")
    (folder / "relaxed.sha256").write_text("ab" * 32 + "\n")


def run(args, **kw):
    r = subprocess.run([str(a) for a in args], capture_output=True, text=True, **kw)
    return r.returncode, r.stdout + r.stderr


def made_by_dropped(text):
    return "\n".join(l for l in text.splitlines() if not l.startswith("Made by"))


def main():
    work = Path(sys.argv[1])
    shutil.rmtree(work, ignore_errors=True)
    runs = work / "runs"
    # Table 1: mu 2 and 5, theta~ -0.07, Z~ -0.4 and -0.3 (one failed, one not run).
    t1 = runs / "table1"
    members = [("member_000", ode(2, -0.07, -0.4), "finished"),
               ("member_001", ode(2, -0.07, -0.3), "failed"),
               ("member_002", ode(5, -0.07, -0.4), "finished"),
               ("member_003", ode(5, -0.07, -0.3), "not run")]
    write_sweep(t1, members, log_jobs=True)
    write_member(t1 / "member_000", ode(2, -0.07, -0.4), "surfing", summary_error=0.04, end=2.46)
    write_member(t1 / "member_001", ode(2, -0.07, -0.3), "surfing", status="failed", end=2.46,
                 error="step 3840, t = 1.92 s: body 'board' left the domain: its centre of mass is "
                       "at (0, 0.3, -0.3) m, above y = 0.3 (velocity (0, 3, 0) m/s)",
                 summary_error=0.17)
    write_member(t1 / "member_002", ode(5, -0.07, -0.4), "surfing", summary_error=0.0625, end=2.46)
    # Controllers in a steady wave, run one at a time (no threads in the log).
    cs = runs / "controllers"
    write_sweep(cs, [("paper_Z-04", ode(5, -0.07, -0.4), "finished"),
                     ("integral_Z-04", integral(-0.4), "finished")], log_jobs=False)
    write_member(cs / "paper_Z-04", ode(5, -0.07, -0.4), "steady_wave_made_up", offset=-0.09,
                 steady=False, release=2.0, end=6.0)
    write_member(cs / "integral_Z-04", integral(-0.4), "steady_wave_made_up", offset=0.005,
                 release=2.0, end=6.0, drift=0.0)

    csv_path = work / "results" / "members.csv"
    builder = TOOLS / "results_members.py"
    rc, out = run([sys.executable, builder, t1, "--csv", csv_path])
    check("the builder runs", rc == 0, out)
    rows = {r["member"]: r for r in csv.DictReader(open(csv_path))}
    check("four rows", list(rows) == [m[0] for m in members], str(list(rows)))
    r = rows["member_000"]
    expect = {"sweep": "table1", "scene": "surfing", "controller": "ode_inclination", "mu": "2.0",
              "target_theta": "-0.07", "target_z": "-0.4", "status": "finished", "steps": "4000",
              "wall_seconds": "100.0", "jobs": "2", "threads": "1", "started": "2026-12-17T10:00:01", "machine": results_members.machine(),
              "mean_abs_tracking_error": "0.04", "release": "1.5", "end": "2.46",
              "start_state": "runs/made_up/final.checkpoint", "start_state_sha256": "ab" * 32,
              "wall_held_back": "3", "point_balance_closes": "true", "settle": "0.0",
              "wave_steady": "true", "wave_limit": "0.04", "fluid_count_peak_to_peak": "0.0",
              "gauge_peak_to_peak": " ".join(["0.0"] * GAUGES)}
    for k, v in expect.items():
        check(f"member_000 {k}", r[k] == v, f"{r[k]!r}, expected {v!r}")
    check("member_000 mean |Z - Z~| of the board", abs(float(r["mean_abs_error_after_settle"]) - 0.01) < 1e-9,
          r["mean_abs_error_after_settle"])
    # The series under control starts at the row after the release's (t = 1.52).
    check("member_000 lateral drift", abs(float(r["lateral_drift"]) - 0.02 * 0.94 / 0.96) < 1e-9,
          r["lateral_drift"])
    check("member_000 time under control", abs(float(r["under_control"]) - 0.94) < 1e-9, r["under_control"])
    check("member_000 theta^", abs(float(r["theta_hat_last_second"]) + 0.10) < 1e-9,
          r["theta_hat_last_second"])
    check("member_001 failed, with its error", rows["member_001"]["status"] == "failed"
          and "left the domain" in rows["member_001"]["message"], str(rows["member_001"]))
    n = rows["member_003"]
    check("member_003 not run, placed by its overrides", n["status"] == "not run" and n["mu"] == "5.0"
          and n["target_z"] == "-0.3" and n["steps"] == "", str(n))

    # The controllers' sweep is added; its settle is a steady wave's.
    rc, out = run([sys.executable, builder, cs, "--csv", csv_path])
    check("the builder adds a sweep", rc == 0, out)
    rows = list(csv.DictReader(open(csv_path)))
    check("six rows, Table 1's first", [r["sweep"] for r in rows] == ["table1"] * 4 + ["controllers"] * 2,
          str([r["sweep"] for r in rows]))
    p = next(r for r in rows if r["member"] == "paper_Z-04")
    check("paper_Z-04 settle", p["settle"] == "1.0", p["settle"])
    check("paper_Z-04 offset", abs(float(p["steady_offset"]) + 0.09) < 1e-9, p["steady_offset"])
    check("paper_Z-04 mean |Z - Z~| after the first second",
          abs(float(p["mean_abs_error_after_settle"]) - 0.09) < 1e-9, p["mean_abs_error_after_settle"])
    check("paper_Z-04 jobs 1, threads not logged", p["jobs"] == "1" and p["threads"] == "", str(p))
    check("paper_Z-04 wave not steady", p["wave_steady"] == "false"
          and abs(float(p["wave_worst_z"]) + 0.65) < 1e-9, str(p))
    check("integral_Z-04's label", p["controller_label"] == "ode_inclination (theta~ = -0.07)"
          and next(r for r in rows if r["member"] == "integral_Z-04")["controller_label"]
          == "integral_inclination (k_i = 1, theta~ from -0.17)", "")
    # Numbers come back digit for digit.
    typed = results_members.read_csv(csv_path)
    again = results_members.read_sweep(cs)
    for a, b in zip([r for r in typed if r["sweep"] == "controllers"], again):
        diff = [k for k in results_members.NAMES if not (a[k] == b[k] or (a[k] != a[k] and b[k] != b[k]))]
        check(f"{a['member']} round trip", not diff, ", ".join(diff))

    # A sweep run again replaces its rows only.
    summary = json.loads((t1 / "member_000" / "summary.json").read_text())
    summary["bodies"]["board"]["mean_abs_tracking_error"] = 0.03
    (t1 / "member_000" / "summary.json").write_text(json.dumps(summary))
    rc, out = run([sys.executable, builder, t1, "--csv", csv_path])
    rows = list(csv.DictReader(open(csv_path)))
    check("a sweep again: six rows", len(rows) == 6 and rc == 0, out)
    check("a sweep again: its figure updated", rows[0]["mean_abs_tracking_error"] == "0.03",
          rows[0]["mean_abs_tracking_error"])
    check("a sweep again: the other sweep kept", [r["member"] for r in rows[4:]]
          == ["paper_Z-04", "integral_Z-04"], str([r["member"] for r in rows]))

    # Table 1's page from the folders and from the CSV.
    pages = work / "results"
    rc, out = run([sys.executable, TOOLS / "table1.py", t1, "--out", work / "folders" / "table1.md",
                   "--no-plots"])
    check("table1.py from the folders", rc == 0, out)
    rc, out = run([sys.executable, TOOLS / "table1.py", "--members", csv_path, "--sweep", "table1",
                   "--out", pages / "table1.md"])
    check("table1.py from the CSV", rc == 0, out)
    folders_page = (work / "folders" / "table1.md").read_text()
    csv_page = (pages / "table1.md").read_text()
    check("table1.md the same from the CSV", made_by_dropped(folders_page).replace(
        "Every member's numbers: [table1.csv](table1.csv).",
        "Every member's numbers: [table1.csv](table1.csv); every member of every sweep, with how it ran: "
        "[members.csv](members.csv) (README.md says how to regenerate them).") == made_by_dropped(csv_page),
          "the pages differ")
    check("table1.csv the same from the CSV", (work / "folders" / "table1.csv").read_text()
          == (pages / "table1.csv").read_text())
    rc, out = run([sys.executable, TOOLS / "table1.py", t1, "--out", work / "drawn" / "table1.md"])
    check("table1.py draws its figures", rc == 0 and all((work / "drawn" / f).is_file() for f in
          ("table1_fig5.png", "table1_fig6.png", "table1_heatmap.png")), out)
    check("table1.md's cell", "| 2 | 4.00e-02 |" not in csv_page and "| 2 |  |" in csv_page
          and "table1/member_001 | 2 | -0.07 | -0.3 | failed | left through y = 0.3 at t = 1.92 s" in csv_page,
          csv_page)

    # The controllers' page from the folders and from the CSV.
    rc, out = run([sys.executable, TOOLS / "controllers.py", "--page", work / "folders" / "controllers_full.md",
                   "--runs", cs, "--command", "tools/controllers.sh --jobs 1"])
    check("controllers.py --page from the folders", rc == 0, out)
    for f in ("controllers_full_z.png", "controllers_full_theta.png",
              "controllers_full_wave_paper_Z-04.png", "controllers_full_wave_integral_Z-04.png"):
        check(f"controllers.py drew {f}", (work / "folders" / f).is_file())
    rc, out = run([sys.executable, TOOLS / "controllers.py", "--page", pages / "controllers_full.md",
                   "--members", csv_path, "--sweep", "controllers"])
    check("controllers.py --page from the CSV", rc == 0, out)
    folders_page = (work / "folders" / "controllers_full.md").read_text().replace(str(cs), "runs/controllers")
    csv_page = (pages / "controllers_full.md").read_text()
    check("controllers_full.md the same from the CSV", folders_page == csv_page,
          f"\n{folders_page}\n--- against ---\n{csv_page}")
    rc, row = run([sys.executable, TOOLS / "steady_wave.py", cs / "paper_Z-04", "--from", "2.0", "--row"])
    check("the wave row is tools/steady_wave.py's", row.strip() in csv_page, row)
    check("the page says when and where", "on " + results_members.machine() + ", 2026-12-17:" in csv_page,
          csv_page.splitlines()[2])
    check("the controllers' table", "| ode_inclination (theta~ = -0.07) | -0.4 | 0.090 | -0.090 |" in csv_page,
          csv_page)

    # The shell tools rebuild the pages from the CSV alone.
    (pages / "table1.md").unlink()
    rc, out = run(["bash", TOOLS / "table1.sh", "--from-csv", "--only", "table1", "--results", pages])
    check("tools/table1.sh --from-csv", rc == 0 and (pages / "table1.md").read_text() == csv_page_t1(pages),
          out)
    (pages / "controllers_full.md").unlink()
    rc, out = run(["bash", TOOLS / "controllers.sh", "--from-csv", "--results", pages])
    check("tools/controllers.sh --from-csv", rc == 0
          and (pages / "controllers_full.md").read_text() == csv_page, out)

    for f in failures:
        print("results_members: FAIL", f)
    if failures:
        sys.exit(1)
    print("results_members: ok")


def csv_page_t1(pages):
    """What table1.sh --from-csv must write: table1.py's page from the CSV,
    with the command it names."""
    text = (pages / "table1.md").read_text()
    return text if "from the members `tools/table1.sh --jobs 2` ran" in text else ""


if __name__ == "__main__":
    main()
