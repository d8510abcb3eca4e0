#!/usr/bin/python3
"""Plots of cases F1-F5 (the report's case list) from the runs of make_composite_results.sh: the two-cell
composite blade at mu = 0.3 against its horizontal- and vertical-wall ply angles, tip sweep and
tip anhedral.

  F1  f1_tip_response.png    tip lag, flap and twist against azimuth, baseline and one change each
  F2  f2_trim.png            trim variables against each parameter
  F3  f3_hub_loads.png       4/rev hub shears and moments against each parameter
  F4  f4_floquet.png         Floquet damping (real part per rev) of the first six modes
  F5  f5_sweep_and_ply.png   4/rev hub loads and Floquet damping against the horizontal- and
                             vertical-wall ply angle at tip sweep 0 and 20 deg

Usage: /usr/bin/python3 composite_plots.py RESULTS_DIR
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LOADS = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
MODES = ["1L", "1F", "2F", "1T", "2L", "3F"]  # the first six modes of the basis, by frequency in vacuo
STUDIES = [("lambda_h", "horizontal-wall ply angle $\\Lambda_h$ (deg)"),
           ("lambda_v", "vertical-wall ply angle $\\Lambda_v$ (deg)"),
           ("sweep", "tip sweep $\\Lambda_s$ (deg)"),
           ("anhedral", "tip anhedral $\\Lambda_a$ (deg)")]


def read_sweep(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(f)]
    return [r for r in rows if r["ok"] == "1"]


def column(rows, name):
    return [float(r[name]) if r.get(name, "") not in ("", None) else math.nan for r in rows]


def branch(rows, label):
    """The least-damped branch named `label` (or `label`_k): the locked flap pair has two."""
    names = [k[:-5] for k in rows[0] if k.endswith("_real") and (k[:-5] == label or k[:-5].startswith(label + "_"))]
    if not names:
        return None
    out = []
    for r in rows:
        v = [float(r[n + "_real"]) for n in names if r[n + "_real"] not in ("", "nan")]
        out.append(max(v) if v else math.nan)
    return out


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print("wrote", path)


def plot_f1(d):
    runs = [("baseline", "baseline", "k-"), ("lambda_h_p15", "$\\Lambda_h$ = +15", "C0-"),
            ("lambda_h_m15", "$\\Lambda_h$ = -15", "C0--"), ("lambda_v_p15", "$\\Lambda_v$ = +15", "C1-"),
            ("lambda_v_m15", "$\\Lambda_v$ = -15", "C1--"), ("sweep_10", "$\\Lambda_s$ = 10", "C2-"),
            ("sweep_20", "$\\Lambda_s$ = 20", "C2--"), ("anhedral_p10", "$\\Lambda_a$ = +10", "C3-"),
            ("anhedral_m10", "$\\Lambda_a$ = -10", "C3--")]
    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for name, text, style in runs:
        path = os.path.join(d, "f1", name + ".json")
        if not os.path.exists(path):
            continue
        tip = json.load(open(path))["tip_response"]
        psi = [t["psi_deg"] for t in tip] + [360.0]
        for ax, key, scale in zip(axes, ["lag", "flap", "twist"], [1.0, 1.0, 180.0 / math.pi]):
            v = [t[key] * scale for t in tip]
            ax.plot(psi, v + v[:1], style, label=text, lw=1.2)
    for ax, y in zip(axes, ["tip lag $u_2$ (m)", "tip flap $u_3$ (m)", "tip elastic twist (deg)"]):
        ax.set_ylabel(y)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("azimuth $\\psi$ (deg)")
    axes[-1].set_xticks(range(0, 361, 45))
    axes[0].legend(fontsize=7, ncol=3)
    axes[0].set_title("F1: two-cell composite blade, $\\mu$ = 0.3: tip response")
    save(fig, os.path.join(d, "f1_tip_response.png"))


def plot_f2(d):
    keys = [("collective_deg", "$\\theta_0$"), ("cyclic_cos_deg", "$\\theta_{1c}$"),
            ("cyclic_sin_deg", "$\\theta_{1s}$"), ("shaft_angle_deg", "$\\alpha_R$")]
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    for ax, (study, xlabel) in zip(axes.flat, STUDIES):
        rows = read_sweep(os.path.join(d, study, "sweep.csv"))
        x = column(rows, "value")
        for k, text in keys:
            ax.plot(x, column(rows, k), "-o", ms=3, label=text)
        ax2 = ax.twinx()
        ax2.plot(x, column(rows, "inflow"), "k:", label="$\\lambda$")
        ax2.set_ylabel("inflow $\\lambda$")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("deg")
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    fig.suptitle("F2: trim variables, $\\mu$ = 0.3")
    save(fig, os.path.join(d, "f2_trim.png"))


def plot_loads(ax, rows, xlabel, style="-o", suffix=""):
    x = column(rows, "value")
    for i, k in enumerate(LOADS):
        ax.plot(x, column(rows, k + "_nbrev"), style, ms=3, color="C%d" % i, label=k + suffix)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("4/rev amplitude / ($m_0\\Omega^2R^2$, $m_0\\Omega^2R^3$)")
    ax.grid(alpha=0.3)


def four_studies(d, plot, title, name):
    """One panel per parameter study, each drawn by plot(ax, rows, xlabel)."""
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    for ax, (study, xlabel) in zip(axes.flat, STUDIES):
        plot(ax, read_sweep(os.path.join(d, study, "sweep.csv")), xlabel)
    axes[0, 0].legend(fontsize=8, ncol=2)
    fig.suptitle(title)
    save(fig, os.path.join(d, name))


def plot_f3(d):
    four_studies(d, plot_loads, "F3: 4/rev hub shears and moments, $\\mu$ = 0.3", "f3_hub_loads.png")


def plot_damping(ax, rows, xlabel, style="-o", suffix=""):
    x = column(rows, "value")
    for i, m in enumerate(MODES):
        b = branch(rows, m)
        if b is not None:
            ax.plot(x, b, style, ms=3, color="C%d" % i, label=m + suffix)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("Re of characteristic exponent (1/rev)")
    ax.grid(alpha=0.3)


def plot_f4(d):
    four_studies(d, plot_damping, "F4: Floquet damping of the first six modes, $\\mu$ = 0.3", "f4_floquet.png")


def plot_f5(d):
    fig, axes = plt.subplots(2, 2, figsize=(12, 8))
    for col, (study, xlabel) in enumerate(STUDIES[:2]):
        straight = read_sweep(os.path.join(d, study, "sweep.csv"))
        swept = read_sweep(os.path.join(d, study + "_sweep20", "sweep.csv"))
        plot_loads(axes[0, col], straight, xlabel, "-o", " ($\\Lambda_s$ = 0)")
        plot_loads(axes[0, col], swept, xlabel, "--s", " ($\\Lambda_s$ = 20)")
        plot_damping(axes[1, col], straight, xlabel, "-o", " ($\\Lambda_s$ = 0)")
        plot_damping(axes[1, col], swept, xlabel, "--s", " ($\\Lambda_s$ = 20)")
        # with 20 deg of sweep, Lambda_h = +10 to +20 deg diverges (a real exponent of ~+9 per rev,
        # the rest unresolved bounds): kept off the scale so that the stable range can be read
        axes[1, col].set_ylim(-1.8, 0.5)
    axes[1, 0].text(12, 0.35, "divergence: Re > 0.5\n(off scale)", fontsize=7, ha="center", va="top")
    axes[0, 0].legend(fontsize=6, ncol=2)
    axes[1, 0].legend(fontsize=6, ncol=2)
    fig.suptitle("F5: tip sweep combined with ply orientation, $\\mu$ = 0.3 (solid: straight tip, dashed: 20 deg sweep)")
    save(fig, os.path.join(d, "f5_sweep_and_ply.png"))


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "results", "composite")
    plot_f1(d)
    plot_f2(d)
    plot_f3(d)
    plot_f4(d)
    plot_f5(d)


if __name__ == "__main__":
    main()
