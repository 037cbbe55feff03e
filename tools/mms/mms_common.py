"""Shared by the manufactured-solution scripts (poro_mms.py, incompressible_mms.py,
monodomain_mms.py): sympy -> muParser text, running one generated scene, and the end of a study
(the table, the verdict)."""
import csv
import json
import os
import subprocess
import sys

import sympy as sp


class MuParserPrinter(sp.printing.str.StrPrinter):
    """sympy -> muParser: ^ for powers, pi, full-precision numbers."""

    def _print_Pow(self, e):
        if e.exp == sp.Rational(1, 2):
            return f"sqrt({self._print(e.base)})"
        return f"({self._print(e.base)})^({self._print(e.exp)})"

    def _print_Pi(self, e):
        return "pi"

    def _print_Float(self, e):
        return repr(float(e))

    def _print_Rational(self, e):
        return f"({e.p}/{e.q})"

    def _print_Exp1(self, e):
        return "_e"


def mu_text(e):
    """One muParser expression; common subexpressions named first (c0 = ...; c1 = ...; value)."""
    printer = MuParserPrinter()
    parts, (value,) = sp.cse([e], symbols=sp.numbered_symbols("c"))
    return "; ".join([f"{name} = {printer.doprint(v)}" for name, v in parts] + [printer.doprint(value)])


def q(s):
    return json.dumps(s)  # a YAML double-quoted string


def run_scene(exe, out, name, text):
    """Writes OUT/NAME.yaml, runs it into OUT/NAME; returns its summary.json (exits on failure)."""
    os.makedirs(out, exist_ok=True)
    cfg = os.path.join(out, name + ".yaml")
    with open(cfg, "w") as f:
        f.write(text)
    p = subprocess.run([exe, "run", cfg, "-o", os.path.join(out, name), "--quiet", "--overwrite"],
                       capture_output=True, text=True, timeout=3000)
    if p.returncode != 0:
        sys.exit(f"FAIL {name}: exit {p.returncode}: {p.stderr.strip()[-3000:]}")
    with open(os.path.join(out, name, "summary.json")) as f:
        return json.load(f)


def error_probes(e):
    """The probes of the L2 and H1 errors of u and the L2 error of p against e's muParser texts
    (e["u"], e["grad"], e["p"])."""
    u = ", ".join(q(c) for c in e["u"])
    grad = ", ".join("[" + ", ".join(q(c) for c in row) + "]" for row in e["grad"])
    return f"""  - {{name: e_u_L2, type: error_norm, field: displacement, norm: L2, exact: [{u}]}}
  - {{name: e_u_H1, type: error_norm, field: displacement, norm: H1,
     gradient: [{grad}]}}
  - {{name: e_p_L2, type: error_norm, field: pressure, norm: L2, exact: {q(e["p"])}}}
"""


def check_order(what, got, expected, problems):
    """Prints whether the observed order `got` lies in expected = (order, lo, hi); a miss joins problems."""
    want, lo, hi = expected
    ok = lo <= got <= hi
    print(f"{'ok  ' if ok else 'FAIL'} {what} (expected {want}, asserted in [{lo:g}, {hi:g}])")
    if not ok:
        problems.append(what)


def check_mutant_order(what, got, asserted, problems):
    """A mutant's order: where asserted, it must have dropped below 1 (else it is reported)."""
    ok = not asserted or got < 1
    print(f"{'ok  ' if ok else 'FAIL'} {what}" + (" (asserted < 1)" if asserted else " (reported)"))
    if not ok:
        problems.append(what)


def finish(rows, csv_path, problems, check):
    """Writes the study's table, names the orders outside their range; the exit code."""
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    if problems:
        print(f"{len(problems)} orders outside their range: " + "; ".join(problems))
    return 1 if (check and problems) else 0


def study_parser(config_options):
    """The scripts' command line: `config [OPTIONS] -o FILE` (config_options: (flag, type, default))
    and `study EXE --out DIR [--quick] [--check] [--csv FILE]`; returns the parser and its two
    subparsers, for options of one script."""
    import argparse
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("config")
    for flag, kind, default in config_options:
        c.add_argument(flag, type=kind, default=default)
    c.add_argument("-o", "--out", required=True)
    s = sub.add_parser("study")
    s.add_argument("exe")
    s.add_argument("--out", required=True)
    s.add_argument("--quick", action="store_true")
    s.add_argument("--check", action="store_true")
    s.add_argument("--csv", help="the table (default: in OUT)")
    return ap, c, s
