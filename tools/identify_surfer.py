#!/usr/bin/env python3
"""Identify the surfer's plant from board series: the constants of the
paper's linearised model (eq. 2),

    dZ/dt = V,    dV/dt = -mu theta - mu_v V - mu_z Z - mu_0,

and the lag with which the board's observed inclination theta^ follows the
controller's commanded theta; then the gains that put the identified closed
loop's poles where asked.

    /usr/bin/python3 tools/identify_surfer.py RUN [RUN ...] [--poles -3 -4 -5] [--json]

Each RUN is a swell run folder with RUN/board.csv (columns time, Z, V,
theta, theta_hat, held; the ode_inclination controller writes them) or a
bare CSV file with those columns. Rows where the body is held are left out.

The fit is least squares on the model's integral over windows of --window
seconds (V(t + w) - V(t) against the integrals of theta^, V, Z and 1 over
[t, t + w], trapezoidal), not on a differentiated V: differences amplify the
sampling noise of V, integrals average it. The input is the board's own
inclination theta^, which is what the fluid acts on; theta is what the
controller asks for. Standard errors assume independent residuals, which
neighbouring windows are not, so the tool also reports them from a fit on
non-overlapping windows (honest but wider): quote those.

The lag: the pure delay d that minimises the squared difference between
theta^(t) and theta(t - d) (searched on the samples up to --max-lag), and the
time constant tau of a first-order lag d theta^/dt = (theta - theta^)/tau
fitted the same way as the plant (integral form).

Gains: the ode_inclination controller d theta/dt = a (Z - Z~) + b (V - V~)
+ c (theta - theta~) closes the loop on the identified plant with the
characteristic polynomial s^3 + (mu_v - c) s^2 + (mu b - c mu_v + mu_z) s +
(mu a - c mu_z); matching it to the asked poles gives c, b and a (with
mu_v = mu_z = 0 and poles -3, -4, -5: a = 60/mu, b = 47/mu, c = -12, the
paper's). The equilibrium inclination at each Z~, theta_eq = -(mu_0 + mu_z
Z~)/mu, is the theta~ that would hold the board there with no offset.
Uses only Debian's python3-numpy.
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

NAMES = ["mu", "mu_v", "mu_z", "mu_0"]


def read_series(path):
    path = Path(path)
    csv = path / "board.csv" if path.is_dir() else path
    with open(csv) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    cols = {n: data[:, i] for i, n in enumerate(header)}
    missing = [n for n in ("time", "Z", "V", "theta", "theta_hat") if n not in cols]
    if missing:
        sys.exit(f"identify_surfer.py: {csv}: no column {', '.join(missing)}; expected a board "
                 "series written by the ode_inclination controller")
    keep = cols["held"] == 0 if "held" in cols else np.ones(len(data), bool)
    return {n: v[keep] for n, v in cols.items()}


def cumulative(t, y):
    """The trapezoidal integral of y from t[0] to each t."""
    return np.concatenate([[0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(t))])


def windows(series, window, step_of):
    """Rows (delta V, integrals of -theta^, -V, -Z, -1) over windows of
    `window` seconds, starting every `step_of(n)` samples."""
    rows, rhs = [], []
    for s in series:
        t = s["time"]
        if len(t) < 3:
            continue
        dt = float(np.median(np.diff(t)))
        n = max(1, int(round(window / dt)))
        ints = [cumulative(t, -s["theta_hat"]), cumulative(t, -s["V"]), cumulative(t, -s["Z"]),
                cumulative(t, -np.ones_like(t))]
        for k in range(0, len(t) - n, step_of(n)):
            rows.append([c[k + n] - c[k] for c in ints])
            rhs.append(s["V"][k + n] - s["V"][k])
    return np.array(rows), np.array(rhs)


def least_squares(X, y):
    coef, *_ = np.linalg.lstsq(X, y, rcond=None)
    residual = y - X @ coef
    dof = max(1, len(y) - X.shape[1])
    sigma2 = float(residual @ residual) / dof
    cov = sigma2 * np.linalg.pinv(X.T @ X)
    total = float(((y - y.mean()) ** 2).sum())
    r2 = 1 - float(residual @ residual) / total if total > 0 else float("nan")
    return coef, np.sqrt(np.diag(cov)), r2, float(np.sqrt(sigma2))


def fit_plant(series, window):
    X, y = windows(series, window, lambda n: 1)
    if len(y) < 8:
        sys.exit("identify_surfer.py: too few samples after release to fit four constants")
    coef, se, r2, rms = least_squares(X, y)
    Xi, yi = windows(series, window, lambda n: n)  # non-overlapping: independent enough
    se_honest = least_squares(Xi, yi)[1] if len(yi) > 8 else se * np.nan
    return {"values": dict(zip(NAMES, map(float, coef))),
            "standard_errors": dict(zip(NAMES, map(float, se))),
            "standard_errors_independent_windows": dict(zip(NAMES, map(float, se_honest))),
            "r2": r2, "residual_rms_delta_v": rms, "windows": int(len(y)), "window_s": window}


def fit_lag(series, max_lag):
    """Pure delay d (s) and first-order time constant tau (s)."""
    best = None
    for s in series:
        t, th, obs = s["time"], s["theta"], s["theta_hat"]
        dt = float(np.median(np.diff(t)))
        errs = []
        for k in range(0, int(round(max_lag / dt)) + 1):
            e = obs[k:] - th[:len(th) - k]
            errs.append(float(np.mean(e * e)) if len(e) else np.inf)
        errs = np.array(errs)
        best = errs if best is None else best[:len(errs)] + errs[:len(best)]
    dt = float(np.median(np.diff(series[0]["time"])))
    delay = float(np.argmin(best)) * dt
    # First order: theta^(t+w) - theta^(t) = (1/tau) * integral of (theta - theta^).
    # And with a static gain and offset, d theta^/dt = (g theta + theta_0 - theta^)/tau:
    # g < 1 says the feet cannot bring the board all the way to the command.
    X, X3, y = [], [], []
    for s in series:
        t = s["time"]
        n = max(1, int(round(0.02 / dt)))
        c = cumulative(t, s["theta"] - s["theta_hat"])
        c_th, c_obs = cumulative(t, s["theta"]), cumulative(t, s["theta_hat"])
        for k in range(len(t) - n):
            X.append([c[k + n] - c[k]])
            X3.append([c_th[k + n] - c_th[k], -(c_obs[k + n] - c_obs[k]), t[k + n] - t[k]])
            y.append(s["theta_hat"][k + n] - s["theta_hat"][k])
    inv_tau = float(np.linalg.lstsq(np.array(X), np.array(y), rcond=None)[0][0]) if X else np.nan
    g_over_tau, inv_tau3, off_over_tau = (np.linalg.lstsq(np.array(X3), np.array(y), rcond=None)[0]
                                          if X3 else (np.nan,) * 3)
    return {"delay_s": delay, "first_order_tau_s": 1.0 / inv_tau if inv_tau else float("inf"),
            "with_gain": {"tau_s": float(1 / inv_tau3), "gain": float(g_over_tau / inv_tau3),
                          "offset_rad": float(off_over_tau / inv_tau3)}}


def lag_compensated_gains(plant, tau, poles):
    """a, b, c, d, k_i of the lag_compensated_inclination controller: the five
    poles of the loop with the first-order lag tau and the integral on theta~
    (the same formula as the plugin's place_poles)."""
    r = np.real(np.poly(poles))
    mu, mu_v, mu_z = plant["mu"], plant["mu_v"], plant["mu_z"]
    k = 1 / tau
    e1 = r[1] - mu_v
    e0 = r[2] - mu_z - e1 * mu_v
    b = (r[3] - e1 * mu_z - e0 * mu_v) / (mu * k)
    a = (r[4] - e0 * mu_z) / (mu * k)
    c = k - e1
    d = -e0 / k - c
    return {"a": float(a), "b": float(b), "c": float(c), "d": float(d),
            "k_i": float(r[5] / (e0 * mu)), "poles": [float(p) for p in poles], "lag_time": tau}


def gains(plant, poles):
    """a, b, c of the ode_inclination controller for the asked closed-loop poles."""
    k2, k1, k0 = np.real(np.poly(poles))[1:]
    mu, mu_v, mu_z = plant["mu"], plant["mu_v"], plant["mu_z"]
    c = mu_v - k2
    b = (k1 + c * mu_v - mu_z) / mu
    a = (k0 + c * mu_z) / mu
    return {"a": float(a), "b": float(b), "c": float(c), "poles": [float(p) for p in poles]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--window", type=float, default=0.05, help="integration window, s")
    parser.add_argument("--max-lag", type=float, default=0.3, help="longest delay searched, s")
    parser.add_argument("--poles", type=float, nargs=3, default=[-3.0, -4.0, -5.0])
    parser.add_argument("--lag-poles", type=float, nargs=5, default=[-2.0, -3.0, -4.0, -5.0, -8.0],
                        help="the five poles for lag_compensated_inclination's gains")
    parser.add_argument("--targets", type=float, nargs="*", default=[-0.6, -0.5, -0.4, -0.3, -0.2],
                        help="Z~ at which to give the equilibrium theta")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args()

    series = [read_series(r) for r in args.runs]
    plant = fit_plant(series, args.window)
    lag = fit_lag(series, args.max_lag)
    v = plant["values"]
    result = {"runs": args.runs, "plant": plant, "lag": lag,
              "gains": gains(v, args.poles),
              "lag_compensated_gains": lag_compensated_gains(v, lag["first_order_tau_s"],
                                                             args.lag_poles),
              "equilibrium_theta": {f"{z:g}": -(v["mu_0"] + v["mu_z"] * z) / v["mu"]
                                    for z in args.targets}}
    if args.json:
        print(json.dumps(result, indent=1))
        return
    print(f"plant from {len(series)} run(s), {plant['windows']} windows of {args.window:g} s:")
    for n in NAMES:
        print(f"  {n:5s} = {v[n]: .5g}  +- {plant['standard_errors_independent_windows'][n]:.2g}"
              f" (1 s.e., independent windows; {plant['standard_errors'][n]:.2g} from all)")
    print(f"  R^2 = {plant['r2']:.4f}, residual rms of delta V = {plant['residual_rms_delta_v']:.3g} m/s")
    print(f"lag of theta^ behind theta: delay {lag['delay_s']:.3g} s, first-order tau "
          f"{lag['first_order_tau_s']:.3g} s")
    w = lag["with_gain"]
    print(f"  with a gain: d theta^/dt = ({w['gain']:.3g} theta + {w['offset_rad']:.3g} - theta^) / "
          f"{w['tau_s']:.3g} s")
    g = result["gains"]
    print(f"gains for poles {g['poles']}: a = {g['a']:.4g}, b = {g['b']:.4g}, c = {g['c']:.4g}")
    g = result["lag_compensated_gains"]
    print(f"lag_compensated_inclination for poles {g['poles']}, lag_time {g['lag_time']:.3g}: "
          f"a = {g['a']:.4g}, b = {g['b']:.4g}, c = {g['c']:.4g}, d = {g['d']:.4g}, "
          f"k_i = {g['k_i']:.4g}")
    print("equilibrium theta at Z~: " + ", ".join(
        f"{z}: {t:.3f}" for z, t in result["equilibrium_theta"].items()))


if __name__ == "__main__":
    main()
