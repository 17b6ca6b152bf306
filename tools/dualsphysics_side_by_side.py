#!/usr/bin/env python3
"""Time swell against DualSPHysics 5.4 (CPU) on the dam break with an obstacle.

    tools/dualsphysics_side_by_side.py --dualsphysics /tmp/dsph --swell build/bin/swell \\
        [--runs N] [--threads 2] [--time T] [--swell-step DT] [--swell-set KEY=VALUE ...]

    # both on the CFL rule (swell then takes DualSPHysics's number of steps):
    tools/dualsphysics_side_by_side.py ... --swell-set /time/step_rule=cfl --swell-set /time/step=0.001

Runs alternate: one DualSPHysics run of T simulated seconds from the start
state, then one `swell bench scenes/dam_break_obstacle/dam_break_obstacle.json
--steps S --warmup 5 --json --threads N` with S = T / swell's step, N times.
For each code: points, particle-steps per wall second, mean time step and wall
seconds per simulated second (DualSPHysics's "Simulation Runtime", which leaves
out its set-up), then the medians and how many times faster swell is, per step
(particle-steps/s) and per simulated second (DualSPHysics's cost / swell's).

The case: DualSPHysics's examples/main/01_DamBreak/CaseDambreak_Def.xml with
dp = 0.012, DensityDT 0, cubic spline, artificial viscosity 0.1, CFL 0.2 and
its variable step, Verlet (the example's), TimeMax 0.1, TimeOut 10 s; the run
adds -cpu -ompthreads:N -cubic -viscoart:0.1 -ddt:none -tmax:T -tout:10
-sv:none (-tmax overrides TimeMax, so one case serves every T). GenCase gives
68,885 points (22,135 wall, 46,750 fluid). The case is generated once into
--workdir and reused while the patched definition is unchanged.

How the DualSPHysics build was made (2 cores, Debian 12, g++ 12.2):

    # github:DualSPHysics/DualSPHysics at ef3721a (it prints v5.4.355); the mirror lacks
    # bin/linux/GenCase_linux64 (5.4.354) and libChronoEngine.so, so Chrono is
    # off and GenCase is the newest one the mirror holds, v5.0.229 (1dfd0cd).
    G=<the fetched git dir>; mkdir -p /tmp/dsph/gencase50
    git --git-dir=$G archive -o /tmp/dsph.tar HEAD -- src/source \\
        src/lib/linux_gcc/libjwavegen_64.a src/lib/linux_gcc/libdsphchrono.so \\
        bin/linux/DsphConfig.xml bin/linux/libdsphchrono.so examples/main/01_DamBreak
    tar -xf /tmp/dsph.tar -C /tmp/dsph
    git --git-dir=$G show 1dfd0cd:bin/linux/GenCase_linux64 > /tmp/dsph/gencase50/GenCase_linux64
    chmod +x /tmp/dsph/gencase50/GenCase_linux64
    cd /tmp/dsph/src/source && nice -n 10 make -f Makefile_cpu -j2 \\
        COMPILE_CHRONO=NO USE_NATIVE_CPU_OPTIMIZATIONS=YES
    # -> /tmp/dsph/bin/linux/DualSPHysics5.4CPU_linux64 (-O3 -ffast-math -march=native)

To make the case by hand (what this script does):
    GenCase_linux64 CaseDambreak_Def out/CaseDambreak    # the patched Def above
    DualSPHysics5.4CPU_linux64 out/CaseDambreak out/run -cpu -ompthreads:2 ...
"""
import argparse, glob, json, os, re, shutil, statistics, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = os.path.join(ROOT, "scenes/dam_break_obstacle/dam_break_obstacle.json")
DP, VISCO, TMAX, TOUT = 0.012, 0.1, 0.1, 10.0


def find(paths, what):
    for p in paths:
        for hit in sorted(glob.glob(p)):
            if os.path.isfile(hit) and os.access(hit, os.X_OK if what != "def" else os.R_OK):
                return os.path.abspath(hit)
    sys.exit(f"no {what} found; looked at: " + ", ".join(paths))


def locate(args):
    d = args.dualsphysics
    if os.path.isfile(d):
        exe = os.path.abspath(d)
        top = os.path.dirname(os.path.dirname(os.path.dirname(exe)))  # bin/linux/exe -> root
    else:
        exe = find([f"{d}/bin/linux/DualSPHysics*CPU_linux64", f"{d}/DualSPHysics*CPU_linux64"],
                   "DualSPHysics CPU executable")
        top = d
    here = os.path.dirname(exe)
    gencase = args.gencase or find([f"{here}/GenCase*_linux64", f"{top}/bin/linux/GenCase_linux64",
                                    f"{top}/gencase*/GenCase_linux64"], "GenCase")
    definition = args.definition or find(
        [f"{top}/examples/main/01_DamBreak/CaseDambreak_Def.xml"], "def")
    return exe, gencase, definition


def patched_definition(path):
    text = open(path).read()
    text, n = re.subn(r'(<definition dp=")[^"]*"', rf'\g<1>{DP}"', text)
    assert n == 1, "no <definition dp=...> in " + path
    for key, value in [("DensityDT", 0), ("Kernel", 1), ("ViscoTreatment", 1), ("Visco", VISCO),
                       ("TimeMax", TMAX), ("TimeOut", TOUT)]:
        text, n = re.subn(rf'(<parameter key="{key}" value=")[^"]*"', rf'\g<1>{value}"', text)
        assert n == 1, f"no parameter {key} in {path}"
    return text


def make_case(gencase, definition, workdir):
    """GenCase once per definition; returns the case's path (without .xml/.bi4)."""
    os.makedirs(workdir, exist_ok=True)
    text = patched_definition(definition)
    def_path, case = os.path.join(workdir, "CaseDambreak_Def.xml"), os.path.join(workdir, "case", "CaseDambreak")
    if os.path.exists(case + ".bi4") and os.path.exists(def_path) and open(def_path).read() == text:
        return case
    open(def_path, "w").write(text)
    env = dict(os.environ, LD_LIBRARY_PATH=os.path.dirname(gencase))
    out = subprocess.run([gencase, def_path[:-4], case], cwd=workdir, env=env, capture_output=True, text=True)
    if out.returncode != 0 or not os.path.exists(case + ".bi4"):
        sys.exit("GenCase failed:\n" + out.stdout[-3000:] + out.stderr[-3000:])
    return case


def log_value(text, label, cast=float):
    m = re.search(re.escape(label) + r"\.*:\s*([-0-9.,eE+]+)", text)
    if not m:
        raise RuntimeError(f"'{label}' not in DualSPHysics's output:\n{text[-3000:]}")
    return cast(m.group(1).replace(",", ""))


def run_dualsphysics(exe, case, workdir, threads, tmax):
    outdir = tempfile.mkdtemp(prefix="run_", dir=workdir)
    cmd = [exe, case, outdir, "-cpu", f"-ompthreads:{threads}", "-cubic", f"-viscoart:{VISCO}",
           "-ddt:none", f"-tmax:{tmax}", f"-tout:{TOUT}", "-sv:none"]
    env = dict(os.environ, LD_LIBRARY_PATH=os.path.dirname(exe), OMP_NUM_THREADS=str(threads))
    out = subprocess.run(cmd, env=env, capture_output=True, text=True)
    shutil.rmtree(outdir, ignore_errors=True)
    text = out.stdout + out.stderr
    if out.returncode != 0:
        sys.exit("DualSPHysics failed:\n" + text[-3000:])
    points = log_value(text, "Particles of simulation (initial)", int)
    steps = log_value(text, "Steps of simulation", int)
    wall = log_value(text, "Simulation Runtime")           # without set-up
    simulated = wall / log_value(text, "Runtime per physical second")
    return {"points": points, "pps": points * steps / wall, "dt": simulated / steps,
            "cost": wall / simulated, "steps": steps, "wall": wall}


def run_swell(swell, threads, steps, warmup, sets, nominal_dt):
    cmd = [swell, "bench", SCENE, "--steps", str(steps), "--warmup", str(warmup), "--json",
           "--threads", str(threads)]
    for s in sets:
        cmd += ["--set", s]
    out = subprocess.run(cmd, cwd=ROOT, env=dict(os.environ, OMP_NUM_THREADS=str(threads)),
                         capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit("swell bench failed:\n" + out.stdout[-3000:] + out.stderr[-3000:])
    r = json.loads(out.stdout[out.stdout.index("{"):])
    dt = r.get("mean_time_step") or nominal_dt             # older builds: the scene's step
    return {"points": r["mean_points"], "pps": r["particle_steps_per_second"], "dt": dt,
            "cost": r["wall_seconds"] / (r["steps"] * dt), "steps": r["steps"],
            "wall": r["wall_seconds"]}


def swell_step(args):
    for s in args.swell_set:
        key, _, value = s.partition("=")
        if key.strip() == "/time/step":
            return float(value)
    if args.swell_step:
        return args.swell_step
    return float(json.load(open(SCENE))["time"]["step"])


def row(name, r):
    return (f"{name:<13} {r['points']:>8.0f} {r['steps']:>7d} {r['wall']:>8.2f} "
            f"{r['pps']:>11.3e} {r['dt']:>10.3e} {r['cost']:>10.1f}")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--dualsphysics", required=True, help="its root folder or CPU executable")
    p.add_argument("--swell", required=True, help="the swell executable")
    p.add_argument("--runs", type=int, default=3)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--time", type=float, default=0.05, help="simulated seconds a run (default 0.05)")
    p.add_argument("--swell-step", type=float, help="swell's step if its bench JSON does not say")
    p.add_argument("--swell-steps", type=int, help="steps a swell run (default: time / step)")
    p.add_argument("--swell-set", action="append", default=[], metavar="KEY=VALUE",
                   help="passed to swell bench as --set KEY=VALUE")
    p.add_argument("--warmup", type=int, default=5, help="swell's unmeasured steps (default 5)")
    p.add_argument("--gencase", help="GenCase executable (default: found near DualSPHysics)")
    p.add_argument("--definition", help="CaseDambreak_Def.xml (default: DualSPHysics's example)")
    p.add_argument("--workdir", default=os.path.join(tempfile.gettempdir(), "dsph_side_by_side"),
                   help="where the case is generated and reused")
    args = p.parse_args()

    exe, gencase, definition = locate(args)
    case = make_case(gencase, definition, args.workdir)
    dt = swell_step(args)
    # Under swell's CFL step its /time/step is only a ceiling: without
    # --swell-steps, swell takes as many steps as DualSPHysics's first run
    # (the same rule on the same start gives the same steps).
    cfl = any(s.replace(" ", "") in ("/time/step_rule=cfl", '/time/step_rule="cfl"')
              for s in args.swell_set)
    steps = args.swell_steps or (None if cfl else max(1, round(args.time / dt)))
    print(f"DualSPHysics: {exe}\nGenCase:      {gencase}\ncase:         {case}")
    print(f"swell:        {args.swell} bench ... --steps {steps or 'as DualSPHysics'} "
          f"--warmup {args.warmup}" + "".join(f" --set {s}" for s in args.swell_set))
    print(f"{args.runs} runs each, alternating, {args.threads} threads, {args.time} simulated s a run"
          f" (load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores)\n")
    print(f"{'run':<13} {'points':>8} {'steps':>7} {'wall s':>8} {'p-steps/s':>11} "
          f"{'mean dt s':>10} {'wall s/sim s':>10}")
    results = {"DualSPHysics": [], "swell": []}
    for k in range(args.runs):
        for name in results:
            if name == "DualSPHysics":
                r = run_dualsphysics(exe, case, args.workdir, args.threads, args.time)
                steps = steps or r["steps"]
            else:
                r = run_swell(args.swell, args.threads, steps, args.warmup, args.swell_set, dt)
            results[name].append(r)
            print(row(f"{name[:5]} {k + 1}", r), flush=True)
    med = {name: {key: statistics.median(r[key] for r in rs) for key in rs[0]}
           for name, rs in results.items()}
    print(f"\n(load average now {os.getloadavg()[0]:.1f})")
    for name in results:
        med[name]["steps"] = round(med[name]["steps"])
        print(row(f"{name[:5]} median", med[name]))
    d, s = med["DualSPHysics"], med["swell"]
    print(f"\nswell / DualSPHysics, medians (over 1 = swell faster):")
    print(f"  per step:             {s['pps'] / d['pps']:.2f}  (particle-steps per second)")
    print(f"  per simulated second: {d['cost'] / s['cost']:.2f}  "
          f"(DualSPHysics's wall s per simulated s / swell's; points {s['points']:.0f} vs {d['points']:.0f},"
          f" mean dt {s['dt']:.3g} vs {d['dt']:.3g} s)")


if __name__ == "__main__":
    main()
