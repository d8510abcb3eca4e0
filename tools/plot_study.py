#!/usr/bin/python3
"""Plots of the composite-blade parametric studies (docs/studies.md).

Usage: /usr/bin/python3 tools/plot_study.py CSV [CSV ...]

Each CSV is a table written by `rota_study` (study::write_study_csv): the first column is the
parameter (lambda_h_deg, lambda_v_deg, sweep_deg or anhedral_deg), then one column per mode
followed across the parameter, named by its label at the baseline ("1L", "1F", ...; frequency per
rev), then the columns "<label>_mode": the label of the followed mode at that value. For every
CSV this writes the PNG of the same name beside it: frequency per rev against the parameter, one
curve per mode; a point where the followed mode's own label differs from the curve's is circled
(the mode has changed character, e.g. at a veering). Exits with status 2 and a one-line message
on a missing or malformed file. Needs matplotlib only (no numpy).
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402


class InputError(Exception):
    """A missing or malformed input file; the message names the file and the problem."""


PARAMETERS = {
    "lambda_h_deg": ("horizontal-wall ply angle $\\Lambda_h$ [deg] (vertical walls 0)", 30),
    "lambda_v_deg": ("vertical-wall ply angle $\\Lambda_v$ [deg] (horizontal walls 0)", 30),
    "sweep_deg": ("tip sweep $\\Lambda_s$ [deg] (aft; tip 8 % R; zero ply angle)", 10),
    "anhedral_deg": ("tip anhedral $\\Lambda_a$ [deg] (positive up; tip 8 % R; zero ply angle)", 5),
}
BLADES = {"single_cell": "single-cell", "two_cell": "two-cell"}
STYLE = {"F": "-", "L": "--", "T": "-.", "A": ":"}


def read(path):
    try:
        with open(path, newline="") as f:
            rows = [r for r in csv.reader(f) if r and any(c.strip() for c in r)]
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}")
    if len(rows) < 2:
        raise InputError(f"{path}: no data rows")
    header = [c.strip() for c in rows[0]]
    parameter = header[0]
    if parameter not in PARAMETERS:
        raise InputError(f"{path}: unknown parameter column {parameter!r}")
    modes = [h for h in header[1:] if not h.endswith("_mode")]
    for m in modes:
        if m + "_mode" not in header:
            raise InputError(f"{path}: column {m} has no {m}_mode column")
    table = {h: [] for h in header}
    for line, r in enumerate(rows[1:], start=2):
        if len(r) != len(header):
            raise InputError(f"{path}:{line}: {len(r)} fields, the header has {len(header)}")
        for h, text in zip(header, r):
            text = text.strip()
            if h.endswith("_mode"):
                table[h].append(text)
                continue
            try:
                table[h].append(float(text) if text else math.nan)
            except ValueError:
                raise InputError(f"{path}:{line}: column {h}: {text!r} is not a number")
    return parameter, modes, table


def plot(path):
    parameter, modes, t = read(path)
    xlabel, tick = PARAMETERS[parameter]
    stem = os.path.splitext(os.path.basename(path))[0]
    blade = next((v for k, v in BLADES.items() if stem.startswith(k)), stem)
    x = t[parameter]
    fig, ax = plt.subplots(figsize=(7.0, 5.0))
    for i, m in enumerate(modes):
        y = t[m]
        kind = m[-1] if m[-1] in STYLE else "A"
        colour = f"C{i % 10}"
        ax.plot(x, y, STYLE[kind], marker="o", ms=3.5, color=colour, label=m)
        changed = [(xi, yi) for xi, yi, lab in zip(x, y, t[m + "_mode"]) if lab and lab != m]
        if changed:
            ax.plot([p[0] for p in changed], [p[1] for p in changed], "o", ms=9, mfc="none", color=colour)
        finite = [(xi, yi) for xi, yi in zip(x, y) if not math.isnan(yi)]
        if finite:
            ax.annotate(m, finite[-1], xytext=(4, 0), textcoords="offset points", va="center", fontsize=8,
                        color=colour)
    lo, hi = min(x), max(x)
    ax.set_xlim(lo, hi + 0.06 * (hi - lo))
    first = math.ceil(lo / tick) * tick
    ax.set_xticks([first + k * tick for k in range(int((hi - first) / tick + 1e-9) + 1)])
    ax.set_ylim(bottom=0)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("rotating natural frequency [per rev]")
    ax.set_title(f"{blade} composite blade: natural frequencies, hover rpm, in vacuo")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, title="mode (at 0)",
              title_fontsize=8)
    fig.text(0.01, 0.01, "circled: the followed mode's own label differs (change of character)",
             fontsize=7, color="0.4")
    fig.tight_layout()
    out = os.path.splitext(path)[0] + ".png"
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    try:
        for path in argv[1:]:
            print(plot(path), file=sys.stderr)
    except InputError as e:
        print(f"plot_study.py: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
