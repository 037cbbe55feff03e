#!/usr/bin/env python3
"""The Niederer et al. 2011 slab (configs/benchmarks/niederer.yaml) with the monodomain on its own
refinement of the mesh (electrophysiology.refine): the activation times of P1..P9 at an EP h of
0.25 mm reached three ways, a structured Tet4 mesh generated at dx 0.25 and the dx 0.5 and dx 1
meshes refined once and twice, beside dx 1 and 0.5 unrefined and dx 1 refined once (how late the
front is at an EP h of 1 and 0.5 mm); dt 0.01 ms, as docs/verification.md's table. Refined, the coarse meshes must give the generated fine mesh's times (the slab's
structured tetrahedra refine into the same nodes, with other diagonals). Writes
OUT/niederer_refined.csv; about 7 min.

  tools/bench/niederer_refined.py [--out DIR] [--runs DIR] [--exe build/poroheart]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

RUNS = [(1.0, 0), (1.0, 1), (0.5, 0), (0.25, 0), (0.5, 1), (1.0, 2)]  # (dx of the mesh generated, refinements)
DT_MS = 0.01


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results"))
    ap.add_argument("--runs", default=os.path.join(common.ROOT, "out", "bench_niederer_refined"))
    ap.add_argument("--exe", default=common.DEFAULT_EXE)
    a = ap.parse_args()
    rows = []
    for dx, refine in RUNS:
        rundir = os.path.join(a.runs, f"dx{dx:g}_refine{refine}")
        sets = [f"mesh.parameters.h={dx}", "mesh.parameters.tetrahedra=1", f"electrophysiology.refine={refine}",
                f"electrophysiology.dt={DT_MS * 1e-3!r}", "output.vtu=false"]
        res = common.run_poroheart(a.exe, common.config_path("niederer"), rundir, sets)
        s = res["summary"]
        if res["rc"] != 0 or not s:
            sys.exit(f"dx {dx} refine {refine}: failed ({res['rc']}): {common.first_line(res['stderr'])}")
        row = {"mesh_dx_mm": dx, "refine": refine, "ep_dx_mm": dx / 2 ** refine, "dt_ms": DT_MS,
               "ep_nodes": s["electrophysiology_mesh"]["nodes"]}
        row.update({f"P{i}_ms": round(s["probes"][f"activation_P{i}"] * 1e3, 3) for i in range(1, 10)})
        row.update(common.metrics(s))
        rows.append(row)
        print(f"  dx {dx:g} refine {refine}: P8 {row['P8_ms']:.2f} ms, wall {row['wall_time_s']:.0f} s", flush=True)
        common.write_csv(os.path.join(a.out, "niederer_refined.csv"), rows)


if __name__ == "__main__":
    main()
