#!/usr/bin/env python3
"""An error in the cell stage of the monodomain on one rank stops every rank with the message
(no rank is left waiting in the diffusion solve): the Niederer slab at h = 1 mm with a tension
model driven by an expression that is NaN for x > 10 mm (sqrt of a negative number), which only
the nodes of one of two ranks reach. Run on 1 and on 2 ranks: each must exit 2 within the time
limit, naming the expression.
  ep_error_mpi.py EXE OUTDIR ROOT
"""
import os
import subprocess
import sys

from checks import report

EXPRESSION = "sqrt(10 - x) - 30"


def main():
    exe, out, root = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    config = os.path.join(root, "configs", "benchmarks", "niederer.yaml")
    sets = ["mesh.parameters.h=1", "time.t_end=0.001", "output.vtu=false",
            f"electrophysiology.tension_model={{type: seed_active_stress, signal: {{expression: '{EXPRESSION}'}}}}"]
    checks = []
    for ranks in (1, 2):
        cmd = [] if ranks == 1 else ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2"]
        cmd += [exe, "run", config, "-o", os.path.join(out, f"np{ranks}"), "--quiet", "--overwrite"]
        for s in sets:
            cmd += ["--set", s]
        try:
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
            rc, err = p.returncode, p.stderr.strip()
        except subprocess.TimeoutExpired:
            rc, err = "timeout", "no exit within 120 s (a rank left waiting?)"
        checks.append((f"np = {ranks}: exit {rc}, message: {err.splitlines()[0][:200] if err else '(none)'}",
                       rc == 2 and EXPRESSION in err))
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
