#!/usr/bin/python3
"""Standard plots of a ROTA parameter sweep.

Usage: /usr/bin/python3 tools/plot_sweep.py DIR

Reads DIR/sweep.csv and DIR/result.json written by `rota sweep -o DIR`
(src/rota/output/sweep_output.cpp) and writes, when the analysis has eigenvalues,
  DIR/sweep_real.png   real part of each branch's eigenvalue (per rev) against the parameter;
  DIR/sweep_imag.png   imaginary part (frequency per rev) against the parameter;
  DIR/root_locus.png   imaginary against real part, a few points labelled with the parameter;
and otherwise
  DIR/sweep_scalars.png  each scalar result against the parameter, one panel each (also beside
                         the eigenvalue plots when the analysis has both, e.g. trim and hub
                         loads against the advance ratio).
Failed points are marked by dotted vertical lines. Exits with status 2 and a one-line message
on a missing or malformed file.
"""
import json
import math
import os
import sys

from plot_common import branch_style, save  # first: selects the file-only backend before pyplot is imported
import matplotlib.pyplot as plt  # noqa: E402
from plot_blade import InputError, number, read_table  # noqa: E402

MAX_SCALAR_PANELS = 8
LOCUS_LABELS = 4  # parameter values written along each branch of the root locus


def read_run(directory):
    """The parameter path and the analysis name from result.json (defaults when unreadable)."""
    try:
        with open(os.path.join(directory, "result.json")) as f:
            doc = json.load(f)
        return str(doc.get("param", "value")), str(doc.get("analysis", ""))
    except (OSError, ValueError, AttributeError):
        return "value", ""


def read_sweep(directory):
    """The sweep table: values, ok flags, scalar columns and branches {label: {real, imag}}."""
    path = os.path.join(directory, "sweep.csv")
    rows = read_table(path, ["value", "ok"])
    if not rows:
        raise InputError(f"{path} has no points")
    header = list(rows[0][1].keys())
    labels = [c[: -len("_imag")] for c in header
              if c.endswith("_imag") and c[: -len("_imag")] + "_real" in header]
    branch_columns = {f"{b}_{part}" for b in labels for part in ("real", "imag", "zeta", "mode")}
    scalars = [c for c in header if c not in ("value", "ok") and c not in branch_columns]

    def column(name):
        return [number(r, name, path, line, allow_empty=True) for line, r in rows]

    values = [number(r, "value", path, line) for line, r in rows]
    ok = [number(r, "ok", path, line) != 0 for line, r in rows]
    branches = {b: {"real": column(b + "_real"), "imag": column(b + "_imag"),
                    "mode": [(r.get(b + "_mode") or "").strip() for _, r in rows]} for b in labels}
    return values, ok, {s: column(s) for s in scalars}, branches


def legend_name(label, branch):
    """The branch's name, and the label of its mode at the last point when that is of another
    field (the branch changed character: modes that veer exchange their shapes): "1F -> 1T"."""
    modes = [m for m in branch.get("mode", []) if m]
    # the field letters only: a renumbering within one field (two flap modes passing in |s|) is no change
    return f"{label} \u2192 {modes[-1]}" if modes and modes[-1][-1:] != label.rstrip("_0123456789")[-1:] else label


def mark_failures(ax, values, ok):
    failed = [v for v, good in zip(values, ok) if not good]
    for k, v in enumerate(failed):
        ax.axvline(v, color="C3", linestyle=":", linewidth=1.0, label="failed point" if k == 0 else None)


def steady_limits(ax, ys):
    """A quantity that does not change (to rounding) is drawn as a flat line, not as its noise."""
    finite = [y for y in ys if math.isfinite(y)]
    if not finite:
        return
    lo, hi = min(finite), max(finite)
    scale = max(abs(lo), abs(hi))
    if hi - lo <= 1e-9 * scale or scale == 0:
        half = 0.05 * scale if scale > 0 else 1.0
        ax.set_ylim(lo - half, hi + half)
    ax.ticklabel_format(axis="y", useOffset=False)


def finish(ax, xlabel, ylabel):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)


def plot_against_parameter(directory, name, part, ylabel, values, ok, branches, param, title):
    fig, ax = plt.subplots(figsize=(8.0, 5.5))
    for k, (label, b) in enumerate(branches.items()):
        ax.plot(values, b[part], markersize=3, label=legend_name(label, b), **branch_style(k))
    mark_failures(ax, values, ok)
    if part == "real":
        ax.axhline(0.0, color="0.4", linewidth=0.9)  # the stability boundary
    finish(ax, param, ylabel)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, borderaxespad=0.0)
    ax.set_title(title)
    out = os.path.join(directory, name)
    save(fig, out)
    return out


def label_points(ax, xs, ys, values, color, spans):
    """Writes the parameter value beside a few points of a branch, evenly spread; a point too close
    to one already labelled (within 4 % of the plot's width and 3 % of its height) is skipped, so
    that a branch that hardly moves gets one label instead of a smudge."""
    good = [i for i in range(len(values)) if math.isfinite(xs[i]) and math.isfinite(ys[i])]
    if not good:
        return
    step = max(1, math.ceil(len(good) / LOCUS_LABELS))
    chosen = good[::step]
    if good[-1] not in chosen:
        chosen.append(good[-1])
    placed = []
    for i in reversed(chosen):  # the last value first: it shows where the branch ends
        if any(abs(xs[i] - x) < 0.04 * spans[0] and abs(ys[i] - y) < 0.03 * spans[1] for x, y in placed):
            continue
        placed.append((xs[i], ys[i]))
        ax.annotate(f"{values[i]:g}", (xs[i], ys[i]), textcoords="offset points", xytext=(4, 3),
                    fontsize=6.5, color=color)


def data_spans(branches):
    """The width and height of all the branches' points (1 where they have none)."""
    xs = [x for b in branches.values() for x in b["real"] if math.isfinite(x)]
    ys = [y for b in branches.values() for y in b["imag"] if math.isfinite(y)]
    span = lambda v: (max(v) - min(v)) if v and max(v) > min(v) else 1.0
    return span(xs), span(ys)


def plot_root_locus(directory, values, branches, param, title):
    fig, ax = plt.subplots(figsize=(8.0, 6.0))
    spans = data_spans(branches)
    for k, (label, b) in enumerate(branches.items()):
        style = branch_style(k)
        ax.plot(b["real"], b["imag"], markersize=3, label=legend_name(label, b), **style)
        label_points(ax, b["real"], b["imag"], values, style["color"], spans)
    ax.axvline(0.0, color="0.4", linewidth=0.9)
    finish(ax, "real part [per rev]", "imaginary part [per rev]")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, borderaxespad=0.0)
    ax.set_title(f"{title}: root locus (labels: {param})")
    out = os.path.join(directory, "root_locus.png")
    save(fig, out)
    return out


def plot_scalars(directory, values, ok, scalars, param, title):
    names = list(scalars)[:MAX_SCALAR_PANELS]
    if not names:
        raise InputError(f"{os.path.join(directory, 'sweep.csv')} has neither scalars nor branches")
    fig, axes = plt.subplots(len(names), 1, figsize=(7.5, 1.8 * len(names) + 0.8), sharex=True, squeeze=False,
                             layout="constrained")
    for ax, name in zip(axes[:, 0], names):
        ax.plot(values, scalars[name], "-o", color="C0", markersize=3)
        steady_limits(ax, scalars[name])
        mark_failures(ax, values, ok)
        finish(ax, "", name)
    axes[-1, 0].set_xlabel(param)
    if not all(ok):
        axes[0, 0].legend(loc="best", fontsize=8)
    fig.suptitle(title)
    out = os.path.join(directory, "sweep_scalars.png")
    save(fig, out)
    return [out]


def main(argv):
    if len(argv) != 2:
        raise InputError("usage: plot_sweep.py DIR")
    directory = argv[1]
    param, analysis = read_run(directory)
    values, ok, scalars, branches = read_sweep(directory)
    title = f"{analysis} sweep of {param}" if analysis else f"sweep of {param}"
    if not branches:
        return plot_scalars(directory, values, ok, scalars, param, title)
    out = [
        plot_against_parameter(directory, "sweep_real.png", "real", "real part of the eigenvalue [per rev]",
                               values, ok, branches, param, title),
        plot_against_parameter(directory, "sweep_imag.png", "imag", "imaginary part (frequency) [per rev]",
                               values, ok, branches, param, title),
        plot_root_locus(directory, values, branches, param, title),
    ]
    if scalars:  # e.g. the trim variables and hub loads of a forward-flight sweep
        out.append(plot_scalars(directory, values, ok, scalars, param, title)[0])
    return out


if __name__ == "__main__":
    try:
        written = main(sys.argv)
        print("plot_sweep.py: wrote " + ", ".join(written), file=sys.stderr)
    except InputError as e:
        print(f"plot_sweep.py: error: {e}", file=sys.stderr)
        sys.exit(2)
