#!/usr/bin/python3
"""The "summary of optimization results" tables of docs/optimization.md, in Markdown, from the
result.json files of `rota optimize -o` (examples/optimization/make_results.sh).

Usage: /usr/bin/python3 examples/optimization/summary.py RESULTS_DIR
"""
import json
import os
import sys

CASES = [("o1", "O1, configuration 1 (soft-in-plane)"), ("o2", "O2, configuration 2 (soft-in-plane, swept start)"),
         ("o3", "O3, configuration 3 (stiff-in-plane)")]
LOADS = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]


def load(d, name):
    p = os.path.join(d, name, "result.json")
    if not os.path.exists(p):
        return None
    with open(p) as f:
        return json.load(f)


def least(r):
    c = r["conditions"][0].get("least_damped")
    return f"{c['real_per_rev']:.4f} ({c['label']})" if c else "-"


def table(d, key, title):
    runs = [(j, load(d, f"{key}_{j}")) for j in ("j1", "j2")]
    runs = [(j, r) for j, r in runs if r]
    if not runs:
        return ""
    base = runs[0][1]["baseline"]
    names = list(base["design"].keys())
    out = [f"### {title}", "", "| | baseline | " + " | ".join(f"optimum {j.upper()}" for j, _ in runs) + " |",
           "|---|---:|" + "---:|" * len(runs)]
    for n in names:
        out.append(f"| {n} [deg] | {base['design'][n]:.2f} | " + " | ".join(f"{r['optimum']['design'][n]:.2f}" for _, r in runs) + " |")
    for k in LOADS:
        b = base["hub_loads"][k]
        cells = [f"{r['optimum']['hub_loads'][k]:.3e} ({100 * (r['optimum']['hub_loads'][k] / b - 1):+.0f} %)" for _, r in runs]
        out.append(f"| 4/rev {k} | {b:.3e} | " + " | ".join(cells) + " |")
    out.append("| objective J1 / J2 | 1 / 1 | " + " | ".join(f"{r['optimum']['objective']:.3f} ({j.upper()})" for j, r in runs) + " |")
    for i, c in enumerate(base["constraints"]):
        if c["name"].startswith("frequency") and "<=" in c["name"]:
            continue  # the same frequency as the lower bound's row
        label = c["name"].split(" >=")[0].split(" <=")[0]
        unit = "/rev"
        out.append(f"| {label} [{unit}] | {c['value']:.3f} | " +
                   " | ".join(f"{r['optimum']['constraints'][i]['value']:.3f}" for _, r in runs) + " |")
    out.append(f"| least-damped Floquet Re s [/rev] | {least(base)} | " + " | ".join(least(r["optimum"]) for _, r in runs) + " |")
    out.append("| iterations / evaluations | | " + " | ".join(f"{r['iterations']} / {r['evaluations']}" for _, r in runs) + " |")
    out.append("| stop | | " + " | ".join(r["reason"] for _, r in runs) + " |")
    out.append("| wall time | | " + " | ".join(f"{r['wall_time_s']:.0f} s" for _, r in runs) + " |")
    return "\n".join(out) + "\n"


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    for key, title in CASES:
        t = table(argv[1], key, title)
        if t:
            print(t)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
