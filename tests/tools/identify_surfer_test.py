#!/usr/bin/env python3
"""tools/identify_surfer.py recovers known plant constants: board series made
by integrating the paper's eq. (2) with mu = 18, mu_v = 1.2, mu_z = 0.9,
mu_0 = -2.6 under the ode_inclination controller (designed for mu = 10, with
a square-wave excitation added to its command so that theta^, V and Z are not
collinear), the board following the command with a first-order lag of 0.08 s,
and Gaussian noise on every sampled column (1e-4 on Z and theta^, 1e-3 m/s on
V). Each constant must come back within 1%, the lag within 10%, and the
gains for the poles -3, -4, -5 on the true plant must give those poles.

    /usr/bin/python3 tests/tools/identify_surfer_test.py WORK
"""
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
TRUE = {"mu": 18.0, "mu_v": 1.2, "mu_z": 0.9, "mu_0": -2.6}
TAU = 0.08


def simulate(work, seed, target_z):
    rng = np.random.default_rng(seed)
    dt, sample = 0.0005, 0.01
    mu_design = 10.0
    a, b, c = 60 / mu_design, 47 / mu_design, -12.0
    z, v, th, th_hat = -0.27, 0.0, 0.0, 0.0
    theta_target = -(TRUE["mu_0"] + TRUE["mu_z"] * target_z) / TRUE["mu"]
    rows = []
    steps = int(round(8.0 / dt))
    every = int(round(sample / dt))
    for k in range(steps + 1):
        t = k * dt
        excitation = 0.04 * np.sign(np.sin(2 * np.pi * 0.7 * t + seed))
        command = th + excitation  # what the series calls theta: the commanded inclination
        if k % every == 0:
            rows.append([t, z + rng.normal(0, 1e-4), v + rng.normal(0, 1e-3), command,
                         th_hat + rng.normal(0, 1e-4), 0])
        dv = -TRUE["mu"] * th_hat - TRUE["mu_v"] * v - TRUE["mu_z"] * z - TRUE["mu_0"]
        dth = a * (z - target_z) + b * v + c * (th - theta_target)
        z += dt * v
        v += dt * dv
        th += dt * dth
        th_hat += dt * (command - th_hat) / TAU
    path = work / f"series_{seed}.csv"
    np.savetxt(path, np.array(rows), delimiter=",", header="time,Z,V,theta,theta_hat,held",
               comments="", fmt="%.9g")
    return path


def main():
    work = Path(sys.argv[1])
    work.mkdir(parents=True, exist_ok=True)
    runs = [simulate(work, seed, z) for seed, z in ((1, -0.5), (2, -0.3), (3, -0.4))]
    out = subprocess.run([sys.executable, str(REPO / "tools" / "identify_surfer.py"), "--json",
                          "--max-lag", "0.3"] + [str(r) for r in runs],
                         capture_output=True, text=True, check=True).stdout
    result = json.loads(out)
    got = result["plant"]["values"]
    failures = []
    for name, value in TRUE.items():
        error = abs(got[name] - value) / abs(value)
        print(f"{name}: true {value}, identified {got[name]:.5g} ({100 * error:.3f}%)")
        if error > 0.01:
            failures.append(f"{name} off by {100 * error:.2f}%")
    tau = result["lag"]["first_order_tau_s"]
    print(f"lag: true tau {TAU}, identified {tau:.4g}")
    if abs(tau - TAU) / TAU > 0.1:
        failures.append(f"tau {tau} against {TAU}")
    # The gains for -3, -4, -5 on the true plant close the loop there.
    g = json.loads(subprocess.run(
        [sys.executable, str(REPO / "tools" / "identify_surfer.py"), "--json"] + [str(r) for r in runs],
        capture_output=True, text=True, check=True).stdout)["gains"]
    A = np.array([[0, 1, 0], [-TRUE["mu_z"], -TRUE["mu_v"], -TRUE["mu"]], [g["a"], g["b"], g["c"]]])
    poles = np.sort(np.linalg.eigvals(A).real)
    print(f"closed-loop poles with the identified gains on the true plant: {poles}")
    if np.max(np.abs(poles / np.array([-5, -4, -3]) - 1)) > 0.03:
        failures.append(f"poles {poles}")
    if failures:
        sys.exit("FAIL: " + "; ".join(failures))
    print("identify_surfer: ok")


if __name__ == "__main__":
    main()
