#!/usr/bin/env python3
"""Manufactured solutions of finite-strain poroelasticity (issue 18): the body force and the fluid
source that make a chosen smooth (u, p) the exact solution, derived here with sympy from the
equations as the literature states them (not from poroheart's code), and the convergence study
that compares poroheart's solution with (u, p).

The equations (Vuong, Yoshihara & Wall, CMAME 283 (2015) 1240, in the reference configuration,
Biot coefficient 1, quasi-static, docs/perfusion.md):
    -Div P = b,            P = F S,  S = S_tissue - J p C^-1,
    d(J phi)/dt + Div Q = s,         Q = -(K / mu_f) Grad p,
with the compressible Neo-Hooke tissue (Holzapfel 2000, eq. 6.148)
    S_tissue = mu (I - C^-1) + lambda ln J C^-1,
the porous heart's porosity law (Vuong et al. 2015, eq. 30, eta = 0), solved for J phi:
    J p = kappa/(1 - phi) - J kappa/(1 - phi0)   =>   J phi = J - kappa / (p + kappa/(1 - phi0)),
and a permeability K that is anisotropic (2D: transversely isotropic along a fiber at 30 deg,
K = k_f f f + k_t (I - f f)) or depends on the porosity (3D: Kozeny-Carman,
K = k0 (phi/phi0)^3 ((1 - phi0)/(1 - phi))^2 I). Plane strain in 2D.

The solution on the unit square / cube, zero on its boundary (u and p prescribed there), t in
[0, 1]: u = g(t) U(X), U a shear field (strains up to 2 pi A = 25 %) plus a dilatation
B sin(pi x) sin(pi y) (sin(pi z)) (J from 0.92 to 1.07), p ~ P0 g(t) sin(pi x) sin(pi y) (sin(pi z));
g(t) = sin(pi t / 2) for the dt ladders, t for the h ladders (exact(): no time error at any theta).

    poro_mms.py config --dim 2 --n 8 --order 2 --dt 0.05 --theta 1 -o scene.yaml
    poro_mms.py study EXE --out DIR [--quick] [--check] [--csv FILE] [--mutants-only]
The study runs the h ladder (dt small against the space error) and the dt ladder (a fine mesh),
for Taylor-Hood (order 2 cells) and stabilised P1-P1 (order 1), theta = 1 and 0.5, writes
DIR/mms_poro.csv and prints the observed orders; --check exits 1 when an order is outside its
expected range. Two mutants (the scene's kappa 5 % off, its fiber at 60 instead of 30 deg) must
lose the pressure's order: the study can fail.
"""
import math
import os
import sys

import sympy as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mms_common import error_probes, finish, mu_text, q, run_scene, study_parser  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
X = sp.symbols("x y z")
T = sp.Symbol("t")

# Parameters (mm, kPa, s): tissue, the porous heart's porosity law and fluid, permeabilities.
MU, LAMBDA = 10.0, 40.0
KAPPA, PHI0 = 10.0, 0.15
VISCOSITY = 1.0e-4
K_F, K_T, FIBER_DEG = 2.0e-7, 0.5e-7, 30.0
K0 = 1.0e-7
A, B, P0 = 0.04, 0.02, 1.0


def exact(dim, time):
    """u (list), p: the manufactured solution. time "sine": g(t) = sin(pi t / 2) for both fields
    (the dt ladders). time "polynomial" (the h ladders): u = t U(X), and p chosen so that the fluid
    content m = J phi = J - kappa/(p + kappa/(1 - phi0)) is linear in t in 2D,
        kappa/(p + kappa/(1 - phi0)) = (1 - phi0) - t r(X) + (J - 1 - t tr Grad U)
    (J - 1 - t tr Grad U = t^2 det Grad U, the t^2 term of J = det(I + t Grad U)): every theta then
    integrates m exactly, and the h ladders measure the space error alone. In 3D (without the
    J-terms, whose t^2 and t^3 parts make p hard to resolve on coarse meshes) m is cubic in t with
    a t^3 coefficient of O((A pi)^3): theta = 0.5 integrates it to O(dt^2 (A pi)^3)."""
    x, y, z = X
    s = sp.sin
    if dim == 2:
        w = s(sp.pi * x) * s(sp.pi * y)
        U = [A * s(sp.pi * x) ** 2 * s(2 * sp.pi * y) + B * w, -A * s(2 * sp.pi * x) * s(sp.pi * y) ** 2 + B * w]
    else:
        w = s(sp.pi * x) * s(sp.pi * y) * s(sp.pi * z)
        U = [A * s(sp.pi * x) ** 2 * s(2 * sp.pi * y) * s(sp.pi * z) + B * w,
             -A * s(2 * sp.pi * x) * s(sp.pi * y) ** 2 * s(sp.pi * z) + B * w,
             A * s(sp.pi * x) * s(2 * sp.pi * y) * s(sp.pi * z) ** 2 * 0.5 + B * w]
    if time == "sine":
        g = sp.sin(sp.pi * T / 2)
        return [g * c for c in U], g * P0 * w
    G = sp.Matrix(dim, dim, lambda i, j: sp.diff(U[i], X[j]))
    higher = (sp.eye(dim) + T * G).det() - 1 - T * G.trace() if dim == 2 else 0  # the t^2 term of J in 2D
    c0 = KAPPA / (1 - PHI0)
    r = P0 * (1 - PHI0) ** 2 / KAPPA * w  # p ~ P0 t w
    return [T * c for c in U], KAPPA / ((1 - PHI0) - T * r + higher) - c0


def derive(dim, time="sine"):
    """The exact solution, its gradient, and the body force b and fluid source s (sympy)."""
    u, p = exact(dim, time)
    Xs = X[:dim]
    grad = sp.Matrix(dim, dim, lambda i, j: sp.diff(u[i], Xs[j]))
    F3 = sp.eye(3)
    F3[:dim, :dim] += grad  # plane strain: F33 = 1
    J = F3.det()
    # P = F S_total = mu F + c cof F with c = (lambda ln J - mu - J p) / J (F^-T = cof F / J), and
    # Div cof F = 0 (Piola's identity), so Div P = mu Div Grad u + cof F Grad c: the same body
    # force as differentiating P directly, in a fraction of the length.
    cof = (F3.adjugate().T)[:dim, :dim]
    c = (LAMBDA * sp.log(J) - MU - J * p) / J
    grad_c = sp.Matrix([sp.diff(c, xi) for xi in Xs])
    b = [-(MU * sum(sp.diff(u[i], xi, 2) for xi in Xs) + (cof * grad_c)[i]) for i in range(dim)]
    m = J - KAPPA / (p + KAPPA / (1 - PHI0))  # J phi
    grad_p = sp.Matrix([sp.diff(p, xi) for xi in Xs])
    if dim == 2:
        a = math.radians(FIBER_DEG)
        f = sp.Matrix([math.cos(a), math.sin(a)])
        K = K_F * f * f.T + K_T * (sp.eye(2) - f * f.T)
    else:
        phi = m / J
        K = K0 * (phi / PHI0) ** 3 * ((1 - PHI0) / (1 - phi)) ** 2 * sp.eye(3)
    Q = -(K * grad_p) / VISCOSITY
    source = sp.diff(m, T) + sum(sp.diff(Q[i], Xs[i]) for i in range(dim))
    return {"u": u, "grad": grad, "p": p, "b": b, "s": source, "J": J}


def ranges(d, dim, n=21):  # for the docs: how far from linear the solution is
    """Largest strain |Grad u|, and the range of J and phi over a grid at t = 1."""
    fJ = sp.lambdify(X[:dim], d["J"].subs(T, 1))
    fm = sp.lambdify(X[:dim], (d["J"] - KAPPA / (d["p"] + KAPPA / (1 - PHI0))).subs(T, 1))
    fg = sp.lambdify(X[:dim], d["grad"].subs(T, 1))
    pts = [[i / (n - 1) for i in range(n)]] * dim
    import itertools
    Js, phis, strains = [], [], []
    for q in itertools.product(*pts):
        Js.append(float(fJ(*q)))
        phis.append(float(fm(*q)) / Js[-1])
        strains.append(max(abs(float(v)) for v in sp.Matrix(fg(*q))))
    return max(strains), min(Js), max(Js), min(phis), max(phis)


_CACHE = {}


def texts(dim, time):
    if (dim, time) not in _CACHE:
        d = derive(dim, time)
        _CACHE[dim, time] = {"u": [mu_text(c) for c in d["u"]], "p": mu_text(d["p"]),
                       "grad": [[mu_text(d["grad"][i, j]) for j in range(dim)] for i in range(dim)],
                       "b": [mu_text(c) for c in d["b"]], "s": mu_text(d["s"])}
    return _CACHE[dim, time]


def config(dim, n, order, dt, theta, time="sine"):
    e = texts(dim, time)
    sides = ["x0", "x1", "y0", "y1"] + (["z0", "z1"] if dim == 3 else [])
    geo = "unit_square.geo" if dim == 2 else "unit_box.geo"
    params = f"{{n: {n}, quad: 0}}" if dim == 2 else f"{{n: {n}, hex: 0}}"
    if dim == 2:
        a = math.radians(FIBER_DEG)
        perm = f"{{type: transversely_isotropic, k_f: {K_F}, k_t: {K_T}}}"
        fibers = f"\n    fibers: {{f: [{math.cos(a)!r}, {math.sin(a)!r}, 0], s: [{-math.sin(a)!r}, {math.cos(a)!r}, 0]}}"
    else:
        perm = f"{{type: kozeny_carman, k0: {K0}, phi0: {PHI0}}}"
        fibers = ""
    bcs = "".join(f"  - {{surface: {s}, type: dirichlet}}\n  - {{surface: {s}, type: fluid_pressure, value: 0.0}}\n"
                  for s in sides)
    return f"""# Manufactured solution of finite-strain poroelasticity (tools/mms/poro_mms.py, generated).
name: mms_poro_{dim}d
mesh: {{geo: {ROOT}/meshes/{geo}, parameters: {params}, order: {order}}}
materials:
  - region: body
    tissue: [{{type: neo_hooke, mu: {MU}, lambda: {LAMBDA}}}]{fibers}
solid:
  body_force: [{", ".join(q(c) for c in e["b"])}]
perfusion:
  porosity: {{type: neo_hooke, kappa: {KAPPA}, eta: 0.0, phi0: {PHI0}}}
  permeability: {perm}
  fluid: {{viscosity: {VISCOSITY}}}
  source: {q(e["s"])}
boundary_conditions:
{bcs}time: {{t_end: 1.0, dt: {dt!r}, theta: {theta}}}
solver:
  newton: {{rtol: 1.0e-10, atol: 1.0e-11, max_iterations: 25}}
  linear: {{type: direct}}
output: {{vtu: false}}
probes:
{error_probes(e)}"""


def run(exe, out, name, text):
    """Runs one scene; returns its final errors, iterations and wall time."""
    s = run_scene(exe, out, name, text)
    return {"e_u_L2": s["probes"]["e_u_L2"], "e_u_H1": s["probes"]["e_u_H1"], "e_p_L2": s["probes"]["e_p_L2"],
            "newton_iterations": s["newton_iterations"], "wall_time_s": round(s["wall_time_s"], 3)}


# Expected orders, the observed order asserted in [order - 0.25, order + 0.5]: in h, Taylor-Hood
# P2/P1 gives 3 (u L2), 2 (u H1), 2 (p L2); equal-order P1-P1 with the pressure-Laplacian
# stabilisation 2 and 1 for u, and for p between 1 (the stabilisation perturbs the pressure
# gradient by O(h)) and 2 (the range asserted). In dt: 1 for theta = 1, 2 for theta = 0.5, where
# the H1 error of u reaches the space error of the mesh first (reported, not asserted).
def expected(kind, order, theta, key):
    """(order, low, high), or None: reported only."""
    if kind == "h":
        want = {(2, "e_u_L2"): 3, (2, "e_u_H1"): 2, (2, "e_p_L2"): 2,
                (1, "e_u_L2"): 2, (1, "e_u_H1"): 1, (1, "e_p_L2"): 1}[order, key]
        return want, want - 0.25, want + (1.5 if (order, key) == (1, "e_p_L2") else 0.5)
    if theta == 0.5 and key == "e_u_H1":
        return None
    want = 1 if theta == 1.0 else 2
    return want, want - 0.25, want + 0.5


# Mutants: the scene's model changed against the one the forcing was derived for; their h ladders
# must lose the order of p (asserted < 1 for the last pair): the study can fail.
MUTANTS = {
    "kappa+5%": lambda text: text.replace(f"kappa: {KAPPA}", f"kappa: {KAPPA * 1.05}"),
    "fiber60": lambda text: text.replace(repr(math.cos(math.radians(FIBER_DEG))), "MUTANT_C")
                                .replace(repr(math.sin(math.radians(FIBER_DEG))), repr(math.cos(math.radians(FIBER_DEG))))
                                .replace("MUTANT_C", repr(math.sin(math.radians(FIBER_DEG)))),
}


def ladders(quick):
    """(kind, dim, order, theta, [(n, dt)]): the h ladders on the solution polynomial in t (no time
    error), the dt ladders on a mesh whose error is below the time error."""
    if quick:
        return [("h", 2, 2, 0.5, [(4, 1 / 4), (8, 1 / 4), (16, 1 / 4)]),
                ("h", 2, 1, 1.0, [(8, 1 / 4), (16, 1 / 4), (32, 1 / 4)]),
                ("dt", 2, 2, 1.0, [(64, 1 / 4), (64, 1 / 8), (64, 1 / 16)]),
                ("dt", 2, 2, 0.5, [(64, 1 / 2), (64, 1 / 4), (64, 1 / 8)]),
                ("h", 3, 2, 0.5, [(4, 1 / 4), (8, 1 / 4)]),
                ("h", 2, 2, 0.5, [(8, 1 / 4), (16, 1 / 4)], "kappa+5%")]
    return [("h", 2, 2, 0.5, [(4, 1 / 8), (8, 1 / 8), (16, 1 / 8), (32, 1 / 8)]),
            ("h", 2, 1, 0.5, [(8, 1 / 8), (16, 1 / 8), (32, 1 / 8), (64, 1 / 8)]),
            ("h", 2, 2, 1.0, [(4, 1 / 8), (8, 1 / 8), (16, 1 / 8), (32, 1 / 8)]),
            ("dt", 2, 2, 1.0, [(96, 1 / 4), (96, 1 / 8), (96, 1 / 16), (96, 1 / 32)]),
            ("dt", 2, 2, 0.5, [(96, 1 / 2), (96, 1 / 4), (96, 1 / 8), (96, 1 / 16)]),
            ("h", 3, 2, 0.5, [(2, 1 / 8), (4, 1 / 8), (8, 1 / 8), (12, 1 / 8)]),
            ("h", 3, 1, 0.5, [(4, 1 / 8), (8, 1 / 8), (16, 1 / 8)]),
            ("h", 2, 2, 0.5, [(8, 1 / 8), (16, 1 / 8), (32, 1 / 8)], "kappa+5%"),
            ("h", 2, 2, 0.5, [(8, 1 / 8), (16, 1 / 8), (32, 1 / 8)], "fiber60")]


def study(exe, out, quick, check, csv_path=None, mutants_only=False):
    rows, problems = [], []
    for kind, dim, order, theta, points, *mutant in ladders(quick):
        if mutants_only and not mutant:
            continue
        mutant = mutant[0] if mutant else ""
        prev = None
        for n, dt in points:
            name = f"mms_{dim}d_o{order}_th{theta:g}_n{n}_dt{1 / dt:g}" + (f"_{mutant}" if mutant else "")
            text = config(dim, n, order, dt, theta, "polynomial" if kind == "h" else "sine")
            if mutant:
                mutated = MUTANTS[mutant](text)
                assert mutated != text, mutant
                text = mutated
            r = run(exe, out, name, text)
            row = {"ladder": kind, "mutant": mutant, "dim": dim, "order": order, "theta": theta, "n": n, "h": 1 / n,
                   "dt": dt, **r}
            for key in ("e_u_L2", "e_u_H1", "e_p_L2"):
                if prev is None:
                    row["order_" + key] = ""
                    continue
                ratio = (prev["h"] / row["h"]) if kind == "h" else (prev["dt"] / row["dt"])
                row["order_" + key] = round(math.log(prev[key] / row[key]) / math.log(ratio), 3)
            rows.append(row)
            print(", ".join(f"{k} {v}" for k, v in row.items()), flush=True)
            prev = row
        last = rows[-1]
        for key in ("e_u_L2", "e_u_H1", "e_p_L2"):
            got = last["order_" + key]
            what = f"{kind} {dim}D order {order} theta {theta:g}{' mutant ' + mutant if mutant else ''}: {key} order {got}"
            if mutant:  # the changed model must show in the pressure's order
                if key != "e_p_L2":
                    print(f"     {what} (reported)")
                    continue
                ok = got < 1
                print(f"{'ok  ' if ok else 'FAIL'} {what} (the scene's model differs from the forcing's: "
                      f"asserted < 1)")
                if not ok:
                    problems.append(f"mutant {mutant} {key}")
                continue
            e = expected(kind, order, theta, key)
            if e is None:
                print(f"     {what} (reported: the space error of the mesh is reached first)")
                continue
            ok = e[1] <= got <= e[2]
            print(f"{'ok  ' if ok else 'FAIL'} {what} (expected {e[0]}, asserted in [{e[1]:g}, {e[2]:g}])")
            if not ok:
                problems.append(f"{kind} {dim}D order {order} theta {theta:g} {key}")
    return finish(rows, csv_path or os.path.join(out, "mms_poro.csv"), problems, check)


def main():
    ap, c, s = study_parser([("--dim", int, 2), ("--n", int, 8), ("--order", int, 2), ("--dt", float, 0.05),
                             ("--theta", float, 1.0)])
    c.add_argument("--time", choices=["sine", "polynomial"], default="sine")
    s.add_argument("--mutants-only", action="store_true", help="only the ladders of the changed models")
    args = ap.parse_args()
    if args.cmd == "config":
        with open(args.out, "w") as f:
            f.write(config(args.dim, args.n, args.order, args.dt, args.theta, args.time))
        return 0
    return study(args.exe, args.out, args.quick, args.check, args.csv, args.mutants_only)


if __name__ == "__main__":
    sys.exit(main())
