#!/usr/bin/env python3
"""A contracting fibre with stretch feedback: Land 2017 in tissue against an ODE integration.

configs/benchmarks/fibre_twitch.yaml: one Hex8 of Saint Venant-Kirchhoff tissue with lambda = 0
(S = 2 mu E, mu = 300 kPa), fibres along x, held on its three symmetry planes, ten Tusscher 2006
epicardial cells paced once over the whole cube, Land 2017 at the quadrature points with the fibre
stretch lambda fed back. The deformation is uniform, and the fibre's equilibrium is
    g = mu (lambda^2 - 1) + T_a = 0,   T_a = h(lambda) T_ref/r_s ((zeta_s + 1) XS + zeta_w XW),
with the Land states driven by Ca_i, lambda and dlambda/dt. Here that system is integrated by
scipy's Radau (rtol 1e-10) as an ODE: dg/dt = 0 solved for dlambda/dt (the index reduction),
the Land equations written as in land_twitch.py (from the authors' released code), Ca_i(t) the
trace of `poroheart cell ten_tusscher_2006_epi` with the same stimulus and step (uniform tissue has
the cell's potential). Checks, over time.dt = 4, 2, 1, 0.5, 0.25, 0.125 ms (the Delta t study of the coupling):
  - the stretch lambda = 1 + u_x(1, 1, 1) follows the reference (RMS over the 2 ms samples of
    0-600 ms), the difference falling with dt, at first order on the finest steps, with no
    oscillation at any dt;
  - the shortening's extreme and its time agree;
  - without the feedback (stretch_feedback: false: the tension of the isometric cell at the
    nodes) the fibre differs from the reference by far more, so the check can fail;
  - the Land states' step at the points (electrophysiology.tension_dt, 0.1 ms by default) is
    fine enough: the EP's 0.025 ms gives the same error to 20 %;
  - with the monodomain on its own mesh (the cube in six Tet4, electrophysiology.refine: 2: the
    cells' calcium carried from 384 EP cells to the solid's six) the fibre follows the reference
    as closely as the Hex8 does.

  fibre_twitch.py EXE OUTDIR [--csv FILE]   (FILE: one row per run, e.g. tools/bench/results/fibre_twitch.csv)
"""
import csv
import math
import os
import sys

import numpy as np
from scipy.integrate import solve_ivp

from checks import report, run_poroheart
from land_twitch import (A, BETA_0, BETA_1, C_S, C_W, CA50, GAMMA_S, GAMMA_W, K_B, K_SU, K_TRPN, K_U, K_UW, K_WS,
                         K_WU, N_TM, N_TRPN, R_S, T_REF)

MU = 300.0            # kPa, the config's Saint Venant-Kirchhoff mu (lambda = 0)
EP_DT = 2.5e-5        # s, the config's electrophysiology.dt
T_END_MS = 600.0
DTS_MS = [4.0, 2.0, 1.0, 0.5, 0.25, 0.125]
SAMPLE_MS = 4.0       # every step of the coarsest run


def calcium_trace(exe, out):
    path = os.path.join(out, "cell.csv")
    run_poroheart(exe, "cell", "ten_tusscher_2006_epi", "--integrator", "rush_larsen", "--dt", repr(EP_DT),
                  "--stimulus", "52,0.01,0.001,1", "--t-end", repr(T_END_MS * 1e-3), "-o", path)
    with open(path) as f:
        rows = csv.reader(f)
        head = next(rows)
        ica = head.index("Ca_i (mM)")
        data = np.array([[float(r[0]), float(r[ica])] for r in rows])
    return data[:, 0] * 1e3, data[:, 1] * 1e3  # ms, uM


def overlap(lam):
    lm = min(lam, 1.2)
    return max(0.0, 1.0 + BETA_0 * (lm + min(lm, 0.87) - 1.87))


def overlap_slope(lam):
    if lam > 1.2 or overlap(lam) <= 0.0:
        return 0.0
    return BETA_0 * (2.0 if lam < 0.87 else 1.0)


def land_rates(y, ca, lam, lam_dot):
    """The Land 2017 right-hand side (1/ms) of TRPN, B, XW, XS, zeta_s, zeta_w."""
    trpn, b, xw, xs, zs, zw = y
    ca50 = CA50 + BETA_1 * (min(lam, 1.2) - 1.0)
    xu = 1.0 - b - xw - xs
    blocking = 100.0 if trpn < 100.0 ** (-2.0 / N_TM) else trpn ** (-N_TM / 2.0)
    gamma_su = GAMMA_S * (zs if zs > 0.0 else (-1.0 - zs if zs < -1.0 else 0.0))
    return np.array([K_TRPN * ((ca / ca50) ** N_TRPN * (1.0 - trpn) - trpn),
                     K_B * blocking * xu - K_U * max(trpn, 0.0) ** (N_TM / 2.0) * b,
                     K_UW * xu - K_WU * xw - K_WS * xw - GAMMA_W * abs(zw) * xw,
                     K_WS * xw - K_SU * xs - gamma_su * xs,
                     A * lam_dot - C_S * zs,
                     A * lam_dot - C_W * zw])


def tension(y, lam):
    trpn, b, xw, xs, zs, zw = y
    return overlap(lam) * T_REF / R_S * ((zs + 1.0) * xs + zw * xw)


def reference(t_ms, ca_uM):
    """lambda(t) of the fibre: the Land states and lambda, dlambda/dt from d/dt [mu (lambda^2 - 1) + T_a] = 0."""
    K = T_REF / R_S

    def rhs(t, s):
        y, lam = s[:6], s[6]
        ca = np.interp(t, t_ms, ca_uM)
        trpn, b, xw, xs, zs, zw = y
        h = overlap(lam)
        d0 = land_rates(y, ca, lam, 0.0)  # the rates at dlambda/dt = 0
        dT_dy = np.array([0.0, 0.0, h * K * zw, h * K * (zs + 1.0), h * K * xs, h * K * xw])
        bound = (zs + 1.0) * xs + zw * xw
        lam_dot = -dT_dy.dot(d0) / (2.0 * MU * lam + overlap_slope(lam) * K * bound + h * K * A * (xs + xw))
        return np.append(land_rates(y, ca, lam, lam_dot), lam_dot)

    sol = solve_ivp(rhs, (0.0, T_END_MS), [0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], method="Radau", rtol=1e-10,
                    atol=1e-13, max_step=0.25, dense_output=True)
    if not sol.success:
        raise RuntimeError(sol.message)
    return sol


def run_fibre(exe, out, dt_ms, feedback=True, sets=()):
    name = f"dt{dt_ms:g}" + ("" if feedback else "_no_feedback") + "".join("_" + s.split("=")[0].split(".")[-1] for s in sets)
    run = os.path.join(out, name)
    cfg = os.path.join(os.path.dirname(__file__), "..", "..", "configs", "benchmarks", "fibre_twitch.yaml")
    args = ["run", cfg, "-o", run, "--quiet", "--overwrite", "--set", f"time.dt={dt_ms * 1e-3!r}",
            "--set", f"time.t_end={T_END_MS * 1e-3!r}", "--set", "output.every=1000000"]
    if not feedback:
        args += ["--set", "electrophysiology.stretch_feedback=false"]
    for s in sets:
        args += ["--set", s]
    run_poroheart(exe, *args)
    with open(os.path.join(run, "probes.csv")) as f:
        rows = csv.reader(f)
        head = next(rows)
        ix = head.index("tip.x")
        data = np.array([[float(r[0]), float(r[ix])] for r in rows])
    return np.append(0.0, data[:, 0] * 1e3), np.append(1.0, 1.0 + data[:, 1])  # ms, lambda


def compare(t_ms, lam, ref_lam):
    samples = np.arange(0.0, T_END_MS + 1e-9, SAMPLE_MS)
    mine, theirs = np.interp(samples, t_ms, lam), ref_lam(samples)
    err = mine - theirs
    # Oscillation: sign changes of the step-to-step increments of lambda (a smooth twitch has one,
    # at the extreme of the shortening; an unstable coupling alternates).
    incr = np.diff(lam)
    big = np.abs(incr) > 1e-9
    turns = int(np.sum(np.diff(np.sign(incr[big])) != 0))
    return {"rms": float(np.sqrt(np.mean(err ** 2))), "max": float(np.abs(err).max()), "samples": len(samples),
            "lambda_min": float(lam.min()), "t_min": float(t_ms[lam.argmin()]), "turns": turns}


def main():
    exe, out = sys.argv[1], sys.argv[2]
    csv_path = sys.argv[sys.argv.index("--csv") + 1] if "--csv" in sys.argv else None
    os.makedirs(out, exist_ok=True)
    t_ca, ca = calcium_trace(exe, out)
    sol = reference(t_ca, ca)
    ref_lam = lambda t: sol.sol(t)[6]
    fine = np.linspace(0.0, T_END_MS, 60001)
    lam_fine = ref_lam(fine)
    ref_min, ref_t_min = float(lam_fine.min()), float(fine[lam_fine.argmin()])
    # The reference's own equilibrium: mu (lambda^2 - 1) + T_a over the run (drift of the index reduction).
    drift = max(abs(MU * (l * l - 1.0) + tension(sol.sol(t)[:6], l)) for t, l in zip(fine[::100], lam_fine[::100]))
    print(f"reference: lambda_min {ref_min:.6f} at {ref_t_min:.2f} ms; equilibrium residual <= {drift:.2e} kPa")
    res = {}
    for dt in DTS_MS:
        res[dt] = compare(*run_fibre(exe, out, dt), ref_lam)
        r = res[dt]
        print(f"dt {dt:g} ms: lambda RMS difference {r['rms']:.4g} (max {r['max']:.4g}) over {r['samples']} samples; "
              f"lambda_min {r['lambda_min']:.6f} at {r['t_min']:.2f} ms; {r['turns']} turns")
    orders = [math.log(res[a]["rms"] / res[b]["rms"]) / math.log(a / b) for a, b in zip(DTS_MS, DTS_MS[1:])]
    finest = res[DTS_MS[-1]]
    isometric = compare(*run_fibre(exe, out, DTS_MS[-1], feedback=False), ref_lam)
    # The Land step at the points: the default 0.1 ms against the EP's own 0.025 ms.
    fine_land = compare(*run_fibre(exe, out, DTS_MS[-1], sets=[f"electrophysiology.tension_dt={EP_DT!r}"]), ref_lam)
    # The EP on its own refinement of a tetrahedral cube: the tension's inputs carried between meshes.
    refined = compare(*run_fibre(exe, out, DTS_MS[-1], sets=["mesh.parameters.hex=0", "electrophysiology.refine=2"]),
                      ref_lam)
    print(f"observed orders {', '.join(f'{o:.2f}' for o in orders)}; without feedback RMS {isometric['rms']:.4g}, "
          f"lambda_min {isometric['lambda_min']:.6f}")
    if csv_path:
        with open(csv_path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["run", "dt_ms", "samples", "rms_lambda", "max_lambda", "lambda_min", "t_min_ms",
                        "lambda_min_ref", "t_min_ref_ms", "turns"])
            runs = [("stretch feedback", dt, res[dt]) for dt in DTS_MS]
            runs.append(("no feedback (isometric tension)", DTS_MS[-1], isometric))
            runs.append((f"tension_dt {EP_DT * 1e3:g} ms", DTS_MS[-1], fine_land))
            runs.append(("Tet4, EP on its refinement (refine 2)", DTS_MS[-1], refined))
            for name, dt, r in runs:
                w.writerow([name, dt, r["samples"], f"{r['rms']:.6g}", f"{r['max']:.6g}", f"{r['lambda_min']:.6f}",
                            f"{r['t_min']:.2f}", f"{ref_min:.6f}", f"{ref_t_min:.2f}", r["turns"]])
    shortening = 1.0 - ref_min
    checks = [(f"reference equilibrium holds: |mu (lambda^2 - 1) + T_a| <= {drift:.2g} kPa < 1e-6 kPa", drift < 1e-6)]
    checks.append((f"lambda follows the reference at dt {DTS_MS[-1]:g} ms: RMS {finest['rms']:.3g} < 1 % of the "
                   f"shortening {shortening:.4f}", finest["rms"] < 0.01 * shortening))
    # The order approaches 1 as dt falls (the coarse steps are not yet asymptotic): first order on
    # the two finest pairs, convergence on the others.
    checks += [(f"converges in dt: order {o:.2f} > 0.3 from {a:g} to {b:g} ms", o > 0.3)
               for o, a, b in zip(orders[:-2], DTS_MS, DTS_MS[1:])]
    checks += [(f"first order in dt: {o:.2f} in [0.8, 1.3] from {a:g} to {b:g} ms", 0.8 <= o <= 1.3)
               for o, a, b in zip(orders[-2:], DTS_MS[-3:], DTS_MS[-2:])]
    checks += [(f"no oscillation at dt {dt:g} ms: lambda turns {res[dt]['turns']} time(s) (one extreme)",
                res[dt]["turns"] <= 1) for dt in DTS_MS]
    checks.append((f"shortening extreme {finest['lambda_min']:.5f} within 1 % of the shortening of the reference's "
                   f"{ref_min:.5f}", abs(finest["lambda_min"] - ref_min) < 0.01 * shortening))
    checks.append((f"its time {finest['t_min']:.1f} ms within 2 ms of the reference's {ref_t_min:.1f}",
                   abs(finest["t_min"] - ref_t_min) <= 2.0))
    checks.append((f"without the feedback the fibre is caught: RMS {isometric['rms']:.3g} > 10x the code's "
                   f"{finest['rms']:.3g}", isometric["rms"] > 10.0 * finest["rms"]))
    checks.append((f"the Land step of 0.1 ms is fine enough: RMS {finest['rms']:.3g} against {fine_land['rms']:.3g} with "
                   f"the EP's {EP_DT * 1e3:g} ms (within 20 %)", abs(finest["rms"] - fine_land["rms"]) < 0.2 * fine_land["rms"]))
    checks.append((f"EP on its own refinement (Tet4 cube, refine 2): RMS {refined['rms']:.3g} < 1 % of the shortening, "
                   f"and {refined['rms']:.6g} as the Hex8's {finest['rms']:.6g} to 1e-6",
                   refined["rms"] < 0.01 * shortening and abs(refined["rms"] - finest["rms"]) < 1e-6 * finest["rms"]))
    sys.exit(report(checks))


if __name__ == "__main__":
    main()
