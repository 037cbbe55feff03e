#!/usr/bin/env python3
"""The Niederer et al. 2011 table of docs/verification.md: activation times of all nine points
P1..P9 (ms) of the slab (configs/benchmarks/niederer.yaml) at dt = 0.01 ms, the time step of the
reproduction tables it is compared with, for structured Tet4 at dx 0.5, 0.2 and 0.1 mm, Tet4 at
dx 0.2 with the stimulus on the cells inside the cube ([0, 1.4]^3, the choice of fenicsx-beat's
demo), and Hex8 at dx 0.5 and 0.2. Writes OUT/niederer_table.csv after every run (dx 0.1 takes
about an hour on one core, so it runs last).

  tools/bench/niederer_table.py [--out DIR] [--exe build/poroheart] [--skip-finest]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

CELLS_INSIDE = "electrophysiology.stimuli.0.box={min: [0, 0, 0], max: [1.4, 1.4, 1.4]}"
RUNS = [  # (label, element, dx, extra --set)
    ("Tet4", "Tet4", 0.5, []),
    ("Hex8", "Hex8", 0.5, []),
    ("Tet4", "Tet4", 0.2, []),
    ("Tet4, stimulus on the cells inside the cube", "Tet4", 0.2, [CELLS_INSIDE]),
    ("Hex8", "Hex8", 0.2, []),
    ("Tet4", "Tet4", 0.1, []),
]
DT_MS = 0.01


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results"))
    ap.add_argument("--runs", default=os.path.join(common.ROOT, "out", "bench_niederer_table"))
    ap.add_argument("--exe", default=common.DEFAULT_EXE)
    ap.add_argument("--skip-finest", action="store_true", help="leave out dx 0.1 (an hour)")
    a = ap.parse_args()
    rows = []
    for label, element, dx, extra in RUNS:
        if a.skip_finest and dx < 0.2:
            continue
        rundir = os.path.join(a.runs, f"{element}_dx{dx:g}" + ("_cells" if extra else ""))
        sets = [f"mesh.parameters.h={dx}", f"mesh.parameters.tetrahedra={int(element == 'Tet4')}",
                f"electrophysiology.dt={DT_MS * 1e-3!r}", "output.vtu=false"] + extra
        res = common.run_poroheart(a.exe, common.config_path("niederer"), rundir, sets)
        s = res["summary"]
        if res["rc"] != 0 or not s:
            sys.exit(f"{label} dx {dx}: failed ({res['rc']}): {common.first_line(res['stderr'])}")
        row = {"mesh": label, "element": element, "dx_mm": dx, "dt_ms": DT_MS}
        row.update({f"P{i}_ms": round(s["probes"][f"activation_P{i}"] * 1e3, 3) for i in range(1, 10)})
        row.update(common.metrics(s))
        row["load_average"] = common.load_average()
        rows.append(row)
        print(f"  {label} dx {dx:g}: P8 {row['P8_ms']:.2f} ms, wall {row['wall_time_s']:.0f} s "
              f"[load {row['load_average']}]", flush=True)
        common.write_csv(os.path.join(a.out, "niederer_table.csv"), rows)


if __name__ == "__main__":
    main()
