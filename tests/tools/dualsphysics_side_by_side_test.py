#!/usr/bin/env python3
"""tools/dualsphysics_side_by_side.py against stand-ins whose numbers are known:
a DualSPHysics that prints its log's four lines, a GenCase that writes the
case, a swell whose bench reports fixed speeds. The ratios it prints must be
those numbers' (per step: particle-steps per second; per simulated second:
wall seconds per simulated second), the definition must carry the case's
settings (dp 0.012, no density diffusion, the cubic spline, artificial
viscosity 0.1), and under swell's CFL step swell must take DualSPHysics's
number of steps.

    /usr/bin/python3 tests/tools/dualsphysics_side_by_side_test.py WORK
"""
import re
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
TOOL = REPO / "tools" / "dualsphysics_side_by_side.py"

DEFINITION = """<case><casedef><geometry><definition dp="0.01"/></geometry></casedef><execution>
<parameters>
<parameter key="DensityDT" value="2"/><parameter key="Kernel" value="2"/>
<parameter key="ViscoTreatment" value="1"/><parameter key="Visco" value="0.05"/>
<parameter key="TimeMax" value="1.5"/><parameter key="TimeOut" value="0.01"/>
</parameters></execution></case>
"""
# 68,885 points, 163 steps in 10 s of which each simulated second costs 500 s.
DUALSPHYSICS = """#!/bin/sh
echo "Particles of simulation (initial): 68,885"
echo "Simulation Runtime...............: 10.0 sec."
echo "Runtime per physical second......: 500.0 sec."
echo "Steps of simulation..............: 163"
"""
GENCASE = """#!/bin/sh
mkdir -p "$(dirname "$2")" && touch "$2.bi4" "$2.xml"
"""
# 69,310 points at 2e6 particle-steps/s and a mean step of 1.25e-4 s; it
# notes the steps it was asked for.
SWELL = """#!/usr/bin/python3
import json, sys
a = sys.argv
steps = int(a[a.index("--steps") + 1])
open(__file__ + ".steps", "a").write(f"{steps}\\n")
print(json.dumps({"mean_points": 69310, "particle_steps_per_second": 2e6, "mean_time_step": 1.25e-4,
                  "wall_seconds": 69310 * steps / 2e6, "steps": steps}))
"""


def executable(path, text):
    path.write_text(text)
    path.chmod(0o755)
    return path


def run(work, *extra):
    done = subprocess.run(
        [sys.executable, TOOL, "--dualsphysics", work / "DualSPHysics5.4CPU_linux64",
         "--gencase", work / "GenCase_linux64", "--definition", work / "CaseDambreak_Def.xml",
         "--swell", work / "swell", "--workdir", work / "case_work", "--runs", "2",
         "--time", "0.02", *extra], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    return done.stdout


def ratio(text, what):
    return float(re.search(rf"{what}:\s+([0-9.]+)", text).group(1))


def main():
    work = Path(sys.argv[1])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    (work / "CaseDambreak_Def.xml").write_text(DEFINITION)
    executable(work / "DualSPHysics5.4CPU_linux64", DUALSPHYSICS)
    executable(work / "GenCase_linux64", GENCASE)
    swell = executable(work / "swell", SWELL)

    out = run(work)
    assert abs(ratio(out, "per step") - 2e6 / (68885 * 163 / 10.0)) < 0.01, out
    assert abs(ratio(out, "per simulated second") - 500.0 / (69310 / 2e6 / 1.25e-4)) < 0.01, out
    patched = (work / "case_work" / "CaseDambreak_Def.xml").read_text()
    for key, value in [("DensityDT", "0"), ("Kernel", "1"), ("Visco", "0.1"), ("TimeOut", "10.0")]:
        assert f'key="{key}" value="{value}"' in patched, (key, patched)
    assert 'dp="0.012"' in patched, patched
    # Fixed step: 0.02 s of the scene's 1e-4 s.
    assert swell.with_name("swell.steps").read_text().split() == ["200", "200"]

    swell.with_name("swell.steps").unlink()
    run(work, "--swell-set", "/time/step_rule=cfl", "--swell-set", "/time/step=0.001")
    assert swell.with_name("swell.steps").read_text().split() == ["163", "163"]
    print("dualsphysics_side_by_side: ok")


if __name__ == "__main__":
    main()
