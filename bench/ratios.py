#!/usr/bin/env python3
"""vtk_time / nhmd_time for every NHMD benchmark that has a VTK twin in a Google Benchmark JSON
file (--benchmark_out=FILE --benchmark_out_format=json). Uses the fastest repetition (the "min"
aggregate that links_bench.cpp adds: on a shared machine it is the least disturbed one), else
the median of the repetitions. Standard library only."""
import json
import re
import sys
from collections import defaultdict


def stem(name):
    """build/n:100/ordered/fresh/nhmd/repeats:3/real_time -> build/n:100/ordered/fresh/nhmd"""
    return re.sub(r"/(repeats:\d+|real_time|iterations:\d+|min_time:[\d.]+)", "", name)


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
        name = stem(b.get("run_name", b["name"]))
        if b.get("run_type") == "aggregate":
            agg = b.get("aggregate_name")
            if agg == "min" or (agg == "median" and name not in medians):
                medians[name] = (t, b)
        else:
            runs[name].append((t, b))
    best = {}
    for name, rs in runs.items():
        best[name] = medians.get(name, sorted(rs, key=lambda r: r[0])[len(rs) // 2])
    print("ratio = vtk_time / nhmd_time (> 1: NHMD faster); real = wall clock, cpu = process CPU")
    print("time (summed over threads for the threaded VTK build)")
    print(f"{'benchmark':34} {'nhmd real':>11} {'twin':>10} {'twin real':>11} {'real ratio':>10} {'cpu ratio':>9}")
    for name in sorted(best):
        if not name.endswith("/nhmd"):
            continue
        base = name[: -len("/nhmd")]
        t, b = best[name]
        for twin in ("vtk", "vtk_serial"):
            if f"{base}/{twin}" not in best:
                continue
            tv, bv = best[f"{base}/{twin}"]
            cpu = cpu_ns(bv) / cpu_ns(b)
            print(f"{base:34} {fmt(t):>11} {twin:>10} {fmt(tv):>11} {tv / t:>10.2f} {cpu:>9.2f}")
    print()
    print("bytes per hex (topology: NHMD 2nnz+N+7 integers; VTK links + 32-bit cell array)")
    for name in sorted(best):
        c = best[name][1]
        if name.startswith("build/") and "B_per_hex" in c and "/fresh/" in name:
            extra = f"  links only {c['links_B_per_hex']:.2f}" if "links_B_per_hex" in c else ""
            print(f"  {name:50} {c['B_per_hex']:7.2f} B/hex   heap held {c['heap_B_per_hex']:7.2f} B/hex{extra}")


def cpu_ns(b):
    return b["cpu_time"] * {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]


def fmt(ns):
    for unit, s in (("s", 1e9), ("ms", 1e6), ("us", 1e3)):
        if ns >= s:
            return f"{ns / s:.3f} {unit}"
    return f"{ns:.1f} ns"


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: ratios.py RESULT.json")
    main(sys.argv[1])
