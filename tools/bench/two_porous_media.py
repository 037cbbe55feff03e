#!/usr/bin/env python3
"""The seed's two porous media (configs/mesh_tying/two_porous_media.yaml): an outer porous body
with an inclined porous inclusion, meshed on their own and tied by dual mortar (the pore pressure
continuous), fluid taken in at the top. Runs it at the config's mesh (about 2800 Quad4) and at
half and double its cell sizes, and writes one row per run at t = 5: the cells, the wall time,
the pressures at the top and the centre, and the normal Darcy flux through the interface from
each side's own velocity (darcy_outflow probes: out of the inclusion, and out of the outer body
into it), their sum (zero for a conservative flux; it falls with h) relative to the fluid taken
in at the top (10 mm x 5 mm/s).

    tools/bench/two_porous_media.py [--quick] [--exe build/poroheart] [--out tools/bench/results]
                                    [--runs out/bench_two_porous_media]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

CONFIG = os.path.join(common.ROOT, "configs", "mesh_tying", "two_porous_media.yaml")
H_OUT, H_IN, INFLOW = 0.315, 0.22, 10.0 * 5.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="the coarse mesh and the config's only")
    ap.add_argument("--exe", default=common.DEFAULT_EXE)
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results"))
    ap.add_argument("--runs", default=os.path.join(common.ROOT, "out", "bench_two_porous_media"))
    a = ap.parse_args()
    factors = [2.0, 1.0] if a.quick else [2.0, 1.0, 0.5]
    rows = []
    for f in factors:
        run_dir = os.path.join(a.runs, f"h{f:g}")
        r = common.run_poroheart(a.exe, CONFIG, run_dir, [f"mesh.parameters={{h_out: {H_OUT * f!r}, h_in: {H_IN * f!r}}}",
                                                          "output.vtu=false"])
        if r["rc"] != 0 or r["summary"] is None:
            sys.exit(f"two_porous_media h x {f}: exit {r['rc']}: {common.first_line(r['stderr'])}")
        s = r["summary"]
        p = s["probes"]
        out_of, into = p["flux_out_inclusion"], p["flux_into_inclusion"]
        rows.append({"h_factor": f, "h_outer": H_OUT * f, "h_inclusion": H_IN * f,
                     "cells": int(sum(s["partition"]["cells"])),
                     **common.metrics(s), "p_top": p["p_top"], "p_centre": p["p_centre"],
                     "flux_out_of_inclusion": out_of, "flux_from_outer_into_inclusion": into,
                     "flux_mismatch_over_inflow": (out_of + into) / INFLOW, "outflow_bottom": p["outflow_bottom"]})
        print(rows[-1], flush=True)
    common.write_csv(os.path.join(a.out, "two_porous_media.csv"), rows)


if __name__ == "__main__":
    main()
