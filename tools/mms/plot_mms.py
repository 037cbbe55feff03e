#!/usr/bin/env python3
"""Log-log plots of the manufactured-solution studies (tools/mms/*_mms.py study --csv): for each
CSV, NAME_convergence.png (each error against h, or against dt for the dt ladders) and NAME_work.png
(each error against the run's wall time), one line per ladder, the mutants dashed.

  plot_mms.py RESULTS_DIR      (reads mms_poro.csv, mms_incompressible.csv, mms_monodomain.csv there)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STUDIES = ["mms_poro", "mms_incompressible", "mms_monodomain"]
NAMES = {"e_u_L2": "u, L2", "e_u_H1": "u, H1 seminorm", "e_p_L2": "p, L2", "e_V_L2": "V, L2", "e_V_H1": "V, H1 seminorm"}


def ladders(rows):
    """Consecutive rows of one ladder: [(label, kind, mutant, rows)]."""
    out = []
    for r in rows:
        kind = r.get("ladder", "h")
        parts = [kind, f"{r['dim']}D"]
        if "order" in r:
            parts.append("Q1-Q1" if r.get("cells") == "tensor" else {"2": "Taylor-Hood", "1": "P1-P1"}[r["order"]])
        if "theta" in r:
            parts.append(f"theta {r['theta']}")
        if r.get("mutant"):
            parts.append(f"mutant {r['mutant']}")
        label = " ".join(parts)
        if out and out[-1][0] == label:
            out[-1][3].append(r)
        else:
            out.append((label, kind, bool(r.get("mutant")), [r]))
    return out


def plot(path, groups, norms, x_of, xlabel):
    fig, axes = plt.subplots(1, len(norms), figsize=(4.2 * len(norms), 4.0), squeeze=False)
    for ax, key in zip(axes[0], norms):
        for k, (label, kind, mutant, rows) in enumerate(groups):
            xs = [x_of(kind, r) for r in rows]
            ax.loglog(xs, [float(r[key]) for r in rows], ("--" if mutant else "-") + "os^vDxP*"[k % 8], label=label)
        ax.set_title(NAMES.get(key, key), fontsize=10)
        ax.set_xlabel(xlabel)
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("error")
    axes[0][-1].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    results = sys.argv[1]
    for name in STUDIES:
        path = os.path.join(results, name + ".csv")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            rows = list(csv.DictReader(f))
        norms = [k for k in rows[0] if k.startswith("e_")]
        groups = ladders(rows)
        plot(os.path.join(results, name + "_convergence.png"), groups, norms,
             lambda kind, r: float(r["dt"] if kind == "dt" else r["h"]), "h (mm), or dt (s) for the dt ladders")
        plot(os.path.join(results, name + "_work.png"), groups, norms, lambda kind, r: float(r["wall_time_s"]),
             "wall time (s, 1 process)")
        print(f"wrote {name}_convergence.png, {name}_work.png")


if __name__ == "__main__":
    main()
