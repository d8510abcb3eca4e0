#!/usr/bin/python3
"""Standard plots of a ROTA structural optimization.

Usage: /usr/bin/python3 tools/plot_optimization.py DIR

Reads DIR/result.json written by `rota optimize -o DIR` (apps/rota/cmd_optimize.cpp) and writes
  DIR/history.png    the objective and the largest constraint g (<= 0 feasible) by iteration;
  DIR/design.png     each design variable by iteration, its bounds dashed;
  DIR/hub_loads.png  the N_b/rev hub shears and moments (nondimensional), baseline beside optimum.
Failed trial designs are marked with crosses. Exits with status 2 and a one-line message on a
missing or malformed file.
"""
import json
import math
import os
import sys

from plot_common import save  # first: selects the file-only backend before pyplot is imported
import matplotlib.pyplot as plt  # noqa: E402

LOADS = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]


def finite(v):
    return v is not None and isinstance(v, (int, float)) and math.isfinite(v)


def history_plot(doc, path):
    hist = doc["history"]
    it = [h["iteration"] for h in hist]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    ok = [(h["iteration"], h["objective"], h["max_constraint"]) for h in hist if not h["failed"] and finite(h["objective"])]
    if ok:
        a1.plot([o[0] for o in ok], [o[1] for o in ok], "o-", color="C0")
        if any(finite(o[2]) for o in ok):
            a2.plot([o[0] for o in ok if finite(o[2])], [o[2] for o in ok if finite(o[2])], "s-", color="C3")
    for h in hist:
        if h["failed"]:
            a1.axvline(h["iteration"], color="0.6", linestyle=":")
            a1.plot([h["iteration"]], [a1.get_ylim()[0]], "x", color="k")
    a2.axhline(0.0, color="k", linewidth=0.8)
    a1.set_ylabel("objective J (baseline = 1)")
    a2.set_ylabel("largest constraint g")
    a2.set_xlabel("iteration")
    a1.set_title(f"{doc.get('case', '')}: {doc.get('algorithm', '')}, {doc.get('reason', '')}", fontsize=9)
    a1.grid(True, alpha=0.3)
    a2.grid(True, alpha=0.3)
    if it:
        a2.set_xlim(0.5, max(it) + 0.5)
    save(fig, path)


def design_plot(doc, path):
    variables = doc["variables"]
    hist = doc["history"]
    fig, axes = plt.subplots(len(variables), 1, figsize=(7, 1.9 * len(variables) + 0.6), sharex=True, squeeze=False)
    for ax, v in zip(axes[:, 0], variables):
        name = v["name"]
        pts = [(h["iteration"], h["design"][name]) for h in hist if name in h["design"]]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color="C2", markersize=4)
        fails = [(h["iteration"], h["design"][name]) for h in hist if h["failed"] and name in h["design"]]
        if fails:
            ax.plot([p[0] for p in fails], [p[1] for p in fails], "x", color="k")
        for b in (v["lower"], v["upper"]):
            ax.axhline(b, color="0.5", linestyle="--", linewidth=0.8)
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
    axes[-1, 0].set_xlabel("iteration")
    save(fig, path)


def hub_plot(doc, path):
    base, opt = doc["baseline"], doc["optimum"]
    if "hub_loads" not in base or "hub_loads" not in opt:
        return
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.8))
    for ax, names, title in ((a1, LOADS[:3], "hub shears"), (a2, LOADS[3:], "hub moments")):
        xs = range(len(names))
        ax.bar([x - 0.18 for x in xs], [base["hub_loads"][n] for n in names], width=0.36, label="baseline", color="0.6")
        ax.bar([x + 0.18 for x in xs], [opt["hub_loads"][n] for n in names], width=0.36, label="optimum", color="C0")
        ax.set_xticks(list(xs))
        ax.set_xticklabels(names)
        ax.set_title(f"N_b/rev {title} (nondimensional)", fontsize=9)
        ax.grid(True, axis="y", alpha=0.3)
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 2))
    a1.legend(fontsize=8)
    save(fig, path)


def main(argv):
    if len(argv) != 2:
        print("usage: plot_optimization.py DIR", file=sys.stderr)
        return 2
    d = argv[1]
    try:
        with open(os.path.join(d, "result.json")) as f:
            doc = json.load(f)
        doc["history"], doc["variables"], doc["baseline"], doc["optimum"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        print(f"plot_optimization.py: {d}/result.json: {e}", file=sys.stderr)
        return 2
    history_plot(doc, os.path.join(d, "history.png"))
    design_plot(doc, os.path.join(d, "design.png"))
    hub_plot(doc, os.path.join(d, "hub_loads.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
