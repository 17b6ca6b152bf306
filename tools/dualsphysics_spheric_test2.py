#!/usr/bin/env python3
"""SPHERIC Test 2 (Kleefsman et al. 2005) in DualSPHysics 5.4, read into swell's run-folder layout.

    tools/dualsphysics_spheric_test2.py geometry --dp DP     # where GenCase puts each face
    tools/dualsphysics_spheric_test2.py case --dp DP --out DIR   # the definition and point lists
    tools/dualsphysics_spheric_test2.py run --dp DP [--dualsphysics /tmp/dsph] [--tmax 6]
        [--threads 2] [--work DIR] [--out runs/dsph_s2_dpX_XX] [--keep-parts]
    tools/dualsphysics_spheric_test2.py convert --work DIR --out RUN   # a finished run's files
    /usr/bin/python3 tools/spheric_test2.py compare runs/dsph_s2_dp0_04 --labels DualSPHysics

The case of tools/spheric_test2.py (the same frame: x from the wall behind
the box, y across, z up; the tank 3.22 x 1 x 1 m, the water 1.228 x 1 x 0.55
m from the gate x = 1.992 to the far wall, the box 0.161 x 0.403 x 0.161 m
with its front face at x = 0.8245; gauges H1-H4, sensors P1-P8) written as a
GenCase definition in DualSPHysics's usual settings for a dam break: walls by
dynamic boundary conditions (DBC: one layer of boundary points for the tank,
closed at z = 1 like swell's scenes, the box a solid block), the Wendland
kernel with h = sqrt(3) dp (coefh 1), artificial viscosity 0.01 (also on the
walls), density diffusion DDT 2 (Fourtakas) with delta 0.1, Verlet with
VerletSteps 40, CFL 0.2 (variable step), coefsound 20 (c0 from the water's
depth), a hydrostatic start (rhopgradient 2), no shifting, output every 1 ms,
TimeMax 6 s. `run` does GenCase, `DualSPHysics -cpu -ompthreads:N`, MeasureTool
and `convert`, then deletes the particle output (about 0.6 MB a millisecond
at 0.04) unless --keep-parts.

mDBC is not used: the newest GenCase the public repository holds is v5.0
(below), and DualSPHysics 5.4 refuses its normals.

Geometry on GenCase's lattice. GenCase puts every point on one lattice (the
nodes pointmin + i dp) and moves a shape's corners to the nearest node; this
tool writes every corner on a node, chosen as follows. DualSPHysics's usual
convention (its examples' dam breaks): boundary points lie on the faces, the
fluid fills the nodes inside. The x nodes are placed so that the box's front
face (where P1-P4 sit) is a node, x = 0.8245 + i dp; the rear wall, far wall
and gate go to their nearest node; the water fills the nodes from the gate's
to one short of the far wall. The y nodes are j dp (the side walls at y = 0
and at the node nearest 1), the box's width the nearest whole number of
spacings, placed as near the centre as the nodes allow. The z nodes are k dp
(the floor at 0), the roof, the box's top and the water's top plane at the
nearest node (the water's top at 0.55 rounded to whole spacings as swell's
scenes do). `geometry --dp DP` prints it; at the three spacings [m]:

    dp                      0.04                 0.027                0.02
    rear wall x         -0.0155  [0]          -0.0125  [0]          0.0045  [0]
    box x          0.6645-0.8245        0.6625-0.8245        0.6645-0.8245  [0.6635-0.8245]
    box y             0.28-0.68 [*]       0.297-0.702          0.30-0.70    [0.2985-0.7015]
    box top z           0.16                 0.162                0.16     [0.161]
    gate x              1.9845               1.9855               1.9845   [1.992]
    far wall x          3.2245               3.2275               3.2245   [3.22]
    side walls y        0, 1.0               0, 0.999             0, 1.0   [0, 1]
    roof z              1.0                  0.999                1.0      [1]
    water's planes      x 31, y 24, z 14     x 46, y 36, z 20     x 62, y 49, z 28
    water's top plane   0.56                 0.54                 0.56     [0.55]
    water's volume      1.24 x 0.96 x 0.56   1.242 x 0.972 x 0.54 1.24 x 0.98 x 0.56
                        (planes x dp; nominal 1.228 x 1 x 0.55)

[*] at 0.04 a box 10 spacings wide cannot be centred on nodes 0.04 apart that
also hold both side walls; it stands 0.02 (dp/2) towards y = 0. The water's
"volume" counts dp per plane, as GenCase's particle masses do; the walls take
the outer nodes, so across y the water has one plane fewer than the width
holds. The tank's width and the box's size and front face are right; the
gate is 7.5 mm (0.04, 0.02) or 6.5 mm (0.027) nearer the box.

Sensors and gauges (MeasureTool v5.0, fluid points only):
- P1-P8 at the benchmark's positions (0.021, 0.061, 0.101, 0.141 m up the
  front face; the same distances back from its front edge along the top; y
  0.176 m from the box's side at low y, as tools/spheric_test2.py places
  them), each moved 1.5 h out of the face along its normal: DBC walls hold
  the fluid about 1.5 h off their boundary points (DualSPHysics's own note
  on probes with dynamic boundaries, CaseDambreak_Pressure_Probes.pdf in its
  examples/main/01_DamBreak, places pressure probes 1.5 h from the boundary
  for this reason); on the face a probe sees a thin, partial fluid
  neighbourhood. -kclimit:0.1 (normalise the interpolation by its kernel sum
  when that is at least 0.1, else read 0): MeasureTool's default 0.5 reads a
  point at the edge of the gap as 0 much of the time; 0.1 is just above the
  weight of a single particle lying on the point (0.080 for Wendland with h =
  sqrt(3) dp), so a dry sensor under a stray droplet still reads 0. The
  kernel sums come back in dualsphysics_kcorr.csv. The points on the top
  (P5-P8) lie 1.5 h above it: hydrostatically rho g 1.5 h (1.0 kPa at 0.04,
  0.5 at 0.02) less than at the face while water stands on the top; nothing
  corrects it.
- H1-H4: MeasureTool's -elevation on a vertical line of points at the
  gauge's x on the tank's centre line (y = 0.5; 0.4995 at 0.027), z from 0 to
  the roof every dp/4: the height where the interpolated mass falls to half a
  particle's, from the floor's boundary plane z = 0.

The run folder (tools/spheric_test2.py compare reads it): probes.csv with
swell's columns time, step, pressure_0..7 (P1-P8, Pa), height_0..3 (H1-H4,
m), one row per output (about every 1 ms: DualSPHysics saves at the first
step past each output time); step is the steps since the start, summed from
DualSPHysics's RunPARTs.csv; dualsphysics_kcorr.csv has P1-P8's kernel sums.
summary.json:
points (DualSPHysics's initial particles, fluid and boundary), steps,
wall_seconds (DualSPHysics's "Simulation Runtime" from its Run.out, which
leaves out GenCase and its own set-up), gencase_seconds (GenCase's wall time,
measured), particle_steps_per_second (points x steps / wall_seconds), and
what else the run reports (particles out, the last time, versions, settings).

How the DualSPHysics build was made: the recipe in the docstring of
tools/dualsphysics_side_by_side.py (DualSPHysics 5.4 CPU, v5.4.355, from
github:DualSPHysics/DualSPHysics at ef3721a, built with Makefile_cpu
COMPILE_CHRONO=NO USE_NATIVE_CPU_OPTIMIZATIONS=YES; GenCase v5.0.229 from
commit 1dfd0cd's bin/linux/GenCase_linux64, the newest the mirror holds), and
MeasureTool v5.0.176 from commit eeb15a6 (the newest MeasureTool_linux64 the
repository's history holds; it reads 5.4's output):

    mkdir -p /tmp/dsph/measuretool && cd /tmp/dsph/measuretool
    git --git-dir=$G show eeb15a6:bin/linux/MeasureTool_linux64 > MeasureTool_linux64
    chmod +x MeasureTool_linux64
    ln -s MeasureTool_linux64 PartVTK_linux64   # one binary; it acts by the name it is run as

(PartVTK, where present, measures the DBC gap for summary.json's dbc_gap: the
median distance of the nearest fluid point off the box's front face and off
the floor, at t = 1, 1.5 and 2 s.)

None of DualSPHysics's code or binaries is in this repository.
"""
import argparse
import csv
import glob
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import spheric_test2 as s2  # noqa: E402  (the benchmark's geometry)

NAME = "CaseSpheric2"
SENSOR_OFFSET_H = 1.5   # P1-P8 this many h out of the box's faces
KCLIMIT = 0.1           # MeasureTool's kernel-sum limit for P1-P8
PARAMETERS = [          # DualSPHysics's execution parameters
    ("SavePosDouble", 0), ("StepAlgorithm", 1), ("VerletSteps", 40), ("Kernel", 2),
    ("ViscoTreatment", 1), ("Visco", 0.01), ("ViscoBoundFactor", 1), ("DensityDT", 2),
    ("DensityDTvalue", 0.1), ("Shifting", 0), ("RigidAlgorithm", 1), ("FtPause", 0.0),
    ("CoefDtMin", 0.05), ("DtIni", 0), ("DtMin", 0), ("DtFixed", 0), ("DtAllParticles", 0),
    ("TimeMax", 6.0), ("TimeOut", 0.001), ("RhopOutMin", 700), ("RhopOutMax", 1300)]


def nearest(v):
    """The nearest integer, halves up (no halves arise at the spacings used)."""
    return int(math.floor(v + 0.5))


def tag(dp):
    return ("%g" % dp).replace("0.", "0_")


def lattice(dp):
    """Node indices and positions of every face at spacing dp (see the docstring)."""
    r = lambda v: round(v, 9)
    x = lambda i: r(s2.BOX_FRONT + i * dp)
    g = {"dp": dp, "h": math.sqrt(3) * dp}
    g["i_rear"] = nearest((0.0 - s2.BOX_FRONT) / dp)
    g["i_far"] = nearest((s2.TANK[0] - s2.BOX_FRONT) / dp)
    g["i_gate"] = nearest((s2.GATE - s2.BOX_FRONT) / dp)
    g["i_box_back"] = -s2.cells(s2.BOX_LENGTH, dp)
    g["j_side"] = nearest(s2.TANK[1] / dp)
    m = s2.cells(s2.BOX_WIDTH, dp)
    g["j_box"] = ((g["j_side"] - m) // 2, (g["j_side"] - m) // 2 + m)
    g["k_roof"] = nearest(s2.TANK[2] / dp)
    g["k_box"] = s2.cells(s2.BOX_HEIGHT, dp)
    g["k_water"] = s2.cells(s2.WATER_HEIGHT, dp)
    g["x"] = {"rear": x(g["i_rear"]), "box_back": x(g["i_box_back"]), "box_front": x(0),
              "gate": x(g["i_gate"]), "far": x(g["i_far"])}
    g["y"] = {"side0": 0.0, "side1": r(g["j_side"] * dp), "box0": r(g["j_box"][0] * dp),
              "box1": r(g["j_box"][1] * dp)}
    g["z"] = {"floor": 0.0, "roof": r(g["k_roof"] * dp), "box_top": r(g["k_box"] * dp),
              "water_top": r(g["k_water"] * dp)}
    g["water_planes"] = (g["i_far"] - g["i_gate"], g["j_side"] - 1, g["k_water"])
    g["fluid_points"] = g["water_planes"][0] * g["water_planes"][1] * g["water_planes"][2]
    g["centre_y"] = r(0.5 * g["y"]["side1"])
    return g


def sensors(g):
    """P1-P8: the benchmark's points, SENSOR_OFFSET_H h out of the face they sit on."""
    off = SENSOR_OFFSET_H * g["h"]
    y = round(g["y"]["box0"] + s2.SENSOR_Y_FROM_SIDE, 6)
    front, top = g["x"]["box_front"], g["z"]["box_top"]
    pts = [(round(front + off, 6), y, z) for z in s2.SENSOR_OFFSETS]
    pts += [(round(front - d, 6), y, round(top + off, 6)) for d in s2.SENSOR_OFFSETS]
    return pts


def gauges(g):
    """H1-H4: a vertical line of points each, z from 0 to the roof every dp/4."""
    n = int(round(g["z"]["roof"] / (g["dp"] / 4))) + 1
    return [(x, g["centre_y"], g["dp"] / 4, n) for x in s2.GAUGES.values()]


def geometry_text(g):
    x, y, z = g["x"], g["y"], g["z"]
    nx, ny, nz = g["water_planes"]
    dp = g["dp"]
    return "\n".join([
        "dp %g, h %.6f; lattice x = 0.8245 + i dp, y = j dp, z = k dp" % (dp, g["h"]),
        "rear wall x     %.4f   [0]" % x["rear"],
        "box x           %.4f-%.4f  [%.4f-0.8245]" % (x["box_back"], x["box_front"],
                                                      s2.BOX_FRONT - s2.BOX_LENGTH),
        "box y           %.4f-%.4f  [0.2985-0.7015]" % (y["box0"], y["box1"]),
        "box top z       %.4f   [0.161]" % z["box_top"],
        "gate x          %.4f   [1.992]" % x["gate"],
        "far wall x      %.4f   [3.22]" % x["far"],
        "side walls y    %.4f, %.4f   [0, 1]" % (y["side0"], y["side1"]),
        "roof z          %.4f   [1]" % z["roof"],
        "water planes    x %d, y %d, z %d = %d points" % (nx, ny, nz, g["fluid_points"]),
        "water top plane %.4f   [0.55]" % z["water_top"],
        "water volume    %.4g x %.4g x %.4g   [1.228 x 1 x 0.55]" % (nx * dp, ny * dp, nz * dp),
        "sensors P1-P8   " + "; ".join("%.4f %.4f %.4f" % p for p in sensors(g)),
        "gauges H1-H4    x %s, y %.4f" % (", ".join("%g" % v for v in s2.GAUGES.values()),
                                          g["centre_y"]),
    ])


def drawbox(fill, lo, hi):
    size = tuple(b - a for a, b in zip(lo, hi))
    return ("                    <drawbox>\n"
            "                        <boxfill>%s</boxfill>\n"
            '                        <point x="%.6f" y="%.6f" z="%.6f" />\n'
            '                        <size x="%.6f" y="%.6f" z="%.6f" />\n'
            "                    </drawbox>\n" % ((fill,) + tuple(lo) + size))


def definition(g, tmax=6.0):
    """The GenCase definition (XML text) at the lattice g."""
    dp, x, y, z = g["dp"], g["x"], g["y"], g["z"]
    # pointmin is a node: the lattice's origin (GenCase's nodes are pointmin + i dp)
    pmin = (round(x["rear"] - 2 * dp, 9), -2 * dp, -2 * dp)
    pmax = (round(x["far"] + 2 * dp, 9), round(y["side1"] + 2 * dp, 9), round(z["roof"] + 2 * dp, 9))
    water = drawbox("solid", (x["gate"], dp, dp),
                    (round(x["far"] - dp, 9), round(y["side1"] - dp, 9), z["water_top"]))
    tank = drawbox("all", (x["rear"], 0.0, 0.0), (x["far"], y["side1"], z["roof"]))
    box = drawbox("solid", (x["box_back"], y["box0"], dp), (x["box_front"], y["box1"], z["box_top"]))
    params = "\n".join('            <parameter key="%s" value="%s" />' % (k, tmax if k == "TimeMax" else v)
                       for k, v in PARAMETERS)
    return """<?xml version="1.0" encoding="UTF-8" ?>
<!-- SPHERIC Test 2 (Kleefsman et al. 2005) at dp = %(dp)g, written by swell's
     tools/dualsphysics_spheric_test2.py (its docstring says where each face lands). -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="hydrostatic start (water column)" />
            <hswl value="0" auto="true" units_comment="m" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.0" comment="h = coefh sqrt(3) dp" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="%(dp)g" units_comment="m">
                <pointmin x="%(p0)s" y="%(p1)s" z="%(p2)s" />
                <pointmax x="%(q0)s" y="%(q1)s" z="%(q2)s" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>dp | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
%(water)s                    <setmkbound mk="0" />
%(tank)s                    <shapeout file="Tank" />
                    <setmkbound mk="1" />
%(box)s                    <shapeout file="Box" />
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
%(params)s
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
""" % {"dp": dp, "p0": "%.6f" % pmin[0], "p1": "%.6f" % pmin[1], "p2": "%.6f" % pmin[2],
       "q0": "%.6f" % pmax[0], "q1": "%.6f" % pmax[1], "q2": "%.6f" % pmax[2],
       "water": water, "tank": tank, "box": box, "params": params}


def write_case(g, folder, tmax=6.0):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, NAME + "_Def.xml"), "w") as f:
        f.write(definition(g, tmax))
    with open(os.path.join(folder, "points_pressure.txt"), "w") as f:
        f.write("POINTS\n" + "".join("%.6f %.6f %.6f\n" % p for p in sensors(g)))
    with open(os.path.join(folder, "points_height.txt"), "w") as f:
        for x, y, step, n in gauges(g):
            f.write("POINTSLIST\n%.6f %.6f 0\n0 0 %.6f\n1 1 %d\n" % (x, y, step, n))
    with open(os.path.join(folder, "geometry.txt"), "w") as f:
        f.write(geometry_text(g) + "\n")


# ---- running -------------------------------------------------------------------------------

def tools(args):
    d = args.dualsphysics
    pick = lambda pats: next((p for pat in pats for p in sorted(glob.glob(pat))
                              if os.path.isfile(p) and os.access(p, os.X_OK)), None)
    found = {
        "dualsphysics": args.exe or pick([d + "/bin/linux/DualSPHysics*CPU_linux64"]),
        "gencase": args.gencase or pick([d + "/gencase*/GenCase_linux64", d + "/bin/linux/GenCase_linux64"]),
        "measuretool": args.measuretool or pick([d + "/measuretool/MeasureTool_linux64",
                                                 d + "/bin/linux/MeasureTool_linux64"]),
    }
    missing = [k for k, v in found.items() if not v]
    if missing:
        sys.exit("not found under %s: %s (give --exe/--gencase/--measuretool)" % (d, ", ".join(missing)))
    return {k: os.path.abspath(v) for k, v in found.items()}


def call(cmd, log, cwd=None, lib=None):
    env = dict(os.environ)
    if lib:
        env["LD_LIBRARY_PATH"] = lib + (":" + env["LD_LIBRARY_PATH"] if env.get("LD_LIBRARY_PATH") else "")
    t0 = time.monotonic()
    with open(log, "w") as f:
        f.write("$ " + " ".join(cmd) + "\n")
        f.flush()
        rc = subprocess.call(cmd, cwd=cwd, env=env, stdout=f, stderr=subprocess.STDOUT)
    seconds = time.monotonic() - t0
    if rc != 0:
        sys.exit("failed (exit %d): %s\n%s" % (rc, " ".join(cmd), open(log).read()[-3000:]))
    return seconds


def run(args):
    g = lattice(args.dp)
    exe = tools(args)
    work = os.path.abspath(args.work or "/tmp/dsph_s2/dp" + tag(args.dp))
    out = args.out or os.path.join(ROOT, "runs", "dsph_s2_dp" + tag(args.dp))
    if os.path.exists(os.path.join(work, "out")):
        shutil.rmtree(os.path.join(work, "out"))
    write_case(g, work, args.tmax)
    case = os.path.join(work, "case", NAME)
    gencase_s = call([exe["gencase"], os.path.join(work, NAME + "_Def"), case, "-save:all"],
                     os.path.join(work, "gencase.log"), cwd=work, lib=os.path.dirname(exe["gencase"]))
    run_dir = os.path.join(work, "out")
    cmd = [exe["dualsphysics"], case, run_dir, "-cpu", "-ompthreads:%d" % args.threads,
           "-tmax:%g" % args.tmax]
    print("$ " + " ".join(cmd), flush=True)
    os.environ["OMP_NUM_THREADS"] = str(args.threads)
    dsph_s = call(cmd, os.path.join(work, "dualsphysics.log"), cwd=work,
                  lib=os.path.dirname(exe["dualsphysics"]))
    data = os.path.join(run_dir, "data")
    mt = exe["measuretool"]
    lib = os.path.dirname(mt)
    measure = os.path.join(work, "measure")
    os.makedirs(measure, exist_ok=True)
    call([mt, "-dirin", data, "-points", os.path.join(work, "points_pressure.txt"),
          "-onlytype:-all,+fluid", "-vars:-all,+press,+kcorr", "-kclimit:%g" % KCLIMIT,
          "-kcusedummy:1", "-kcdummy:0", "-savecsv", os.path.join(measure, "Pressure"),
          "-threads:%d" % args.threads], os.path.join(work, "measure_pressure.log"), lib=lib)
    call([mt, "-dirin", data, "-points", os.path.join(work, "points_height.txt"),
          "-onlytype:-all,+fluid", "-elevation", "-savecsv", os.path.join(measure, "Height"),
          "-threads:%d" % args.threads], os.path.join(work, "measure_height.log"), lib=lib)
    partvtk = os.path.join(lib, "PartVTK_linux64")  # the same multi-call binary (a link to it)
    gaps = (dbc_gaps(partvtk, data, g, (0.05, 1.0, 1.5, 2.0), work, lib)
            if os.access(partvtk, os.X_OK) else None)
    extra = {"gencase_seconds": round(gencase_s, 3), "dualsphysics_process_seconds": round(dsph_s, 3),
             "dualsphysics": cmd[:1] + ["CASE", "OUT"] + cmd[3:], "tools": exe, "dbc_gap": gaps}
    with open(os.path.join(work, "run_info.json"), "w") as f:
        json.dump(extra, f, indent=2)
    convert(work, out)
    if not args.keep_parts:
        for p in glob.glob(os.path.join(data, "Part_*.bi4")):
            os.remove(p)
    print("wrote", out)


# ---- reading DualSPHysics's and MeasureTool's files ------------------------------------------

def read_rows(path):
    """The cells of a DualSPHysics/MeasureTool CSV (';' between cells, thousands as 19,988)."""
    with open(path, newline="") as f:
        lines = [ln.rstrip("\r\n") for ln in f if ln.strip()]
    return [[re.sub(r"(?<=\d),(?=\d{3}\b)", "", c.strip()) for c in ln.split(";")] for ln in lines]


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def table(path):
    """(header, numeric rows) of such a CSV: the header is the line before the first row that
    starts with two numbers (MeasureTool writes the points' positions above it)."""
    rows = read_rows(path)
    for i, row in enumerate(rows):
        if len(row) > 1 and number(row[0]) is not None and number(row[1]) is not None:
            body = [[number(c) for c in r] for r in rows[i:] if r and number(r[0]) is not None]
            return (rows[i - 1] if i else []), body
    raise ValueError("no numeric rows in " + path)


def series(path, word, count):
    """MeasureTool's -savecsv file of one variable: parts, times, and the `count` columns
    named word_0, word_1, ... (e.g. Press_0 [Pa])."""
    head, body = table(path)
    low = [h.lower() for h in head]
    cols = [low.index(next(h for h in low if h.startswith("%s_%d" % (word, k)))) for k in range(count)]
    part, t = low.index("part"), next(i for i, h in enumerate(low) if h.startswith("time"))
    return ([int(r[part]) for r in body], [r[t] for r in body],
            [[r[i] for i in cols] for r in body])


def run_out_value(text, label, cast=float):
    """The number after `label` in Run.out ('Label....: 19,988' or 'Label=0.04')."""
    sep = "" if label.endswith("=") else r"[.\s]*:\s*"
    m = re.search(re.escape(label) + sep + r"([-0-9.,eE+]+)", text)
    return cast(m.group(1).replace(",", "")) if m else None


def part_steps(run_dir):
    """{part: steps since the start} from DualSPHysics's RunPARTs.csv (whose Steps column
    counts each part's steps), or {} where there is none."""
    path = os.path.join(run_dir, "RunPARTs.csv")
    if not os.path.exists(path):
        return {}
    head, body = table(path)
    low = [h.lower() for h in head]
    part, step = low.index("part"), low.index("steps")
    total, out = 0, {}
    for r in body:
        total += int(r[step])
        out[int(r[part])] = total
    return out


def convert(work, out):
    """WORK/out/{Run.out,RunPARTs.csv} and WORK/measure/{Pressure_Press,Pressure_Kcorr,
    Height_Elevation}.csv -> the run folder `out`: probes.csv, dualsphysics_kcorr.csv and
    summary.json (with WORK/run_info.json's keys where `run` wrote one). Returns the summary."""
    run_dir, measure = os.path.join(work, "out"), os.path.join(work, "measure")
    parts, times, press = series(os.path.join(measure, "Pressure_Press.csv"), "press", 8)
    hparts, _, height = series(os.path.join(measure, "Height_Elevation.csv"), "elevation", 4)
    if hparts != parts:
        raise ValueError("the pressure and height files hold different parts")
    steps = part_steps(run_dir)
    os.makedirs(out, exist_ok=True)
    fmt = lambda v: "%.6g" % v
    names = ["time", "step"] + ["pressure_%d" % k for k in range(8)] + ["height_%d" % k for k in range(4)]
    with open(os.path.join(out, "probes.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        for part, t, p, h in zip(parts, times, press, height):
            w.writerow([fmt(t), steps.get(part, "")] + [fmt(v) for v in p] + [fmt(v) for v in h])
    kpath = os.path.join(measure, "Pressure_Kcorr.csv")
    if os.path.exists(kpath):
        _, kt, kc = series(kpath, "kcorr", 8)
        with open(os.path.join(out, "dualsphysics_kcorr.csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["time"] + ["kcorr_%d" % k for k in range(8)])
            for t, row in zip(kt, kc):
                w.writerow([fmt(t)] + ["%.4g" % v for v in row])
    text = open(os.path.join(run_dir, "Run.out"), errors="replace").read()
    points = run_out_value(text, "Particles of simulation (initial)", int)
    nsteps = run_out_value(text, "Steps of simulation", int)
    runtime = run_out_value(text, "Simulation Runtime")
    version = re.search(r"DualSPHysics\S*\s+v([0-9.]+)", text)
    summary = {
        "code": "DualSPHysics",
        "version": version.group(1) if version else None,
        "points": points,
        "steps": nsteps,
        "wall_seconds": runtime,
        "particle_steps_per_second": (points * nsteps / runtime
                                      if points and nsteps and runtime else None),
        "simulated_seconds": times[-1] if times else None,
        "outputs": len(times),
        "total_runtime_seconds": run_out_value(text, "Total Runtime"),
        "runtime_per_physical_second": run_out_value(text, "Runtime per physical second"),
        "particles_excluded": run_out_value(text, "Excluded particles", int),
        "dp": run_out_value(text, "Dp="),
        "h": run_out_value(text, "KernelH="),
        "speed_of_sound": run_out_value(text, "Cs0="),
        "sensor_offset_h": SENSOR_OFFSET_H,
        "kclimit": KCLIMIT,
    }
    info = os.path.join(work, "run_info.json")
    if os.path.exists(info):
        summary.update(json.load(open(info)))
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
        f.write("\n")
    return summary


def dbc_gaps(partvtk, data, g, times, work, lib):
    """How far DBC walls hold the fluid off their boundary points, at the output nearest each
    of `times`: the median over dp x dp patches of the nearest fluid point's distance, in
    front of the box's face (within its y range, below its top) and over the floor (x
    from the gate to the far wall). Uses PartVTK's CSV of the fluid."""
    out = {}
    steps = part_steps(os.path.join(work, "out"))
    for t in times:
        part = int(round(t / 0.001))  # outputs every 1 ms
        if part not in steps:
            continue
        base = os.path.join(work, "gap", "Fluid")
        call([partvtk, "-dirin", data, "-first:%d" % part, "-last:%d" % part, "-savecsv", base,
              "-onlytype:-all,+fluid", "-vars:-all"], os.path.join(work, "gap.log"), lib=lib)
        path = "%s_%04d.csv" % (base, part)
        rows = read_rows(path)
        start = next(i for i, r in enumerate(rows) if r and r[0].lower().startswith("pos.x")) + 1
        pts = [(float(r[0]), float(r[1]), float(r[2])) for r in rows[start:] if len(r) > 2]
        dp, x, y, z = g["dp"], g["x"], g["y"], g["z"]
        front, floor = {}, {}
        for px, py, pz in pts:
            if y["box0"] <= py <= y["box1"] and pz <= z["box_top"] and px > x["box_front"]:
                key = (int(py / dp), int(pz / dp))
                front[key] = min(front.get(key, 9.0), px - x["box_front"])
            if x["gate"] <= px <= x["far"] - 4 * g["h"] and 4 * g["h"] <= py <= y["side1"] - 4 * g["h"]:
                key = (int(px / dp), int(py / dp))
                floor[key] = min(floor.get(key, 9.0), pz - z["floor"])
        med = lambda d: sorted(d.values())[len(d) // 2] if d else None
        near = lambda d: {k: v for k, v in d.items() if v < 4 * g["h"]}
        f, fl = med(near(front)), med(near(floor))
        out["%g" % t] = {"box_front_m": f, "box_front_h": f / g["h"] if f else None,
                         "floor_m": fl, "floor_h": fl / g["h"] if fl else None}
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    a = sub.add_parser("geometry")
    a.add_argument("--dp", type=float, required=True)
    a = sub.add_parser("case")
    a.add_argument("--dp", type=float, required=True)
    a.add_argument("--out", required=True)
    a.add_argument("--tmax", type=float, default=6.0)
    a = sub.add_parser("run")
    a.add_argument("--dp", type=float, required=True)
    a.add_argument("--dualsphysics", default="/tmp/dsph", help="the build's root (default /tmp/dsph)")
    a.add_argument("--exe"), a.add_argument("--gencase"), a.add_argument("--measuretool")
    a.add_argument("--tmax", type=float, default=6.0)
    a.add_argument("--threads", type=int, default=2)
    a.add_argument("--work", help="where the case and output go (default /tmp/dsph_s2/dpX_XX)")
    a.add_argument("--out", help="the run folder (default runs/dsph_s2_dpX_XX)")
    a.add_argument("--keep-parts", action="store_true", help="keep DualSPHysics's particle output")
    a = sub.add_parser("convert")
    a.add_argument("--work", required=True)
    a.add_argument("--out", required=True)
    args = p.parse_args()
    if args.command == "geometry":
        print(geometry_text(lattice(args.dp)))
    elif args.command == "case":
        write_case(lattice(args.dp), args.out, args.tmax)
    elif args.command == "run":
        run(args)
    else:
        print(json.dumps(convert(args.work, args.out), indent=2))


if __name__ == "__main__":
    main()
