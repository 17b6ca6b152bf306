#!/usr/bin/env python3
"""tools/dualsphysics_spheric_test2.py without DualSPHysics: its geometry and its conversion.

1. At dp = 0.04, 0.027 and 0.02 every corner the definition gives GenCase is a
   node of its lattice (pointmin + i dp, so GenCase moves nothing), the box's
   front face is at x = 0.8245, the water's points are the product of its
   planes, and P1-P4 lie 1.5 h in front of the face, P5-P8 1.5 h above the top.
2. `convert` on stand-in DualSPHysics and MeasureTool files (their layout:
   ';' between cells, thousands written 19,988, the points' positions above
   the header) with known numbers writes probes.csv in swell's columns with
   those numbers, the steps summed over the parts, and a summary whose
   particle-steps per second is points x steps / Simulation Runtime; and
   tools/spheric_test2.py compare reads the folder.

    /usr/bin/python3 tests/tools/dualsphysics_spheric_test2_test.py WORK
"""
import csv
import json
import math
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
TOOL = REPO / "tools" / "dualsphysics_spheric_test2.py"
sys.path.insert(0, str(REPO / "tools"))
import dualsphysics_spheric_test2 as d  # noqa: E402

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL", what)


def geometry(dp, work):
    g = d.lattice(dp)
    folder = work / ("case_%g" % dp)
    d.write_case(g, str(folder))
    root = ET.parse(folder / (d.NAME + "_Def.xml")).getroot()
    pmin = root.find(".//definition/pointmin")
    origin = [float(pmin.get(k)) for k in "xyz"]
    on_node = lambda v, k: abs((v - origin[k]) / dp - round((v - origin[k]) / dp)) < 1e-6
    boxes = root.findall(".//drawbox")
    check(len(boxes) == 3, "dp %g: three boxes (water, tank, box)" % dp)
    for box in boxes:
        p = [float(box.find("point").get(k)) for k in "xyz"]
        s = [float(box.find("size").get(k)) for k in "xyz"]
        for k in range(3):
            check(on_node(p[k], k) and on_node(p[k] + s[k], k),
                  "dp %g: a %s corner off the lattice (%s)" % (dp, box.find("boxfill").text, "xyz"[k]))
    water, _, obstacle = boxes
    front = float(obstacle.find("point").get("x")) + float(obstacle.find("size").get("x"))
    check(abs(front - 0.8245) < 1e-9, "dp %g: the box's front face at %g, not 0.8245" % (dp, front))
    n = [round(float(water.find("size").get(k)) / dp) + 1 for k in "xyz"]
    check(n[0] * n[1] * n[2] == g["fluid_points"], "dp %g: water %s planes" % (dp, n))
    check(abs(float(water.find("point").get("x")) - 1.992) <= dp / 2 + 1e-9,
          "dp %g: the gate more than dp/2 from 1.992" % dp)
    h = math.sqrt(3) * dp
    pts = d.sensors(g)
    for p in pts[:4]:
        check(abs(p[0] - (0.8245 + 1.5 * h)) < 1e-5, "dp %g: P1-P4 not 1.5 h in front" % dp)
    for p in pts[4:]:
        check(abs(p[2] - (g["z"]["box_top"] + 1.5 * h)) < 1e-5, "dp %g: P5-P8 not 1.5 h above" % dp)
    check([round(p[2], 6) for p in pts[:4]] == [0.021, 0.061, 0.101, 0.141], "dp %g: P1-P4 z" % dp)


def stand_in(work):
    """A finished run's files, made up: 3 outputs, known pressures, heights and steps."""
    (work / "out").mkdir(parents=True, exist_ok=True)
    (work / "measure").mkdir(parents=True, exist_ok=True)
    (work / "out" / "Run.out").write_text(
        "DualSPHysics5 v5.4.355 (08-04-2025)\nDp=0.04\nKernelH=0.069282  (CoefficientH=1)\n"
        "Cs0=45.17\nParticles of simulation (initial): 19,988\n"
        "Excluded particles...............: 3\nTotal Runtime....................: 101.5 sec.\n"
        "Simulation Runtime...............: 100.0 sec.\n"
        "Runtime per physical second......: 50000.0 sec.\nSteps of simulation..............: 1,200\n")
    (work / "out" / "RunPARTs.csv").write_text(
        "Part;TimeStep [s];Steps;DTsMin;PartRuntime [s];NpSave\n"
        "0;0;0;0;0.000000;19,988\n1;0.0011;400;0;1.0;19,988\n2;0.0021;800;0;1.0;19,985\n")
    pos = (" ;PosX [m]:;" + ";".join(["0.9284"] * 8) + "\n ;PosY [m]:;" + ";".join(["0.456"] * 8) +
           "\n ;PosZ [m]:;" + ";".join(["0.021"] * 8) + "\n")
    press = lambda part: [1000.0 * part + k for k in range(8)]
    rows = "".join("%d;%s;%s\n" % (part, t, ";".join("%g" % v for v in press(part)))
                   for part, t in ((0, "0"), (1, "0.0011"), (2, "0.0021")))
    (work / "measure" / "Pressure_Press.csv").write_text(
        pos + "Part;Time [s];" + ";".join("Press_%d [Pa]" % k for k in range(8)) + "\n" + rows)
    (work / "measure" / "Pressure_Kcorr.csv").write_text(
        pos + "Part;Time [s];" + ";".join("Kcorr_%d" % k for k in range(8)) + "\n" +
        "".join("%d;%s;%s\n" % (p, t, ";".join(["0.5"] * 8)) for p, t in ((0, "0"), (1, "0.0011"), (2, "0.0021"))))
    (work / "measure" / "Height_Elevation.csv").write_text(
        " ;PosX [m]:;0.496;0.992;1.488;2.638\n ;PosY [m]:;0.5;0.5;0.5;0.5\n"
        "Part;Time [s];Elevation_0 [m];Elevation_1 [m];Elevation_2 [m];Elevation_3 [m]\n"
        "0;0;0;0;0;0.58\n1;0.0011;0;0;0.01;0.57\n2;0.0021;0.001;0.002;0.02;0.56\n")


def conversion(work):
    stand_in(work)
    run = work / "run"
    subprocess.run([sys.executable, str(TOOL), "convert", "--work", str(work), "--out", str(run)],
                   check=True, capture_output=True, text=True)
    with open(run / "probes.csv") as f:
        rows = list(csv.DictReader(f))
    names = ["time", "step"] + ["pressure_%d" % k for k in range(8)] + ["height_%d" % k for k in range(4)]
    check(list(rows[0].keys()) == names, "probes.csv columns: %s" % list(rows[0].keys()))
    check([r["time"] for r in rows] == ["0", "0.0011", "0.0021"], "times")
    check([r["step"] for r in rows] == ["0", "400", "1200"], "steps summed over the parts")
    check(all(float(rows[2]["pressure_%d" % k]) == 2000 + k for k in range(8)), "pressures")
    check([float(rows[2]["height_%d" % k]) for k in range(4)] == [0.001, 0.002, 0.02, 0.56], "heights")
    s = json.loads((run / "summary.json").read_text())
    check(s["points"] == 19988 and s["steps"] == 1200 and s["wall_seconds"] == 100.0,
          "summary points/steps/wall: %s" % s)
    check(abs(s["particle_steps_per_second"] - 19988 * 1200 / 100.0) < 1e-6, "particle-steps/s")
    check(s["particles_excluded"] == 3 and s["version"] == "5.4.355" and s["dp"] == 0.04,
          "summary excluded/version/dp")
    check((run / "dualsphysics_kcorr.csv").exists(), "kernel sums written")
    out = subprocess.run([sys.executable, str(REPO / "tools" / "spheric_test2.py"), "compare", str(run),
                          "--out", str(work / "compare"), "--labels", "stand-in"],
                         capture_output=True, text=True)
    check(out.returncode == 0 and "| stand-in | 19988 |" in out.stdout,
          "spheric_test2.py compare reads the folder:\n" + out.stdout[-500:] + out.stderr[-1500:])


def main():
    work = Path(sys.argv[1] if len(sys.argv) > 1 else "/tmp/dualsphysics_spheric_test2_test")
    work.mkdir(parents=True, exist_ok=True)
    for dp in (0.04, 0.027, 0.02):
        geometry(dp, work)
    conversion(work)
    if failures:
        sys.exit("%d failed" % len(failures))
    print("dualsphysics_spheric_test2: ok")


if __name__ == "__main__":
    main()
