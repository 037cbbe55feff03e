#!/usr/bin/env python3
"""A stiff flat punch on a poroelastic layer (configs/contact/poroelastic_punch.yaml): indented in
one step of 1 us and held, the layer drained beside the punch (drained_when_open) and at its sides.
At t = 0+ the fluid has had no time to move, so the layer responds as an incompressible solid
with the skeleton's shear modulus (configs/contact/punch_incompressible.yaml); as it drains the
punch force relaxes to that of the skeleton alone (configs/contact/punch_drained.yaml). Both
references are elastic solutions computed by poroheart on the same mesh.
Checks: the force after the last step (t = 2 s, some 40 drainage times) equals the drained one to
1e-6; the force after the first step is within 5 % of the incompressible one (the two discretise
the incompressible limit differently: the porous layer's equal-order u-p of Darcy flow against the
mixed solid's; their difference falls with h: 3.1 %, 2.2 %, 1.7 % at h = 0.5, 0.25, 0.125 mm,
docs/contact.md); the force falls monotonically in between, and the pore pressure under the punch
too (to 1e-8 of its start). With --csv, the force history.

With --refine FILE, the undrained force (the first step) and the incompressible one at h = 0.5,
0.25 and 0.125 mm into FILE.

  contact_punch.py EXE OUTDIR ROOT [--csv FILE] [--refine FILE]
"""
import csv
import os
import subprocess
import sys

from checks import report


def run(exe, out, root, name, sets=(), tag=""):
    rundir = os.path.join(out, name + tag)
    p = subprocess.run([exe, "run", os.path.join(root, "configs", "contact", name + ".yaml"), "-o", rundir, "--quiet",
                        "--overwrite"] + sum((["--set", x] for x in sets), []), capture_output=True, text=True, timeout=1200)
    if p.returncode != 0:
        print(f"FAIL {name}: exit {p.returncode}: {p.stderr.strip()}")
        print("0 passed, 1 failed")
        sys.exit(1)
    with open(os.path.join(rundir, "probes.csv")) as f:
        return list(csv.DictReader(f))


def main():
    args = sys.argv[1:]
    csv_out = args[args.index("--csv") + 1] if "--csv" in args else None
    exe, out, root = args[0], args[1], args[2]
    os.makedirs(out, exist_ok=True)
    rows = run(exe, out, root, "poroelastic_punch")
    drained = -float(run(exe, out, root, "punch_drained")[-1]["force.y"])
    undrained = -float(run(exe, out, root, "punch_incompressible")[-1]["force.y"])
    t = [float(r["time"]) for r in rows[1:]]
    F = [-float(r["force.y"]) for r in rows[1:]]
    p = [float(r["p_mid"]) for r in rows[1:]]
    print(f"punch force: first step (t = {t[0]:g} s) {F[0]:.4f}, incompressible {undrained:.4f}; "
          f"t = {t[-1]:g} s {F[-1]:.7f}, drained {drained:.7f}")
    checks = [
        (f"the force at t = {t[-1]:g} s, {F[-1]:.7f}, is the drained one {drained:.7f} to 1e-6",
         abs(F[-1] / drained - 1) <= 1e-6),
        (f"the force at t = 0+, {F[0]:.3f}, is within 5 % of the incompressible one {undrained:.3f} "
         f"({F[0] / undrained - 1:+.2%})", abs(F[0] / undrained - 1) <= 0.05),
        ("the force falls monotonically as the layer drains", all(b <= a + 1e-9 * a for a, b in zip(F, F[1:]))),
        ("the pore pressure under the punch falls monotonically (to 1e-8 of its start: the solver's noise once "
         "it has drained)", all(b <= a + 1e-8 * p[0] for a, b in zip(p, p[1:]))),
    ]
    if csv_out:
        with open(csv_out, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["time_s", "force", "p_mid_kPa", "force_incompressible", "force_drained"])
            for ti, Fi, pi in zip(t, F, p):
                w.writerow([f"{ti:.6g}", f"{Fi:.7f}", f"{pi:.6g}", f"{undrained:.6f}", f"{drained:.7f}"])
    if "--refine" in args:
        with open(args[args.index("--refine") + 1], "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["h_mm", "force_first_step", "force_incompressible", "difference"])
            for n in (1, 2, 4):
                mesh = f"mesh.parameters={{W: 30, H: 10, S: 10, nx: {60 * n}, ny: {20 * n}, ns: {12 * n}}}"
                first = -float(run(exe, out, root, "poroelastic_punch", [mesh, "time.t_end=1e-6", "time.dt=1e-6"],
                                   f"_n{n}")[-1]["force.y"])
                inc = -float(run(exe, out, root, "punch_incompressible", [mesh], f"_n{n}")[-1]["force.y"])
                w.writerow([0.5 / n, f"{first:.4f}", f"{inc:.4f}", f"{first / inc - 1:.4e}"])
                print(f"h = {0.5 / n}: first step {first:.4f}, incompressible {inc:.4f} ({first / inc - 1:+.2%})")
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
