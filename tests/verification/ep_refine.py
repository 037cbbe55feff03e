#!/usr/bin/env python3
"""The monodomain on its own refinement of a structured mesh is the monodomain on the mesh
generated at half the size: the Niederer slab (configs/benchmarks/niederer.yaml) of Hex8 cubes at
dx 1 mm refined once (electrophysiology.refine: 1) has the nodes and cells of the slab generated at
dx 0.5 mm, so the activation times of P1..P9 must agree to the CG tolerance (numbered apart, the
two runs differ only in round-off). Without the refinement the dx 1 mm slab gives another answer
(so the check can fail): P8 far from the 0.5 mm one. (Tetrahedra refine into other diagonals than
the generated slab's; tools/bench/niederer_refined.py compares those.)

  ep_refine.py EXE OUTDIR ROOT
"""
import json
import os
import sys

from checks import report, run_poroheart

SETS = ["output.vtu=false", "electrophysiology.linear_rtol=1e-12"]


def activation(exe, root, out, name, h, refine, tets):
    run = os.path.join(out, name)
    args = ["run", os.path.join(root, "configs", "benchmarks", "niederer.yaml"), "-o", run, "--quiet", "--overwrite",
            "--set", f"mesh.parameters.h={h}", "--set", f"mesh.parameters.tetrahedra={tets}",
            "--set", f"electrophysiology.refine={refine}"]
    for s in SETS:
        args += ["--set", s]
    run_poroheart(exe, *args)
    with open(os.path.join(run, "summary.json")) as f:
        s = json.load(f)
    return {k: v for k, v in s["probes"].items() if k.startswith("activation_P")}, s["electrophysiology_mesh"]


def main():
    exe, out, root = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    checks = []
    refined, m_ref = activation(exe, root, out, "hex8_dx1_refine1", 1.0, 1, 0)
    generated, m_gen = activation(exe, root, out, "hex8_dx0.5", 0.5, 0, 0)
    worst = max(abs(refined[k] - generated[k]) / generated[k] for k in generated)
    checks.append((f"Hex8 dx 1 refined once ({m_ref['nodes']} nodes, {m_ref['cells']} cells) against dx 0.5 generated "
                   f"({m_gen['nodes']}, {m_gen['cells']}): P8 {refined['activation_P8'] * 1e3:.4f} against "
                   f"{generated['activation_P8'] * 1e3:.4f} ms, P1..P9 within {worst:.1e} relative (<= 1e-8)",
                   m_ref["nodes"] == m_gen["nodes"] and m_ref["cells"] == m_gen["cells"]
                   and min(generated.values()) > 0 and worst <= 1e-8))
    coarse, _ = activation(exe, root, out, "hex8_dx1", 1.0, 0, 0)
    p8 = coarse["activation_P8"]
    checks.append((f"unrefined, dx 1 gives P8 {p8 * 1e3:.2f} ms (-1000: not reached), not the dx 0.5 "
                   f"{generated['activation_P8'] * 1e3:.2f} ms", abs(p8 - generated["activation_P8"]) > 0.05 * generated["activation_P8"]))
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
