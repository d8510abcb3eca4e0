#!/usr/bin/python3
"""Runs the section benchmark and prints its results as a Markdown table, with the growth
exponent of the solve time fitted from the smallest and largest mesh of each family:
p = log(t_large / t_small) / log(n_large / n_small), so t ~ n^p.

Usage: /usr/bin/python3 tools/bench_table.py BENCH_EXE [--large] [--filter REGEX] [--json FILE]
  BENCH_EXE  the bench_section executable (e.g. build/bench_section)
  --large    also run the 50k-element order-2 case (over two minutes by itself)
  --filter   passed on as --benchmark_filter, e.g. 'Chandra|/32/' for the quick cases only
  --json     read results from a saved --benchmark_format=json file instead of running
"""
import argparse
import json
import math
import re
import subprocess
import sys

TO_MS = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}


def run(exe, filter_regex, large):
    cmd = [exe, "--benchmark_format=json"] + (["--large"] if large else [])
    if filter_regex:
        cmd.append(f"--benchmark_filter={filter_regex}")
    try:
        done = subprocess.run(cmd, check=True, capture_output=True, text=True)
    except (OSError, subprocess.CalledProcessError) as e:
        sys.exit(f"bench_table.py: cannot run {exe}: {e}")
    return json.loads(done.stdout)


def rows(report):
    """(family, case, elements, DOFs, wall and CPU time in ms) of each measured run; the aggregates that
    ->Complexity() adds (BigO, RMS) are left out: the exponent is fitted below instead."""
    out = []
    for b in report["benchmarks"]:
        if b.get("run_type") == "aggregate":
            continue
        name = re.sub(r"/min_time:[0-9.]+|/iterations:\d+", "", b["name"])
        if b.get("error_occurred"):
            print(f"bench_table.py: {name} failed: {b.get('error_message', '?')}", file=sys.stderr)
            continue
        family = name.split("/")[0]
        unit = TO_MS[b.get("time_unit", "ns")]
        out.append((family, name, int(b.get("elements", 0)), int(b.get("DOFs", 0)),
                    b["real_time"] * unit, b["cpu_time"] * unit))
    return out


def exponents(table):
    """Growth exponent of each family with at least two mesh sizes."""
    fits = {}
    for family in sorted({r[0] for r in table}):
        runs = sorted((r for r in table if r[0] == family and r[2] > 0), key=lambda r: r[2])
        if len(runs) >= 2 and runs[-1][2] > runs[0][2]:
            small, large = runs[0], runs[-1]
            p = math.log(large[4] / small[4]) / math.log(large[2] / small[2])
            fits[family] = (p, small[2], large[2])
    return fits


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("exe", nargs="?", help="bench_section executable")
    parser.add_argument("--large", action="store_true", help="include the 50k order-2 case")
    parser.add_argument("--filter", default="", help="--benchmark_filter regex")
    parser.add_argument("--json", help="read a saved JSON report instead of running")
    args = parser.parse_args()
    if args.json:
        with open(args.json) as f:
            report = json.load(f)
    elif args.exe:
        report = run(args.exe, args.filter, args.large)
    else:
        parser.error("give the bench executable or --json FILE")

    table = rows(report)
    print("| case | elements | DOFs | time (ms) | CPU (ms) |")
    print("|---|---:|---:|---:|---:|")
    for _, name, elements, dofs, ms, cpu in table:
        print(f"| {name} | {elements} | {dofs} | {ms:.1f} | {cpu:.1f} |")
    print()
    for family, (p, n0, n1) in exponents(table).items():
        print(f"{family}: time ~ elements^{p:.2f} (fitted from {n0} to {n1} elements)")
    context = report.get("context", {})
    print(f"\n{context.get('num_cpus', '?')} CPUs at {context.get('mhz_per_cpu', '?')} MHz, "
          f"{context.get('date', '')}")


if __name__ == "__main__":
    main()
