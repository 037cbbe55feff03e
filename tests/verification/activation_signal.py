#!/usr/bin/env python3
"""The seed's activation law driven by a given signal u (models/activation/activation_signal.hpp)
in a scene: the cube of activation.py (one Hex8, active stress along x, 1 ms steps). Checks that
  - an expression that writes the built-in curve and a table of it every 1 ms next to the config
    (a relative path; the steps fall on its rows) give the built-in run's tension to 1e-12 of sigma_0;
  - a travelling activation u = -30 + 35 (t > 0.1 x) (onset 0.1 s per mm) is integrated at each
    quadrature point (2 x 2 x 2 Gauss points, x = 1/2 -+ 1/(2 sqrt 3)): the probed region tension is
    their volume mean, the mean of the two backward-Euler recursions, to 1e-10 of sigma_0;
  - that run restarted from a checkpoint (the points' states) ends as the uninterrupted one, bit for bit.

  activation_signal.py EXE OUTDIR ROOT
"""
import csv
import math
import os
import subprocess
import sys

from activation import u_of
from checks import report, run_config

DT, T_END, SIGMA0 = 1e-3, 0.5, 400.0
CURVE = "-30 + 35*(0.5*tanh(t/1e-5)+0.5)*tanh(t/0.1)*exp(-(t/0.54)^20)"


def cube(root, signal="", t_end=T_END, checkpoint=""):
    return f"""name: cube
mesh: {{geo: {os.path.join(root, 'meshes', 'unit_box.geo')}, parameters: {{n: 1, hex: 1}}, order: 1}}
materials:
  - region: body
    fibers: {{f: [1, 0, 0]}}
    activation: {{type: seed_active_stress{signal}}}
    tissue: [{{type: neo_hooke, mu: 2000.0, lambda: 5000.0}}, {{type: active_fiber_stress}}]
boundary_conditions:
  - {{surface: x0, type: dirichlet, components: [x]}}
  - {{surface: y0, type: dirichlet, components: [y]}}
  - {{surface: z0, type: dirichlet, components: [z]}}
time: {{t_end: {t_end}, dt: {DT}}}
solver: {{newton: {{rtol: 1.0e-10, atol: 1.0e-12}}}}
output: {{vtu: false}}
{checkpoint}probes:
  - {{name: Ta, type: active_tension, region: body}}
  - {{name: end, type: displacement, point: [1, 0.5, 0.5]}}
"""


def probes(run):
    with open(os.path.join(run, "probes.csv")) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def worst(a, b, key="Ta"):
    return max(abs(x[key] - y[key]) for x, y in zip(a, b)) / SIGMA0 if len(a) == len(b) else math.inf


def main():
    exe, out, root = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    builtin = probes(run_config(exe, out, "builtin", cube(root))[0])
    expression = probes(run_config(exe, out, "expression", cube(root, f", signal: {{expression: '{CURVE}'}}"))[0])
    with open(os.path.join(out, "u_1ms.csv"), "w") as f:
        f.write("t (s),u (1/s)\n" + "".join(f"{k * DT!r},{u_of(k * DT)!r}\n" for k in range(round(0.9 / DT) + 1)))
    table = probes(run_config(exe, out, "table", cube(root, ", signal: {table: u_1ms.csv}"))[0])

    travel = ", signal: {expression: '-30 + 35*(t > 0.1*x)'}"
    every = "checkpoint: {every: 100}\n"  # (a checkpoint restarts modified Newton: the runs compared all write them)
    wave = probes(run_config(exe, out, "travelling", cube(root, travel, T_END, every))[0])
    xs = [0.5 - 0.5 / math.sqrt(3.0), 0.5 + 0.5 / math.sqrt(3.0)]
    sigma, mean_error = [0.0, 0.0], 0.0
    for prev, r in zip(wave, wave[1:]):
        dt = r["time"] - prev["time"]
        for i, x in enumerate(xs):
            u = 5.0 if r["time"] > 0.1 * x else -30.0
            sigma[i] = (sigma[i] / dt + SIGMA0 * max(u, 0.0)) / (1.0 / dt + abs(u))
        mean_error = max(mean_error, abs(r["Ta"] - 0.5 * (sigma[0] + sigma[1])) / SIGMA0)
    at = {round(r["time"], 6): r["Ta"] for r in wave}

    # Restart: the first 0.25 s with checkpoints, then continued from the last one to T_END.
    part = os.path.join(out, "travelling_restarted")
    run_config(exe, out, "travelling_restarted", cube(root, travel, 0.25, every))
    with open(os.path.join(out, "travelling_continued.yaml"), "w") as f:
        f.write(cube(root, travel, T_END, every))
    p = subprocess.run([exe, "run", os.path.join(out, "travelling_continued.yaml"), "-o", part, "--quiet", "--restart",
                        part], capture_output=True, text=True, timeout=300)
    restarted = probes(part) if p.returncode == 0 else []

    return report([
        (f"expression of the built-in curve: tension as the built-in run (worst {worst(expression, builtin):.1e} of "
         f"sigma_0 over {len(builtin) - 1} steps)", worst(expression, builtin) < 1e-12),
        (f"table of the curve every 1 ms (relative path): tension as the built-in run (worst "
         f"{worst(table, builtin):.1e})", worst(table, builtin) < 1e-12),
        (f"travelling activation: the region tension is the mean of the Gauss points' recursions (worst "
         f"{mean_error:.1e}); {at[0.05]:.1f} kPa at 0.05 s (the points at x < 0.5 activated), {at[0.1]:.1f} at 0.1 s",
         mean_error < 1e-10 and len(wave) == round(T_END / DT) + 1 and 0.0 < at[0.05] < 0.5 * at[0.1]),
        (f"travelling activation: the cube shortens along the fiber (u_x = {wave[-1]['end.x']:.4f} mm)",
         wave[-1]["end.x"] < -0.01),
        (f"restart from the 0.2 s checkpoint ends as the uninterrupted run: {len(restarted)} rows, "
         f"exit {p.returncode} {p.stderr.strip()[:200]}", restarted == wave),
    ])


if __name__ == "__main__":
    sys.exit(main())
