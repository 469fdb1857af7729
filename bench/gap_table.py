#!/usr/bin/env python3
"""The table of nhmd_gap_bench (--benchmark_out=FILE --benchmark_out_format=json): per case and
method (nhmd, tetgen, tetgen_q, gmsh) the cells per type, Verdict's scaled Jacobian (sj, min and mean),
Gmsh's whole-cell minJ/maxJ bound (jr, min), the median time per fill over the repetitions,
and the ratios against nhmd in the same run (cells, time: method / nhmd; mean sj: nhmd /
method, so > 1 means nhmd better). A fill that does not fill the gap (fills_gap 0) is marked.
Standard library only."""
import json
import re
import statistics
import sys
from collections import defaultdict

SCALE = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
METHODS = ("nhmd", "tetgen", "tetgen_q", "gmsh")


def cpu(c, wall):
    """CPU ms per fill: the peers' own; for nhmd the front's wall time scaled by the whole
    insertion's CPU / wall (marked ~: the phases are timed in wall time only)."""
    if "cpu_s" in c:
        return f"{c['cpu_s'] * 1e3:.1f}"
    if c.get("insert_s", 0) > 0 and "insert_cpu_s" in c:
        return f"~{wall * c['insert_cpu_s'] / c['insert_s'] * 1e3:.1f}"
    return ""


def main(path):
    with open(path) as f:
        data = json.load(f)
    rows = defaultdict(list)  # (case, method) -> benchmark entries (repetitions)
    errors = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate":
            continue
        m = re.match(r"gap/([^/]+)/([^/]+)", b.get("run_name", b["name"]))
        if not m:
            continue
        key = (m.group(1), m.group(2))
        if b.get("error_occurred"):
            errors[key] = b.get("error_message", "?")
            continue
        rows[key].append(b)
    ctx = data.get("context", {})
    print(f"{path}: {ctx.get('date', '?')}, load avg {ctx.get('load_avg', '?')}, nhmd build {ctx.get('nhmd_build_type', '?')}")
    print("sj = Verdict's scaled Jacobian (corners, ideal cell 1); jr = min over the cells of the whole-cell")
    print("minJ/maxJ bound (geo::scaled_jacobian_bound: 1 for every tet); time = median per fill;")
    print("cpu = CPU ms per fill (nhmd ~: the front's wall time x the insertion's CPU/wall);")
    print("x nhmd = method / nhmd (cells, wall time), nhmd / method (mean sj)")
    head = (f"{'case':7} {'method':8} {'hex':>6} {'prism':>6} {'pyr':>6} {'tet':>7} {'cells':>7} {'added':>6}"
            f" {'sj min':>7} {'sj mean':>7} {'jr min':>7} {'time ms':>9} {'cpu ms':>8} {'cells x':>8} {'time x':>8} {'sj x':>6}  note")
    print(head)
    cases = []
    for case, _ in list(rows) + list(errors):
        if case not in cases:
            cases.append(case)
    for case in cases:
        base = rows.get((case, "nhmd"))
        for method in METHODS:
            key = (case, method)
            if key in errors:
                print(f"{case:7} {method:8} ERROR: {errors[key]}")
                continue
            reps = rows.get(key)
            if not reps:
                continue
            c = reps[0]
            t = statistics.median(r["real_time"] * SCALE[r["time_unit"]] for r in reps)
            ratios = ""
            if base and method != "nhmd":
                b = base[0]
                tb = statistics.median(r["real_time"] * SCALE[r["time_unit"]] for r in base)
                ratios = (f" {c['cells'] / b['cells']:>8.2f} {t / tb:>8.2f}"
                          f" {b['sj_mean'] / c['sj_mean'] if c['sj_mean'] > 0 else float('nan'):>6.2f}")
            else:
                ratios = f" {'':>8} {'':>8} {'':>6}"
            note = ""
            if c.get("fills_gap", 0) != 1:
                bad = []
                if c.get("non_positive", 0):
                    bad.append(f"{int(c['non_positive'])} cells inverted somewhere (jr <= 0)")
                if c.get("volume_rel_err", 0) > 1e-9:
                    bad.append(f"volume off by {c['volume_rel_err']:.2%}")
                note = "NOT A VALID FILL: " + (", ".join(bad) if bad else "its open faces are not the gap's boundary") + ";"
            if c.get("gap_quads", 0):
                note += f" quads: {int(c.get('quads_as_quads', 0))} met by a quad, {int(c.get('quads_split', 0))} split"
            print(f"{case:7} {method:8} {int(c['hex']):>6} {int(c['prism']):>6} {int(c['pyramid']):>6} {int(c['tet']):>7}"
                  f" {int(c['cells']):>7} {int(c['interior_nodes']):>6} {c['sj_min']:>7.3f} {c['sj_mean']:>7.3f}"
                  f" {c['jr_min']:>7.3f} {t * 1e3:>9.1f} {cpu(c, t):>8}{ratios}  {note.strip()}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: gap_table.py RESULT.json [RESULT.json ...]")
    for i, p in enumerate(sys.argv[1:]):
        if i:
            print()
        main(p)
