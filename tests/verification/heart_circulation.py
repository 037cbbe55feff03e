#!/usr/bin/env python3
"""The biventricle in the closed-loop circulation (configs/heart_circulation.yaml) on the coarse mesh
(h = 5), one beat, Newton to rtol 1e-9: the blood volume (cavities plus compartments) stays constant
after the preload to 1e-10 relative (the theta-step conserves it: coupling/circulation_step.hpp);
both ventricles eject (stroke volume > 1 mL); the LV volume holds to 0.1 % of its end-diastolic
volume over the isovolumic contraction (closed valves); no probe is NaN.

  heart_circulation.py EXE OUTDIR ROOT
"""
import math
import os
import subprocess
import sys

from checks import report

ROOT = sys.argv[3] if len(sys.argv) > 3 else "."
sys.path.insert(0, os.path.join(ROOT, "tools", "bench"))
import heart_circulation as hc  # noqa: E402


def main():
    exe, out, root = sys.argv[1], sys.argv[2], sys.argv[3]
    rundir = os.path.join(out, "heart_circulation_h5")
    cmd = [exe, "run", os.path.join(root, "configs", "heart_circulation.yaml"), "-o", rundir, "--quiet", "--overwrite",
           "--set", "mesh.parameters.h=5", "--set", "time.t_end=0.8", "--set", "output.vtu=false",
           "--set", "solver.newton.rtol=1e-9"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=1200)
    if p.returncode != 0:
        print(f"FAIL run: exit {p.returncode}: {p.stderr.strip()}")
        print("0 passed, 1 failed")
        return 1
    d = hc.read_probes(os.path.join(rundir, "probes.csv"))
    blood = [b for t, b in zip(d["time"], d["blood"]) if t > 0.1]
    drift = (max(blood) - min(blood)) / blood[0]
    beats = {r["ventricle"]: r for r in hc.beat_rows(d, 1)}
    dv, t0, t1 = hc.isovolumic_change(d)
    edv = beats["lv"]["EDV_mL"] * 1000
    finite = all(math.isfinite(x) for col in d.values() for x in col)
    checks = [
        (f"blood volume after the preload constant to {drift:.2e} relative (<= 1e-10)", drift <= 1e-10),
        (f"LV stroke volume {beats['lv']['SV_mL']:.2f} mL, RV {beats['rv']['SV_mL']:.2f} mL (both > 1 mL)",
         beats["lv"]["SV_mL"] > 1 and beats["rv"]["SV_mL"] > 1),
        (f"isovolumic contraction {t0:.3f}-{t1:.3f} s: the LV volume changes by {dv:.3f} mm^3 "
         f"({100 * dv / edv:.4f} % of the EDV; <= 0.1 %)", dv <= 1e-3 * edv),
        ("every probe finite", finite),
    ]
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
