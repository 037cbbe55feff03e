#!/usr/bin/env python3
"""The guard of the engine's refactoring (issue 16): six coarse scenes (Land P1 and P2, Terzaghi,
Mandel, the Niederer slab, the porous heart) must give the probes recorded with the main of
2026-12-21 before the refactoring (commit f6bf853), every row and column to 1e-10 of the
column's largest magnitude (a vector probe's components: of the vector's, restart.column_scales;
the stress summed before its divergence on Tri3 moved Mandel's near-zero plate x-force by 2e-13
of the plate force, 1e-9 of its own largest value). Land P2 runs with Newton proper and LU, as
recorded (its config has since turned on Jacobian reuse and LDL^T, which change the last digits, not
the engine); the heart with LU, rtol 1e-6 and no predictor, as recorded (its config has since moved
to rtol 1e-5 with the dynamic predictor, which changes the probes by about rtol); Land P1 on the
Tet10 mesh and 4-point rule it was recorded with (its config has since moved to Hex27).

  probe_regression.py EXE OUTDIR ROOT            compare with tests/data/probe_regression/
  probe_regression.py EXE OUTDIR ROOT --record   write the reference files (with the old binary)
"""
import os
import shutil
import subprocess
import sys

from checks import report
from restart import close, csv_rows, rows

RTOL = 1e-10
CASES = {
    "land_p1": ("benchmarks/land_p1.yaml", ["mesh.parameters.N=20", "mesh.parameters.hexahedra=0", "solid.quadrature_degree=2",
                                            "time.dt=0.25", "solver.linear.refactor_after=0",
                                            "solver.linear.operator=assembled"]),
    "land_p2": ("benchmarks/land_p2.yaml", ["mesh.parameters.h=3", "solver.newton.jacobian_reuse=0",
                                                 "solver.linear.factorization=lu", "solver.linear.refactor_after=0",
                                                 "solver.linear.operator=assembled"]),
    "terzaghi": ("benchmarks/terzaghi.yaml", ["mesh.parameters.ny=20", "time.t_end=20"]),
    "mandel": ("benchmarks/mandel.yaml", ["mesh.parameters.nx=16", "mesh.parameters.ny=4", "mesh.order=1"]),
    "niederer": ("benchmarks/niederer.yaml", ["mesh.parameters.h=0.5", "time.t_end=0.04"]),
    "porous_heart": ("porous_heart.yaml", ["mesh.parameters.h=5", "time.dt=0.002", "time.t_end=0.3",
                                           "output.every=50", "solver.linear.factorization=lu",
                                           "solver.newton.rtol=1.0e-6", "solver.newton.predictor=false"]),
}


def main():
    exe, out, root = sys.argv[1:4]
    record = "--record" in sys.argv[4:]
    data = os.path.join(root, "tests", "data", "probe_regression")
    checks = []
    for name, (config, sets) in CASES.items():
        run = os.path.join(out, name)
        shutil.rmtree(run, ignore_errors=True)
        cmd = [exe, "run", os.path.join(root, "configs", config), "-o", run, "--quiet"]
        for s in sets:
            cmd += ["--set", s]
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        if p.returncode != 0:
            checks.append((f"{name}: exit {p.returncode}: {p.stderr.strip()[-300:]}", False))
            continue
        reference = os.path.join(data, name + ".csv")
        if record:
            shutil.copy(os.path.join(run, "probes.csv"), reference)
            print(f"{name}: recorded {len(rows(run))} probe rows in {reference}")
            continue
        with open(reference) as f, open(os.path.join(run, "probes.csv")) as g:
            header = f.readline()
            same_columns = header == g.readline()
        a, b = csv_rows(reference), rows(run)
        columns = header.strip().split(",")
        checks.append((f"{name}: {len(b)} probe rows ({'bit for bit' if a == b else 'not bit for bit'}) equal the "
                       f"recorded {len(a)} to {RTOL:g}, same columns", same_columns and close(a, b, RTOL, columns)))
    return report(checks) if not record or checks else 0


if __name__ == "__main__":
    sys.exit(main())
