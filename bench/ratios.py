#!/usr/bin/env python3
"""vtk_time / nhmd_time for every NHMD benchmark that has a VTK twin in a Google Benchmark JSON
file (--benchmark_out=FILE --benchmark_out_format=json). Uses the median when the run has
repetitions, else the single value. Standard library only."""
import json
import sys
from collections import defaultdict


def main(path):
    with open(path) as f:
        data = json.load(f)
    runs = defaultdict(list)  # name -> list of (real_time in ns, counters)
    medians = {}
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            print(f"ERROR {b['name']}: {b.get('error_message')}")
            continue
        t = b["real_time"] * scale[b["time_unit"]]
        name = b.get("run_name", b["name"])
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[name] = (t, b)
        else:
            runs[name].append((t, b))
    best = {}
    for name, rs in runs.items():
        best[name] = medians.get(name, sorted(rs, key=lambda r: r[0])[len(rs) // 2])
    print(f"{'benchmark':46} {'nhmd':>12} {'vtk':>12} {'vtk/nhmd':>9} {'vtk_serial/nhmd':>16}")
    for name in sorted(best):
        if not name.endswith("/nhmd"):
            continue
        stem = name[: -len("/nhmd")]
        t, b = best[name]
        row = f"{stem:46} {fmt(t):>12}"
        for twin in ("vtk", "vtk_serial"):
            if f"{stem}/{twin}" in best:
                tv = best[f"{stem}/{twin}"][0]
                row += f" {fmt(tv):>12}" if twin == "vtk" else ""
                row += f" {tv / t:>9.2f}" if twin == "vtk" else f" {tv / t:>16.2f}"
        print(row)
    print()
    print("bytes per hex (topology: NHMD 2nnz+N+7 integers; VTK links + 32-bit cell array)")
    for name in sorted(best):
        c = best[name][1]
        if name.startswith("build/") and "B_per_hex" in c and "/fresh/" in name:
            extra = f"  links only {c['links_B_per_hex']:.2f}" if "links_B_per_hex" in c else ""
            print(f"  {name:50} {c['B_per_hex']:7.2f} B/hex   heap held {c['heap_B_per_hex']:7.2f} B/hex{extra}")


def fmt(ns):
    for unit, s in (("s", 1e9), ("ms", 1e6), ("us", 1e3)):
        if ns >= s:
            return f"{ns / s:.3f} {unit}"
    return f"{ns:.1f} ns"


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: ratios.py RESULT.json")
    main(sys.argv[1])
