#!/usr/bin/env python3
"""SPHERIC Test 2 at its coarse spacing (0.04 m), to t = 2 s, against the
experiment (Kleefsman et al. 2005): the first impact on the box and the
water's heights over the first two seconds.

    spheric_test2_coarse.py SWELL WORK

Bounds, from the run measured on 2026-12-22 (docs/results/validation.md,
the reference model at 0.04, its first two seconds) and margins for another
compiler or CPU, whose rounding makes a splashing flow diverge in detail but
not in these figures:
  - H1-H4 mean absolute error over [0, 2] s below 0.027 m (measured 0.0203);
  - the mean P1 over [1, 2] s within 25% of the measured 2.88 kPa (3.31,
    15% high);
  - P1's arrival within 0.04 s of the measured 0.394 s (0.403), and the
    front at H3 within 0.08 s of the measured 0.218 s (0.260: the front is
    late at this spacing, docs/results/validation.md says why);
  - P1's peak (5 ms mean) between 10 and 45 kPa (26.0, 2.4 times the
    measured 10.6: the overshoot of the impact at this spacing; walls by
    continuity gave 92 here, the bound catches a return to them).
"""
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "tools"))
import spheric_test2 as s2  # noqa: E402


def main():
    swell, work = sys.argv[1], sys.argv[2]
    run = os.path.join(work, "run")
    scene = os.path.join(REPO, "scenes", "spheric_test2", "spheric_test2_dx0_04.json")
    subprocess.run([swell, "run", scene, "--set", "/time/end=2", "--set", "/output/vtk=false",
                    "--set", "/output/final_checkpoint=false", "--out", run, "--quiet"],
                   check=True)
    t_ref, ref = s2.measured()
    t, s = s2.simulated(run)
    got, want = s2.figures(t, s), s2.figures(t_ref, ref)
    heights = [s2.mean_abs_error(t_ref, ref[h], t, s[h], 0.0, 2.0) for h in ("H1", "H2", "H3", "H4")]
    mean_height = sum(heights) / 4
    print("H1-H4 mean abs error %.4f m (%s)" % (mean_height, ", ".join("%.4f" % e for e in heights)))
    for key in ("P1_peak", "P1_arrival", "P1_mean_1_2", "H3_arrival"):
        print("%s: %.4g (experiment %.4g)" % (key, got[key], want[key]))
    failed = []
    if not mean_height < 0.027:
        failed.append("H1-H4 mean abs error %.4f m, expected below 0.027" % mean_height)
    if not abs(got["P1_mean_1_2"] / want["P1_mean_1_2"] - 1) < 0.25:
        failed.append("mean P1 over [1, 2] s %.0f Pa, expected within 25%% of %.0f" %
                      (got["P1_mean_1_2"], want["P1_mean_1_2"]))
    if not abs(got["P1_arrival"] - want["P1_arrival"]) < 0.04:
        failed.append("P1 arrives at %.3f s, expected within 0.04 s of %.3f" %
                      (got["P1_arrival"], want["P1_arrival"]))
    if not abs(got["H3_arrival"] - want["H3_arrival"]) < 0.08:
        failed.append("the front passes H3 at %.3f s, expected within 0.08 s of %.3f" %
                      (got["H3_arrival"], want["H3_arrival"]))
    if not 10e3 < got["P1_peak"] < 45e3:
        failed.append("P1's peak %.0f Pa, expected between 10 and 45 kPa" % got["P1_peak"])
    for f in failed:
        print("FAIL: " + f)
    if not failed:
        print("spheric_test2 coarse: ok")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
