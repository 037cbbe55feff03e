#!/usr/bin/env python3
"""Newton strategies on the Land benchmarks (issue 22): the shipped configs of Problems 1-3, one
process, one run each, one after the other, with
  - solver.newton.jacobian_reuse = 0 (Newton proper), 0.1, 0.3 and 0.5 (modified Newton: the
    Jacobian and its LU kept while each step cuts the residual by that factor), and
  - with --kept-lu: Newton proper with the LU kept as GMRES's preconditioner
    (solver.linear.refactor_after 6, Krylov rtol 1e-3), at the shipped load steps and in one
    load step (time.dt = 1), with the shipped modified Newton and with Newton proper,
    and each shipped config as it is;
  - with --matrix-free: each shipped config (P1 at N = 40) against GMRES on the Jacobian's action
    by a difference of residuals (solver.linear.operator matrix_free) preconditioned by the kept
    factorisation, refactorised after refactor_after 6 or 3 Krylov iterations (rtol 1e-3 or 1e-2),
    without and with jacobian_reuse 0.3.
Records wall time, Newton and Krylov iterations, Jacobians, residuals and factorisations, the
assembly and solve times, and the results against Land et al. 2015's references (P1 tip z 4.17;
P2 endo / epi apex z -26.612 / -28.279; P3 -12.347 / -15.452).

    tools/bench/newton_reuse.py [--exe build/poroheart] [--out tools/bench/results/newton_reuse]
                                [--values 0,0.1,0.3,0.5] [--kept-lu | --matrix-free]

Results: OUT.csv and OUT.md.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

RESULTS = common.LAND_REFERENCES


# The strategies on the assembled Jacobian (the configs' matrix-free operator needs refactor_after).
ASSEMBLED = ["solver.linear.operator=assembled"]
KEPT_LU = ASSEMBLED + ["solver.linear.refactor_after=6", "solver.linear.rtol=1e-3"]


MATRIX_FREE = ["solver.linear.operator=matrix_free"]


def variants(args):
    """(label, --set list) per run."""
    if args.matrix_free:
        return [("shipped", [])] + [
            (f"matrix-free, refactor after {r}, Krylov rtol {t}, reuse {u}",
             MATRIX_FREE + [f"solver.linear.refactor_after={r}", f"solver.linear.rtol={t}",
                            f"solver.newton.jacobian_reuse={u}"])
            for r, t, u in [(6, "1e-3", 0), (3, "1e-2", 0), (6, "1e-3", 0.3), (3, "1e-2", 0.3)]]
    if not args.kept_lu:
        return [(f"jacobian_reuse {v}", ASSEMBLED + [f"solver.newton.jacobian_reuse={v}"])
                for v in args.values.split(",")]
    proper = ASSEMBLED + ["solver.newton.jacobian_reuse=0", "solver.linear.refactor_after=0"]
    return [("shipped", []),
            ("Newton, LU each iteration", proper),
            ("Newton, LU each iteration, 1 step", proper + ["time.dt=1"]),
            ("Newton, kept LU", ["solver.newton.jacobian_reuse=0"] + KEPT_LU),
            ("Newton, kept LU, 1 step", ["solver.newton.jacobian_reuse=0", "time.dt=1"] + KEPT_LU),
            ("modified Newton 0.3, kept LU", ["solver.newton.jacobian_reuse=0.3"] + KEPT_LU)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exe", default=common.DEFAULT_EXE)
    ap.add_argument("--out", default=os.path.join(common.ROOT, "tools", "bench", "results", "newton_reuse"))
    ap.add_argument("--values", default="0,0.1,0.3,0.5")
    ap.add_argument("--kept-lu", action="store_true", help="the kept-LU variants instead of the reuse factors")
    ap.add_argument("--matrix-free", action="store_true",
                    help="the shipped configs against matrix-free Newton-Krylov variants (P1 at N = 40)")
    args = ap.parse_args()
    work = os.path.join(common.ROOT, "out", "bench_newton_reuse")
    rows = []
    extra = {"land_p1": ["mesh.parameters.N=40"]} if args.matrix_free else {}
    for problem, results in RESULTS.items():
        for k, (label, sets) in enumerate(variants(args)):
            run = common.run_poroheart(args.exe, common.config_path(problem), os.path.join(work, f"{problem}_{k}"),
                                       sets + ["output.vtu=false"] + extra.get(problem, []))
            if run["rc"] != 0 or not run["summary"]:
                sys.exit(f"{problem} with {label} failed: {common.first_line(run['stderr'])}")
            s = run["summary"]
            row = {"problem": problem, "setting": label, **common.metrics(s),
                   "jacobians": s["assemblies"]["jacobian"], "residuals": s["assemblies"]["residual"],
                   "factorisations": s.get("factorisations"),
                   "assembly_s": round(s["timings"]["assembly"], 3), "solve_s": round(s["timings"]["solve"], 3)}
            for name, comp, ref in results:
                value = s["probes"][name][comp]
                row[f"{name}_z"] = value
                row[f"{name}_error"] = abs(value - ref)
            rows.append(row)
            print(f"{problem} {label}: {row['wall_time_s']:.2f} s, newton {row['newton_iterations']}, "
                  f"jacobians {row['jacobians']}, factorisations {row['factorisations']}", flush=True)
    common.write_csv(args.out + ".csv", rows)
    m = common.machine_info()
    with open(args.out + ".md", "w") as f:
        f.write(f"# Newton strategies on the Land benchmarks ({m['date']}, {m.get('Model name', '?')}, 1 process, "
                f"load {m['load_average']})\n\n")
        f.write("| problem | setting | wall time (s) | Newton its | Krylov its | Jacobians | residuals | "
                "factorisations | step cuts | assembly (s) | solve (s) | results (z, mm) |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            res = ", ".join(f"{n} {r[n + '_z']:.6f}" for n, _, _ in RESULTS[r["problem"]])
            f.write(f"| {r['problem']} | {r['setting']} | {r['wall_time_s']:.2f} | {r['newton_iterations']} | "
                    f"{r['linear_iterations']} | {r['jacobians']} | {r['residuals']} | {r['factorisations']} | "
                    f"{r['step_cuts']} | {r['assembly_s']:.2f} | {r['solve_s']:.2f} | {res} |\n")


if __name__ == "__main__":
    main()
