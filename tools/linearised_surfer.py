#!/usr/bin/env python3
"""The paper's linearised surfer model (eq. 2) under the ODE control (eq. 1):

    Z' = V
    V' = -mu_actual theta - mu_v V - mu_z Z - mu_0
    theta' = a (Z - Z~) + b V + c (theta - theta~),   a = 60/mu, b = 47/mu, c = -12

Prints the closed-loop eigenvalues for each controller mu against mu_actual and
plots Z, V and theta over time for several mu (the paper's Figure 1b: Z~ = -0.5,
mu_actual = 20, theta~ = 0). With mu = mu_actual the eigenvalues are exactly
-3, -4, -5 (the poles the gains were chosen for).

    /usr/bin/python3 tools/linearised_surfer.py --out docs/figures/linearised_surfer.png
    /usr/bin/python3 tools/linearised_surfer.py --check      # exit 1 unless mu = mu_actual gives -3, -4, -5

Uses only Debian's python3-numpy and python3-matplotlib.
"""
import argparse
import sys

import numpy as np


def gains(mu, poles=(-3.0, -4.0, -5.0)):
    """a, b, c such that the characteristic polynomial -l^3 + c l^2 - b mu l - a mu
    (eq. 3) has the given roots: -(l - p1)(l - p2)(l - p3)."""
    p1, p2, p3 = poles
    # -(l^3 - s1 l^2 + s2 l - s3) with s1 = p1 + p2 + p3, s2 = p1p2 + p1p3 + p2p3, s3 = p1p2p3
    s1, s2, s3 = p1 + p2 + p3, p1 * p2 + p1 * p3 + p2 * p3, p1 * p2 * p3
    c = s1
    b = s2 / mu
    a = -s3 / mu
    return a, b, c


def system_matrix(mu, mu_actual, mu_v=0.0, mu_z=0.0):
    a, b, c = gains(mu)
    return np.array([[0.0, 1.0, 0.0], [-mu_z, -mu_v, -mu_actual], [a, b, c]])


def simulate(mu, mu_actual, z_target=-0.5, theta_target=0.0, mu_0=0.0, t_end=5.0, dt=1e-3, state0=(0.0, 0.0, 0.0)):
    """Classical RK4 of the affine system xi' = A xi + zeta."""
    A = system_matrix(mu, mu_actual)
    a, b, c = gains(mu)
    zeta = np.array([0.0, -mu_0, -a * z_target - c * theta_target])
    f = lambda x: A @ x + zeta
    x = np.array(state0, dtype=float)
    times = np.arange(0.0, t_end + dt / 2, dt)
    out = np.empty((len(times), 3))
    for k, _ in enumerate(times):
        out[k] = x
        k1 = f(x)
        k2 = f(x + dt / 2 * k1)
        k3 = f(x + dt / 2 * k2)
        k4 = f(x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return times, out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--mu-actual", type=float, default=20.0)
    parser.add_argument("--mu", type=float, nargs="+", default=[1, 2, 5, 10, 20, 50])
    parser.add_argument("--out", help="PNG or SVG of Z, V, theta against time")
    parser.add_argument("--check", action="store_true", help="assert the eigenvalues for mu = mu_actual")
    args = parser.parse_args()

    print(f"closed-loop eigenvalues, mu_actual = {args.mu_actual:g}")
    for mu in args.mu:
        ev = np.sort_complex(np.linalg.eigvals(system_matrix(mu, args.mu_actual)))
        print(f"  mu = {mu:6g}: " + ", ".join(f"{e.real:+.6f}{e.imag:+.6f}i" for e in ev))
    if args.check:
        ev = np.sort(np.linalg.eigvals(system_matrix(args.mu_actual, args.mu_actual)).real)
        ok = np.allclose(ev, [-5.0, -4.0, -3.0], atol=1e-9)
        print("check: mu = mu_actual gives", ev, "ok" if ok else "WRONG")
        if not ok:
            sys.exit(1)
    if args.out:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
        for mu in args.mu:
            t, x = simulate(mu, args.mu_actual)
            for k, ax in enumerate(axes):
                ax.plot(t, x[:, k], label=f"mu = {mu:g}")
        for ax, name in zip(axes, ["Z", "V", "theta"]):
            ax.set_ylabel(name)
            ax.grid(alpha=0.3)
        axes[0].axhline(-0.5, color="k", lw=0.8, ls=":")
        axes[0].legend(ncol=3, fontsize=8)
        axes[-1].set_xlabel("t [s]")
        fig.suptitle(f"Linearised surfer under ODE control, mu_actual = {args.mu_actual:g}, Z~ = -0.5")
        fig.tight_layout()
        fig.savefig(args.out, dpi=120)
        print("wrote", args.out)


if __name__ == "__main__":
    main()
