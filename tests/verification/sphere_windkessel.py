#!/usr/bin/env python3
"""3D-0D coupling against a closed form: a thick-walled sphere of incompressible neo-Hookean
tissue (W = mu/2 (I1 - 3), inner radius A, outer B) filled through a two-element Windkessel
from a reservoir at p_ref (configs/benchmarks/sphere_windkessel.yaml, the octant with symmetry
planes).

The sphere's pressure-volume relation is known in closed form (e.g. Ogden, Non-linear Elastic
Deformations, 1984, sec. 5.3.2; Holzapfel, Nonlinear Solid Mechanics, 2000, ex. 8.4 for the
cylinder): with the inner radius a, r^3 = R^3 + a^3 - A^3, the hoop stretch l = r/R and
sigma_tt - sigma_rr = mu (l^2 - l^-4),
    p(a) = int_a^b 2 mu (l^2 - l^-4) / r dr,   b^3 = B^3 + a^3 - A^3,
and the octant's cavity volume is V = pi a^3 / 6. The Windkessel C dp/dt + dV/dt = (p_ref - p)/R
with p = p(V) is one ODE in the content m = C p(V) + V:
    dm/dt = (p_ref - p(V(m))) / R,   m(0) = V_0 (p(0) = 0),
solved here with scipy's Radau to rtol 1e-12 (V(m) by root finding). poroheart's p and V are
compared with it at every step (the relative error, max over t, against max p and V_0): it must
be <= 1e-3 on the finest mesh. The same ODE stepped with poroheart's theta and dt (the
trapezoidal rule on m) separates the time error from the space error; the space error must fall
with h. tools/bench/sphere_windkessel.py runs the work-precision study over h and dt.

  sphere_windkessel.py EXE OUTDIR ROOT [h ...]
"""
import csv
import json
import math
import os
import subprocess
import sys

import numpy as np
from scipy.integrate import quad, solve_ivp
from scipy.optimize import brentq

from checks import report

MU, A, B = 10.0, 10.0, 15.0
R, C, P_REF = 1.0e-3, 100.0, 3.0
T_END, DT, THETA = 1.0, 0.01, 0.5  # the config has dt 0.02; the test runs with 0.01
V0 = math.pi * A ** 3 / 6


def pressure(a):
    """The inner pressure (kPa) that holds the sphere at inner radius a (mm)."""
    b = (B ** 3 + a ** 3 - A ** 3) ** (1 / 3)

    def integrand(r):
        l = r / (r ** 3 - a ** 3 + A ** 3) ** (1 / 3)
        return 2 * MU * (l ** 2 - l ** -4) / r

    return quad(integrand, a, b, epsabs=1e-14, epsrel=1e-13)[0]


def p_of_v(v):
    return pressure((6 * v / math.pi) ** (1 / 3))


def v_of_m(m):
    """The volume V with C p(V) + V = m (monotone in V on the branch used here)."""
    return brentq(lambda v: C * p_of_v(v) + v - m, V0, m, xtol=1e-13, rtol=1e-15)


def rate(m):
    v = V0 if m <= V0 else v_of_m(m)
    return (P_REF - p_of_v(v)) / R


def exact(times):
    sol = solve_ivp(lambda t, m: [rate(m[0])], (0, T_END), [V0], method="Radau", rtol=1e-12, atol=1e-10,
                    dense_output=True)
    vs = [V0 if t == 0 else v_of_m(sol.sol(t)[0]) for t in times]
    return np.array([p_of_v(v) for v in vs]), np.array(vs)


def theta_steps(times):
    """The same ODE with the theta rule (THETA) on m and poroheart's steps."""
    m, out = V0, [V0]
    for t0, t1 in zip(times[:-1], times[1:]):
        f0, dt = rate(m), t1 - t0
        m = brentq(lambda x: x - m - dt * (THETA * rate(x) + (1 - THETA) * f0), m, m + 2 * dt * abs(f0) + 1e-9,
                   xtol=1e-12)
        out.append(m)
    vs = [V0 if x <= V0 else v_of_m(x) for x in out]
    return np.array([p_of_v(v) for v in vs]), np.array(vs)


def run(exe, out, root, h, dt=DT):
    """Runs the config at mesh size h and step dt; returns (times, p, V, summary)."""
    rundir = os.path.join(out, f"sphere_h{h}_dt{dt}")
    cmd = [exe, "run", os.path.join(root, "configs", "benchmarks", "sphere_windkessel.yaml"), "-o", rundir,
           "--quiet", "--overwrite", "--set", f"mesh.parameters.h={h}", "--set", f"time.dt={dt}",
           "--set", "output.vtu=false"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=3600)
    if p.returncode != 0:
        print(f"FAIL h = {h}, dt = {dt}: exit {p.returncode}: {p.stderr.strip()}")
        print("0 passed, 1 failed")
        sys.exit(1)
    with open(os.path.join(rundir, "probes.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(rundir, "summary.json")) as f:
        summary = json.load(f)
    return (np.array([float(r["time"]) for r in rows]), np.array([float(r["p_cavity"]) for r in rows]),
            np.array([float(r["V_cavity"]) for r in rows]), summary)


def errors(t, p, v):
    """Relative errors (max over t) of p and V against the exact ODE, and of p and V against the
    same ODE stepped with poroheart's steps (the space error), and that ODE's own p error (time)."""
    p_ex, v_ex = exact(t)
    p_th, v_th = theta_steps(t)
    scale_p = np.max(np.abs(p_ex))
    return {"p": np.max(np.abs(p - p_ex)) / scale_p, "V": np.max(np.abs(v - v_ex)) / V0,
            "p_space": np.max(np.abs(p - p_th)) / scale_p, "V_space": np.max(np.abs(v - v_th)) / V0,
            "p_time": np.max(np.abs(p_th - p_ex)) / scale_p, "p_end": p[-1], "p_end_exact": p_ex[-1],
            "V_end": v[-1], "V_end_exact": v_ex[-1]}


def main():
    exe, out, root = sys.argv[1], sys.argv[2], sys.argv[3]
    hs = [float(h) for h in sys.argv[4:]] or [3.0, 2.0]
    os.makedirs(out, exist_ok=True)
    checks, errors_h = [], []
    for h in hs:
        t, p, v, _ = run(exe, out, root, h)
        e = errors(t, p, v)
        errors_h.append((h, e["p_space"], e["V_space"]))
        totals = (h, e["p"], e["V"])
        print(f"h = {h}: p error {e['p']:.3e} (space {e['p_space']:.3e}, time {e['p_time']:.3e}), V error "
              f"{e['V']:.3e} (space {e['V_space']:.3e}); p(1) = {e['p_end']:.6f} ({e['p_end_exact']:.6f}), "
              f"V(1) = {e['V_end']:.4f} ({e['V_end_exact']:.4f}) mm^3")
    for (h0, p0, v0), (h1, p1, v1) in zip(errors_h[:-1], errors_h[1:]):
        checks.append((f"the space errors of p and V fall from h = {h0} to {h1}: {p0:.3e} -> {p1:.3e}, "
                       f"{v0:.3e} -> {v1:.3e}", p1 < p0 and v1 < v0))
    h, e_p, e_v = totals
    checks.append((f"h = {h}, dt = {DT}: relative errors of p {e_p:.3e} and V {e_v:.3e} against the exact ODE <= 1e-3",
                   e_p <= 1e-3 and e_v <= 1e-3))
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
