#!/usr/bin/env python3
"""A manufactured solution of the monodomain equation with an ionic model (issue 18): the applied
current that makes a chosen smooth V(x, t) the exact solution, derived here with sympy from the
equations as the literature states them (not from poroheart's code), and the convergence study
of poroheart's monodomain (P1 elements, Godunov splitting of the cell step and the diffusion).

The equations (Sundnes et al., Computing the Electrical Activity in the Heart, Springer 2006,
ch. 2-3; t in s, V in mV, x in mm), with zero flux on the boundary:
    dV/dt = div(D grad V) + 1000 (I_FHN(V, s) + I_app),   ds/dt = 1000 b (V - v_rest - c3 s),
    I_FHN = c1/v_amp^2 (V - v_rest)(V - v_th)(v_peak - V) - c2/v_amp (V - v_rest) s   (mV/ms),
the FitzHugh-Nagumo membrane in the cardiac scaling of Sundnes et al. (sec. 2.4.1): a = 0.13,
b = 0.013, c1 = 0.26, c2 = 0.1 1/ms, c3 = 1, v_rest = -85, v_peak = 40 mV, v_amp = v_peak - v_rest,
v_th = v_rest + a v_amp; D = 1e5 sigma / (chi C_m) mm^2/s (sigma in S/m along x and y, chi 1/mm,
C_m uF/cm^2) and the applied current per capacitance I_app = I / (10 chi C_m) uA/uF for a
current I in uA/cm^3 (the config's unit).

The solution on the unit square / cube, t in [0, T]:
    V = v_rest + A g(t) phi(x),   phi = cos(pi x) cos(pi y) (cos(pi z)),   g = sin(pi t / (2 T)),
zero flux on every side (grad phi . n = 0 with D diagonal); V starts at rest, as the model does.
The recovery variable follows from its linear ODE in closed form, s = phi(x) sigma(t),
sigma' = 1000 b (A g - c3 sigma), sigma(0) = 0, so I_app = (dV/dt - div(D grad V))/1000 - I_FHN.
V reaches v_rest +- A = -115 / -55 mV: through the cubic's threshold (-68.75 mV).

    monodomain_mms.py config --dim 2 --n 16 --dt 1e-5 -o scene.yaml
    monodomain_mms.py study EXE --out DIR [--quick] [--check] [--csv FILE]
The study runs h ladders (dt small against the space error) in 2D and 3D, a dt ladder on a
fine 2D mesh, and refine ladders (the monodomain on its own uniform refinement of a coarse mesh,
electrophysiology.refine, which must converge as finer meshes do), writes DIR/mms_monodomain.csv
and prints the observed orders; --check exits 1 when an order is outside its expected range. A mutant (the scene's c1 10 % off) must lose the L2 order.
"""
import math
import os
import sys

import sympy as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mms_common import check_mutant_order, check_order, finish, mu_text, q, run_scene, study_parser  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
X = sp.symbols("x y z")
T = sp.Symbol("t")
FHN = {"a": 0.13, "b": 0.013, "c1": 0.26, "c2": 0.1, "c3": 1.0, "v_rest": -85.0, "v_peak": 40.0}
SIGMA = (0.01334, 0.00176, 0.00176)  # S/m along x, y, z (a tenth of Niederer's: diffusion over the 1 mm domain in ~T)
CHI, CM = 140.0, 1.0
A, T_END = 30.0, 0.01  # mV, s


def derive(dim):
    p = {k: sp.Float(v) for k, v in FHN.items()}
    v_amp = p["v_peak"] - p["v_rest"]
    v_th = p["v_rest"] + p["a"] * v_amp
    phi = sp.Mul(*[sp.cos(sp.pi * xi) for xi in X[:dim]])
    g = sp.sin(sp.pi * T / (2 * T_END))
    V = p["v_rest"] + A * g * phi
    tau = sp.Symbol("tau")
    k = 1000 * p["b"] * p["c3"]
    sigma = sp.simplify(sp.integrate(sp.exp(-k * (T - tau)) * 1000 * p["b"] * A * g.subs(T, tau), (tau, 0, T)))
    s = phi * sigma
    residual = sp.lambdify((X[0], T), (sp.diff(s, T) - 1000 * p["b"] * (V - p["v_rest"] - p["c3"] * s)).subs(
        {xi: 0.3 for xi in X[1:]}))
    assert all(abs(residual(0.2, t)) < 1e-9 * A for t in (0.001, 0.005, 0.01)), "s does not solve its ODE"
    D = [1e5 * SIGMA[i] / (CHI * CM) for i in range(dim)]
    div = sum(D[i] * sp.diff(V, X[i], 2) for i in range(dim))
    I_fhn = p["c1"] / v_amp ** 2 * (V - p["v_rest"]) * (V - v_th) * (p["v_peak"] - V) - p["c2"] / v_amp * (V - p["v_rest"]) * s
    I_app = (sp.diff(V, T) - div) / 1000 - I_fhn  # uA/uF
    return {"V": V, "grad": [sp.diff(V, xi) for xi in X[:dim]], "current": I_app * 10 * CHI * CM}


_CACHE = {}


def texts(dim):
    if dim not in _CACHE:
        d = derive(dim)
        _CACHE[dim] = {"V": mu_text(d["V"]), "grad": [mu_text(c) for c in d["grad"]], "current": mu_text(d["current"])}
    return _CACHE[dim]


def config(dim, n, dt, c1=FHN["c1"], refine=0):
    e = texts(dim)
    geo = "unit_square.geo" if dim == 2 else "unit_box.geo"
    params = f"{{n: {n}, quad: 0}}" if dim == 2 else f"{{n: {n}, hex: 0}}"
    cell = ", ".join(f"{k}: {v!r}" for k, v in dict(FHN, c1=c1).items())
    return f"""# Manufactured solution of the monodomain equation (tools/mms/monodomain_mms.py, generated).
name: mms_monodomain_{dim}d
mesh: {{geo: {ROOT}/meshes/{geo}, parameters: {params}}}
electrophysiology:
  cell_model: {{type: fitzhugh_nagumo, {cell}}}
  conductivity: {{fiber: {SIGMA[0]}, sheet: {SIGMA[1]}, normal: {SIGMA[2]}}}
  surface_to_volume: {CHI}
  capacitance: {CM}
  dt: {dt!r}
  theta: 0.5
  refine: {refine}
  fibers: {{f: [1, 0, 0], s: [0, 1, 0]}}
  source: {q(e["current"])}
time: {{t_end: {T_END!r}, dt: {T_END / 10!r}, cell_integrator: rush_larsen}}
output: {{vtu: false}}
probes:
  - {{name: e_V_L2, type: error_norm, field: potential, norm: L2, exact: {q(e["V"])}}}
  - {{name: e_V_H1, type: error_norm, field: potential, norm: H1, gradient: [{", ".join(q(c) for c in e["grad"])}]}}
"""


def run(exe, out, name, text):
    s = run_scene(exe, out, name, text)
    return {"dofs": s["dofs"]["total"], "e_V_L2": s["probes"]["e_V_L2"], "e_V_H1": s["probes"]["e_V_H1"],
            "wall_time_s": round(s["wall_time_s"], 3)}


# Expected orders, the observed one asserted in [order - 0.25, order + 0.5]: in h, P1 gives 2 (L2)
# and 1 (H1), on meshes read or refined; in dt, Godunov splitting is first order (the H1 error
# reaches the mesh's first).
EXPECTED = {("h", "e_V_L2"): (2, 1.75, 2.5), ("h", "e_V_H1"): (1, 0.75, 1.5), ("dt", "e_V_L2"): (1, 0.75, 1.5),
            ("refine", "e_V_L2"): (2, 1.75, 2.5), ("refine", "e_V_H1"): (1, 0.75, 1.5)}
MUTANT_C1 = FHN["c1"] * 1.1


def ladders(quick):
    """(kind, dim, [(n, dt, refine)], mutant)"""
    if quick:
        return [("h", 2, [(16, 2e-6, 0), (32, 2e-6, 0)], False), ("dt", 2, [(128, 8e-5, 0), (128, 4e-5, 0)], False),
                ("refine", 2, [(8, 2e-6, 1), (8, 2e-6, 2)], False), ("h", 2, [(16, 2e-6, 0), (32, 2e-6, 0)], True)]
    return [("h", 2, [(8, 1e-6, 0), (16, 1e-6, 0), (32, 1e-6, 0), (64, 1e-6, 0)], False),
            ("dt", 2, [(256, 1.6e-4, 0), (256, 8e-5, 0), (256, 4e-5, 0), (256, 2e-5, 0)], False),
            ("h", 3, [(4, 2e-6, 0), (8, 2e-6, 0), (16, 2e-6, 0)], False),
            ("refine", 2, [(8, 1e-6, 0), (8, 1e-6, 1), (8, 1e-6, 2), (8, 1e-6, 3)], False),
            ("refine", 3, [(4, 2e-6, 0), (4, 2e-6, 1), (4, 2e-6, 2)], False),
            ("h", 2, [(16, 1e-6, 0), (32, 1e-6, 0), (64, 1e-6, 0)], True)]


def study(exe, out, quick, check, csv_path=None):
    rows, problems = [], []
    for kind, dim, points, mutant in ladders(quick):
        prev = None
        for n, dt, refine in points:
            name = f"mms_ep_{dim}d_n{n}_r{refine}_dt{dt:g}" + ("_c1+10%" if mutant else "")
            r = run(exe, out, name, config(dim, n, dt, MUTANT_C1 if mutant else FHN["c1"], refine))
            row = {"ladder": kind, "mutant": "c1+10%" if mutant else "", "dim": dim, "n": n, "refine": refine,
                   "h": 1 / (n * 2 ** refine), "dt": dt, **r}
            for key in ("e_V_L2", "e_V_H1"):
                ratio = (prev["dt"] / row["dt"] if kind == "dt" else prev["h"] / row["h"]) if prev else 1
                row["order_" + key] = "" if prev is None else round(math.log(prev[key] / row[key]) / math.log(ratio), 3)
            rows.append(row)
            print(", ".join(f"{k} {v}" for k, v in row.items()), flush=True)
            prev = row
        for key in ("e_V_L2", "e_V_H1"):
            got = prev["order_" + key]
            what = f"{kind} {dim}D{' mutant c1+10%' if mutant else ''}: {key} order {got}"
            if mutant:  # the changed membrane must show in the L2 order
                check_mutant_order(what, got, key == "e_V_L2", problems)
            elif (kind, key) not in EXPECTED:
                print(f"     {what} (reported: the space error of the mesh is reached first)")
            else:
                check_order(what, got, EXPECTED[kind, key], problems)
    return finish(rows, csv_path or os.path.join(out, "mms_monodomain.csv"), problems, check)


def main():
    ap, _, _ = study_parser([("--dim", int, 2), ("--n", int, 16), ("--dt", float, 1e-5)])
    args = ap.parse_args()
    if args.cmd == "config":
        with open(args.out, "w") as f:
            f.write(config(args.dim, args.n, args.dt))
        return 0
    return study(args.exe, args.out, args.quick, args.check, args.csv)


if __name__ == "__main__":
    sys.exit(main())
