#!/usr/bin/env python3
"""Dynamics: a stiff unit cube (mass m = rho V) on a normal spring (x0, stiffness k per area)
under a suddenly applied traction T on x1, free to slide on y0 and z0. It moves as a rigid
mass on a spring: x(t) = (T/k)(1 - cos(w t)), w = sqrt(k/m). The trapezoidal rule (theta = 0.5)
is second-order and does not damp; backward Euler (theta = 1) damps the oscillation. The
kinetic_energy probe v^T M v / 2 must follow m v(t)^2 / 2, v = (T/k) w sin(w t).
With a dashpot c on the spring (damping ratio z = c / (2 sqrt(k m)) = 0.1) it is the damped
oscillator m x'' + c x' + k x = T (per unit area; e.g. Meirovitch, Fundamentals of Vibrations,
sec. 3.5): x(t) = (T/k) (1 - exp(-z w t) (cos(w_d t) + z / sqrt(1 - z^2) sin(w_d t))),
w_d = w sqrt(1 - z^2), followed over three periods.

  oscillator.py EXE OUTDIR ROOT
"""
import csv
import math
import os
import sys

from checks import report, run_config

RHO, K, T = 1.0e-6, 1.0, 1.0e-3          # kg/mm^3, kPa/mm, kPa  -> w = 1000 rad/s
W = math.sqrt(K / RHO)
PERIOD = 2 * math.pi / W


ZETA = 0.1


def motion(t, zeta):
    wd = W * math.sqrt(1 - zeta ** 2)
    return T / K * (1 - math.exp(-zeta * W * t) * (math.cos(wd * t) + zeta / math.sqrt(1 - zeta ** 2) * math.sin(wd * t)))


def run(exe, out, root, theta, steps_per_period, zeta=0.0, periods=1):
    dt = PERIOD / steps_per_period
    damping = f", damping: {2 * zeta * math.sqrt(K * RHO)!r}" if zeta else ""
    rundir, _ = run_config(exe, out, f"osc_{theta}_{steps_per_period}_{zeta}", f"""name: oscillator
mesh: {{geo: {os.path.join(root, 'meshes', 'unit_box.geo')}, parameters: {{n: 1, hex: 1}}, order: 1}}
materials:
  - {{region: body, density: {RHO}, tissue: [{{type: neo_hooke, mu: 1.0e6, lambda: 1.0e6}}]}}
solid: {{dynamics: inertia}}
boundary_conditions:
  - {{surface: x0, type: spring, stiffness: {K}, direction: normal{damping}}}
  - {{surface: y0, type: dirichlet, components: [y]}}
  - {{surface: z0, type: dirichlet, components: [z]}}
  - {{surface: x1, type: traction, value: [{T}, 0, 0]}}
time: {{t_end: {periods * PERIOD}, dt: {dt}, theta: {theta}}}
solver: {{newton: {{rtol: 1.0e-10, atol: 1.0e-14}}}}
output: {{vtu: false}}
probes:
  - {{name: tip, type: displacement, point: [1, 0.5, 0.5]}}
  - {{name: kinetic, type: kinetic_energy}}
""")
    with open(os.path.join(rundir, "probes.csv")) as f:
        rows = list(csv.DictReader(f))
    # Largest error over the period against the analytic motion, relative to the amplitude.
    amp = 2 * T / K
    err = max(abs(float(r["tip.x"]) - motion(float(r["time"]), zeta)) for r in rows) / amp
    peak = max(float(r["tip.x"]) for r in rows) / amp
    # Kinetic energy of the unit-volume mass, relative to its largest value m (T w / k)^2 / 2.
    k_max = 0.5 * RHO * (T * W / K) ** 2
    k_err = max(abs(float(r["kinetic"]) - k_max * math.sin(W * float(r["time"])) ** 2) for r in rows) / k_max
    return err, peak, k_err


def main():
    exe, out, root = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    e100, p100, k100 = run(exe, out, root, 0.5, 100)
    e200, p200, k200 = run(exe, out, root, 0.5, 200)
    e_be, p_be, k_be = run(exe, out, root, 1.0, 100)
    d100, _, _ = run(exe, out, root, 0.5, 100, ZETA, 3)
    d200, _, _ = run(exe, out, root, 0.5, 200, ZETA, 3)
    order = math.log2(e100 / e200)
    d_order = math.log2(d100 / d200)
    checks = [
        (f"theta 0.5, 200 steps/period: max error {e200:.2e} of the amplitude (< 1e-3)", e200 < 1e-3),
        (f"theta 0.5: convergence order {order:.2f} (second order, 1.7 .. 2.3)", 1.7 < order < 2.3),
        (f"theta 0.5: peak {p200:.4f} of the amplitude (no damping, > 0.999)", p200 > 0.999),
        (f"theta 1.0: peak {p_be:.4f} of the amplitude (backward Euler damps: < 0.97 at 100 steps/period)", p_be < 0.97),
        (f"theta 0.5, 200 steps/period: kinetic energy within {k200:.2e} of m v^2/2 (< 1e-3 of its peak)", k200 < 1e-3),
        (f"theta 0.5: kinetic energy error {k100:.2e} at 100 steps/period, {k200:.2e} at 200 (second order: "
         f"ratio {k100 / k200:.2f} in 3.2 .. 5)", 3.2 < k100 / k200 < 5.0),
        (f"dashpot (damping ratio {ZETA}), theta 0.5, 200 steps/period: max error {d200:.2e} of the amplitude over "
         f"three periods (< 1e-3)", d200 < 1e-3),
        (f"dashpot: convergence order {d_order:.2f} (second order, 1.7 .. 2.3)", 1.7 < d_order < 2.3),
    ]
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
