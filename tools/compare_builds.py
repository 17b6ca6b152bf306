#!/usr/bin/python3
"""Compares the speed of two or more builds of swell on one bench, interleaved.

The development machine is shared: its speed wanders by tens of per cent
within minutes, so a speed-up is only believable as a ratio of runs made
alternately, A B A B ..., in one session. This runs `swell bench` with each
build in turn and prints, per build, every run's particle-steps per second,
their median and best, the median share of each phase, and the ratio of each
build's median to the first build's.

    tools/compare_builds.py --build OLD/bin/swell --build build/bin/swell \\
        --threads 2 --runs 10 -- scenes/surfing/surfing.json \\
        --from R/final.checkpoint --steps 60 --warmup 10

A --build may carry options of its own after the executable, quoted as one
argument, to compare settings of one build (they go after the bench's own):

    tools/compare_builds.py --build build/bin/swell \
        --build "build/bin/swell --set /fluid/precision=single" -- SCENE ...

A build of an older commit for comparison: `git worktree add /tmp/old REV`,
then `cmake -S /tmp/old -B /tmp/old-build -G Ninja -DSWELL_BUILD_TESTS=OFF`
and `cmake --build /tmp/old-build` (each build finds its plugins by its own
absolute paths, so the two never mix).
"""
import argparse
import json
import os
import shlex
import statistics
import subprocess
import sys


def bench(build, threads, arguments):
    """One `swell bench --json` run: (particle-steps per second, {phase: share %},
    wall seconds per simulated second or None where the build does not report it)."""
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    binary, *own = shlex.split(build)
    done = subprocess.run([binary, "bench"] + arguments + own + ["--json"], env=env,
                          capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{binary} bench failed ({done.returncode}):\n{done.stderr.strip()}")
    report = json.loads(done.stdout)
    wall = report["wall_seconds"]
    shares = {phase: 100 * seconds / wall for phase, seconds in report["phase_seconds"].items()}
    return (report["particle_steps_per_second"], shares,
            report.get("wall_seconds_per_simulated_second"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", action="append", required=True,
                        help="a swell executable, with options of its own if quoted with it; "
                             "give two or more, the first is the reference")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--runs", type=int, default=6, help="runs of each build")
    parser.add_argument("bench", nargs=argparse.REMAINDER,
                        help="after --: the scene and the arguments of swell bench")
    args = parser.parse_args()
    arguments = args.bench[1:] if args.bench[:1] == ["--"] else args.bench
    if len(args.build) < 2 or not arguments:
        parser.error("give at least two --build and, after --, the bench's scene")

    speeds = {b: [] for b in args.build}
    shares = {b: {} for b in args.build}
    costs = {b: [] for b in args.build}  # wall s per simulated s: the CFL step changes it
    for _ in range(args.runs):
        for b in args.build:
            speed, phase_shares, cost = bench(b, args.threads, arguments)
            speeds[b].append(speed)
            if cost:
                costs[b].append(cost)
            for phase, share in phase_shares.items():
                shares[b].setdefault(phase, []).append(share)

    reference = statistics.median(speeds[args.build[0]])
    print(f"{args.runs} runs of each build, interleaved, {args.threads} threads: "
          f"swell bench {' '.join(arguments)}")
    for b in args.build:
        runs = sorted(speeds[b])
        median = statistics.median(runs)
        print(f"{b}\n  particle-steps/s: median {median:.3g}, best {runs[-1]:.3g}, "
              f"ratio of medians {median / reference:.3f}; runs {' '.join(f'{s:.3g}' for s in runs)}")
        if costs[b] and costs[args.build[0]]:
            cost = statistics.median(costs[b])
            print(f"  wall s per simulated s: median {cost:.4g}, "
                  f"speed-up per simulated second {statistics.median(costs[args.build[0]]) / cost:.2f}")
        typical = sorted(((statistics.median(v), p) for p, v in shares[b].items()), reverse=True)
        print("  phase shares (medians): " +
              ", ".join(f"{p} {s:.0f}%" for s, p in typical if s >= 1))


if __name__ == "__main__":
    main()
