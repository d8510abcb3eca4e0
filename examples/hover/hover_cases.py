#!/usr/bin/python3
"""Regenerates the shipped results of the hover cases (docs/hover-cases.md): for each case the
sweeps (CSV, layout of `rota sweep -o DIR`/sweep.csv) and the plots (PNG), under
examples/hover/results/<case>/.

Usage: /usr/bin/python3 examples/hover/hover_cases.py [CASE ...] [--rota PATH] [--jobs N] [--plots-only]
  CASE: v1_v2 v3 v4 h3 h4 h5 h6 h7 (default: all). --rota defaults to $ROTA or build/rota.
  --plots-only redraws the plots from the CSV files already there.

Each sweep runs `rota hover --json` at every value (hover_sweep.py): `rota sweep` cannot tie the
several numbers of a ply angle (top +L, bottom -L), and names its branches by the kinetic-energy
labels, which in hover can mislead. The `rota sweep` command of each single-number sweep is in
the header of its case file.
"""
import argparse
import csv
import math
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ beside the examples
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "tools"))
import hover_sweep as hs  # noqa: E402
import plot_common  # noqa: E402  (selects the file-only backend before pyplot is imported)
import matplotlib.pyplot as plt  # noqa: E402

RESULTS = os.path.join(HERE, "results")
DPI = 110  # the shipped PNGs are kept small


def save(fig, path):
    """As plot_common.save (through a temporary file), at DPI."""
    tmp = f"{path}.tmp{os.getpid()}.png"
    try:
        fig.savefig(tmp, dpi=DPI, bbox_inches="tight", pad_inches=0.15)
        os.replace(tmp, path)
    finally:
        plt.close(fig)
        if os.path.exists(tmp):
            os.remove(tmp)
VPLY = "sections.spar.walls.right.*.angle,-sections.spar.walls.left.*.angle"
VPLY2 = VPLY + ",sections.spar.webs.0.plies.*.angle"
HPLY = "sections.spar.walls.top.*.angle,-sections.spar.walls.bottom.*.angle"
COLL = "hover.collective_deg"
RAD = 22.918311805232928  # 0.4 rad in degrees

# case: [(run name, case file, parameter, values A:B:N, branches followed)]
CASES = {
    "v1_v2": [("stiff", "hodges_ormiston_stiff_inplane.yaml", COLL, f"0:{RAD}:21", 6),
              ("soft", "hodges_ormiston_soft_inplane.yaml", COLL, f"0:{RAD}:21", 6)],
    "v3": [("not_used", "hodges_ormiston_axial_mode_not_used.yaml", COLL, f"0:{RAD}:21", 6),
           ("used", "hodges_ormiston_axial_mode_used.yaml", COLL, f"0:{RAD}:21", 6),
           ("full", "hodges_ormiston_stiff_inplane.yaml", COLL, f"0:{RAD}:21", 6)],
    "v4": [("vply_m30", "composite_single_cell_hover_vply_m30.yaml", "hover.ct_over_sigma", "0:0.1:21", 6),
           ("vply_0", "composite_single_cell_hover.yaml", "hover.ct_over_sigma", "0:0.1:21", 6),
           ("vply_p30", "composite_single_cell_hover_vply_p30.yaml", "hover.ct_over_sigma", "0:0.1:21", 6)],
    "h3": [("baseline", "uniform_soft_inplane_baseline.yaml", "blade.tip.sweep_deg", "0:40:21", 6),
           ("modified", "uniform_soft_inplane_torsion_3263.yaml", "blade.tip.sweep_deg", "0:40:21", 6)],
    "h4": [("baseline", "uniform_soft_inplane_baseline.yaml", "blade.tip.anhedral_deg", "-20:20:21", 6),
           ("modified", "uniform_soft_inplane_torsion_4340.yaml", "blade.tip.anhedral_deg", "-20:20:21", 6)],
    "h5": [("lambda_v", "composite_single_cell_hover.yaml", VPLY, "-90:90:73", 6),
           ("lambda_h", "composite_single_cell_hover.yaml", HPLY, "-90:90:73", 6)],
    "h6": [("sweep", "composite_two_cell_hover.yaml", "blade.tip.sweep_deg", "0:40:21", 6)],
    "h7": [("lambda_v", "composite_two_cell_hover.yaml", VPLY2, "-90:90:73", 6),
           ("lambda_h_sweep0", "composite_two_cell_hover.yaml", HPLY, "-90:90:73", 6),
           ("lambda_h_sweep20", "composite_two_cell_hover_sweep20.yaml", HPLY, "-90:90:73", 6)],
}


def csv_path(case, run):
    return os.path.join(RESULTS, case, f"{run}.csv")


def run_case(case, rota, jobs):
    os.makedirs(os.path.join(RESULTS, case), exist_ok=True)
    for run, yaml_file, param, values, n in CASES[case]:
        vals = hs.parse_values(values)
        points, branches = hs.sweep(os.path.join(HERE, yaml_file), param, vals, rota, jobs, n)
        hs.write_csv(csv_path(case, run), vals, points, branches)
        print(f"hover_cases.py: {case}/{run}.csv ({len(vals)} points)", file=sys.stderr)


def read(case, run):
    with open(csv_path(case, run)) as f:
        rows = list(csv.DictReader(f))

    def col(name):
        return [float(r[name]) if r.get(name, "") not in ("", None) else math.nan for r in rows]

    labels = [c[:-5] for c in rows[0] if c.endswith("_real")]
    return {"value": col("value"), "col": col, "branches": labels}


# ---------------------------------------------------------------- plotting helpers

STYLE = {"1L": "C0", "1F": "C1", "2F": "C2", "2L": "C3", "1T": "C4", "3F": "C5", "3L": "C6", "2T": "C7",
         "4F": "C8"}


def color(label):
    return STYLE.get(label.split("_")[0], "C9")


def branch_plot(ax, d, part, labels=None, style="-o", suffix="", ms=3, alpha=1.0):
    for b in d["branches"]:
        if labels and b not in labels:
            continue
        ax.plot(d["value"], d["col"](f"{b}_{part}"), style, color=color(b), markersize=ms, alpha=alpha,
                label=f"{b}{suffix}")


def finish(ax, xlabel, ylabel, zero=False, legend=True):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    if zero:
        ax.axhline(0.0, color="0.3", linewidth=0.9)
        lo, hi = ax.get_ylim()
        if hi > 0:
            ax.axhspan(0, hi, color="C3", alpha=0.07)
            ax.text(0.99, 0.98, "unstable", transform=ax.transAxes, ha="right", va="top", fontsize=8, color="C3")
        ax.set_ylim(lo, hi)
    if legend:
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)


def out(case, name):
    return os.path.join(RESULTS, case, name)


# ---------------------------------------------------------------- the cases' plots

def plot_v1_v2():
    st, so = read("v1_v2", "stiff"), read("v1_v2", "soft")
    R = 5.0
    fig, axes = plt.subplots(3, 1, figsize=(6.5, 8.0), sharex=True, layout="constrained")
    for d, name, ls in ((st, "stiff in-plane (lag 1.5/rev)", "-o"), (so, "soft in-plane (lag 0.7/rev)", "--s")):
        th = [math.radians(v) for v in d["value"]]
        axes[0].plot(th, [u / R for u in d["col"]("tip_u3")], ls, color="C1", markersize=3, label=name)
        axes[1].plot(th, [u / R for u in d["col"]("tip_u2")], ls, color="C0", markersize=3, label=name)
        axes[2].plot(th, d["col"]("tip_twist"), ls, color="C4", markersize=3, label=name)
    finish(axes[0], "", "tip flap deflection w/R")
    finish(axes[1], "", "tip lag deflection v/R (+ lead)")
    finish(axes[2], "collective pitch [rad]", "tip elastic twist [rad]")
    fig.suptitle("V1: nonlinear hover equilibrium of the Hodges-Ormiston blade (cf. report Fig. 8.1)", fontsize=10)
    save(fig, out("v1_v2", "v1_equilibrium.png"))

    fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.8), layout="constrained")
    for d, suffix, ls in ((st, " stiff", "-o"), (so, " soft", "--s")):
        th = [math.radians(v) for v in d["value"]]
        dd = dict(d, value=th)
        for ax, part in ((axes[0], "imag"), (axes[1], "real")):
            branch_plot(ax, dd, part, ["1L", "1F", "1T"], ls, suffix)
    finish(axes[0], "collective pitch [rad]", "imaginary part [per rev]")
    finish(axes[1], "collective pitch [rad]", "real part [per rev]", zero=True)
    fig.suptitle("V2: hover eigenvalues of the Hodges-Ormiston blade, lag, flap, torsion (cf. Figs. 8.2-8.3)",
                 fontsize=10)
    save(fig, out("v1_v2", "v2_eigenvalues.png"))


def plot_v3():
    nu, us, fu = read("v3", "not_used"), read("v3", "used"), read("v3", "full")
    fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.8), layout="constrained")
    for d, suffix, ls, a in ((us, " axial mode used", "-o", 1.0), (nu, " axial mode not used", "--s", 1.0),
                             (fu, " full FE (reference)", ":", 0.6)):
        dd = dict(d, value=[math.radians(v) for v in d["value"]])
        for ax, part in ((axes[0], "imag"), (axes[1], "real")):
            branch_plot(ax, dd, part, ["1L", "1F", "1T"], ls, suffix, alpha=a)
    finish(axes[0], "collective pitch [rad]", "imaginary part [per rev]", legend=False)
    finish(axes[1], "collective pitch [rad]", "real part [per rev]", zero=True, legend=False)
    axes[1].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    fig.suptitle("V3: effect of the axial mode, modal analysis with substitution (cf. Figs. 8.5-8.6)", fontsize=10)
    save(fig, out("v3", "v3_eigenvalues.png"))

    fig, ax = plt.subplots(figsize=(6.5, 4.2), layout="constrained")
    for d, name, ls in ((us, "axial mode used", "-o"), (nu, "axial mode not used", "--s")):
        th = [math.radians(v) for v in d["value"]]
        ax.plot(th, [u / 5.0 for u in d["col"]("tip_u3")], ls, color="C1", markersize=3, label="w/R, " + name)
        ax.plot(th, [10 * u / 5.0 for u in d["col"]("tip_u2")], ls, color="C0", markersize=3, label="10 v/R, " + name)
        ax.plot(th, [10 * t for t in d["col"]("tip_twist")], ls, color="C4", markersize=3,
                label="10 twist [rad], " + name)
    finish(ax, "collective pitch [rad]", "tip deflection")
    ax.set_title("V3: equilibrium (cf. Fig. 8.4; identical: ROTA's equilibrium is not modal)", fontsize=9)
    save(fig, out("v3", "v3_equilibrium.png"))


def plot_v4():
    fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.6), layout="constrained")
    for run, name, ls, c in (("vply_0", "ver. ply = 0 deg", "-o", "C0"), ("vply_p30", "ver. ply = +30 deg", "-^", "C3"),
                             ("vply_m30", "ver. ply = -30 deg", "-s", "C2")):
        d = read("v4", run)
        axes[0].plot(d["value"], d["col"]("1L_real"), ls, color=c, markersize=3, label=name)
        axes[1].plot(d["value"], d["col"]("1L_imag"), ls, color=c, markersize=3, label=name)
    finish(axes[0], "C_T / sigma", "real part of 1L (lag damping) [per rev]", zero=True)
    finish(axes[1], "C_T / sigma", "imaginary part of 1L [per rev]")
    fig.suptitle("V4: lag damping of the single-cell composite blade in hover (cf. Fig. 8.8)", fontsize=10)
    save(fig, out("v4", "v4_lag_damping.png"))


def coalescence(d, a, b):
    """Index of the closest approach of the frequencies of branches a and b."""
    ia, ib = d["col"](f"{a}_imag"), d["col"](f"{b}_imag")
    gaps = [abs(x - y) if math.isfinite(x - y) else math.inf for x, y in zip(ia, ib)]
    k = min(range(len(gaps)), key=lambda i: gaps[i])
    return k, gaps[k]


def plot_two_configs(case, runs, xlabel, title, marks=None):
    fig, axes = plt.subplots(2, 2, figsize=(11.0, 8.0), layout="constrained", sharex=True)
    for col, (run, name) in enumerate(runs):
        d = read(case, run)
        branch_plot(axes[0, col], d, "imag")
        branch_plot(axes[1, col], d, "real")
        if marks and run in marks:
            a, b = marks[run]
            k, gap = coalescence(d, a, b)
            for part, row in (("imag", 0), ("real", 1)):
                for lab in (a, b):
                    axes[row, col].plot([d["value"][k]], [d["col"](f"{lab}_{part}")[k]], "kx", markersize=9,
                                        markeredgewidth=2)
            # the coalescence, magnified
            ins = axes[0, col].inset_axes([0.42, 0.5, 0.55, 0.3])
            for lab in (a, b):
                ins.plot(d["value"], d["col"](f"{lab}_imag"), "-o", color=color(lab), markersize=2)
                ins.plot([d["value"][k]], [d["col"](f"{lab}_imag")[k]], "kx", markersize=7, markeredgewidth=1.5)
            ins.set_title(f"{a}, {b} magnified", fontsize=7)
            ins.tick_params(labelsize=6)
            ins.grid(True, alpha=0.3)
        finish(axes[0, col], "", "imaginary part [per rev]")
        axes[0, col].set_title(name, fontsize=9)
        finish(axes[1, col], xlabel, "real part [per rev]", zero=True, legend=False)
    fig.suptitle(title, fontsize=10)
    save(fig, out(case, f"{case}_eigenvalues.png"))


def plot_h3():
    plot_two_configs("h3", [("baseline", "baseline, torsion 5.0/rev (cf. Figs. 9.7-9.8)"),
                            ("modified", "modified torsion 3.263/rev (cf. Figs. 9.9-9.10); x: closest 1T-2F")],
                     "tip sweep [deg]", "H3: tip sweep, isotropic soft-in-plane blade, C_T/sigma = 0.07",
                     marks={"modified": ("1T", "2F")})


def plot_h4():
    plot_two_configs("h4", [("baseline", "baseline, torsion 5.0/rev (cf. Figs. 9.11-9.12)"),
                            ("modified", "modified torsion 4.340/rev (cf. Figs. 9.13-9.14)")],
                     "tip anhedral [deg] (positive up)", "H4: tip anhedral, isotropic soft-in-plane blade, "
                     "C_T/sigma = 0.07")


LOCUS_MARKS = (-90, -45, -30, -15, 0, 15, 30, 45, 90)


def locus(ax, d, b, color_, name, style="-o"):
    re, im = d["col"](f"{b}_real"), d["col"](f"{b}_imag")
    ax.plot(re, im, style, color=color_, markersize=2.5, label=name)
    for k, v in enumerate(d["value"]):
        if any(abs(v - m) < 1e-9 for m in LOCUS_MARKS) and math.isfinite(re[k]):
            ax.annotate(f"{v:g}", (re[k], im[k]), textcoords="offset points", xytext=(3, 3), fontsize=6.5,
                        color=color_)


def plot_loci(case, runs, modes, title, fname):
    fig, axes = plt.subplots(1, len(modes), figsize=(3.6 * len(modes), 4.8), layout="constrained")
    for ax, m in zip(axes, modes):
        for (run, name, c, st) in runs:
            d = read(case, run)
            if m in d["branches"]:
                locus(ax, d, m, c, name, st)
        lo, hi = ax.get_xlim()
        if lo < 0 < hi or hi - lo > abs(hi):  # zero in view, or near: draw the stability boundary
            ax.axvline(0.0, color="0.3", linewidth=0.9)
            lo, hi = ax.get_xlim()
            if hi > 0:
                ax.axvspan(0, hi, color="C3", alpha=0.07)
            ax.set_xlim(lo, hi)
        ax.set_title(f"root locus of {m}", fontsize=9)
        finish(ax, "real part [per rev]", "imaginary part [per rev]", legend=False)
    axes[0].legend(fontsize=7, loc="best")
    fig.suptitle(title, fontsize=10)
    save(fig, out(case, fname))


def plot_h5():
    plot_loci("h5", [("lambda_v", "vertical-wall ply angle (labels: deg)", "C0", "-o")], ["1L", "1F", "1T"],
              "H5: single-cell composite blade in hover, C_T/sigma = 0.07, vertical walls (cf. Figs. 9.15-9.17)",
              "h5_root_loci_lambda_v.png")
    plot_loci("h5", [("lambda_h", "horizontal-wall ply angle (labels: deg)", "C3", "-o")], ["1L", "1F", "1T"],
              "H5: single-cell composite blade in hover, C_T/sigma = 0.07, horizontal walls (cf. Figs. 9.18-9.20)",
              "h5_root_loci_lambda_h.png")


def plot_h6():
    d = read("h6", "sweep")
    fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.8), layout="constrained")
    branch_plot(axes[0], d, "imag")
    branch_plot(axes[1], d, "real")
    finish(axes[0], "tip sweep [deg]", "imaginary part [per rev]")
    finish(axes[1], "tip sweep [deg]", "real part [per rev]", zero=True, legend=False)
    fig.suptitle("H6: tip sweep, two-cell composite blade, zero ply angle, C_T/sigma = 0.07 (cf. Figs. 9.21-9.22)",
                 fontsize=10)
    save(fig, out("h6", "h6_eigenvalues.png"))


def plot_h7():
    plot_loci("h7", [("lambda_v", "vertical-wall ply angle, sweep 0 (labels: deg)", "C0", "-o")], ["1L", "1F", "1T"],
              "H7: two-cell composite blade in hover, C_T/sigma = 0.07, vertical walls (cf. Figs. 9.23-9.25)",
              "h7_root_loci_lambda_v.png")
    plot_loci("h7", [("lambda_h_sweep0", "Lambda_s = 0 deg", "C0", "-o"),
                     ("lambda_h_sweep20", "Lambda_s = 20 deg", "C3", "-s")], ["1L", "1F", "1T", "2F"],
              "H7: two-cell composite blade in hover, C_T/sigma = 0.07, horizontal-wall ply angle (labels: deg) "
              "(cf. Figs. 9.26-9.29)", "h7_root_loci_lambda_h.png")
    # the real parts against the ply angle: which angles remove the sweep-induced instability
    fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.6), layout="constrained")
    for ax, run, name in ((axes[0], "lambda_h_sweep0", "Lambda_s = 0 deg"),
                          (axes[1], "lambda_h_sweep20", "Lambda_s = 20 deg")):
        d = read("h7", run)
        branch_plot(ax, d, "real")
        ax.set_title(name, fontsize=9)
        finish(ax, "horizontal-wall ply angle [deg]", "real part [per rev]", zero=True)
    fig.suptitle("H7: real parts against the horizontal-wall ply angle, two-cell blade", fontsize=10)
    save(fig, out("h7", "h7_real_lambda_h.png"))


PLOTS = {"v1_v2": plot_v1_v2, "v3": plot_v3, "v4": plot_v4, "h3": plot_h3, "h4": plot_h4, "h5": plot_h5,
         "h6": plot_h6, "h7": plot_h7}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cases", nargs="*", default=list(CASES))
    ap.add_argument("--rota", default=os.environ.get("ROTA", os.path.join(os.path.dirname(os.path.dirname(HERE)),
                                                                          "build", "rota")))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--plots-only", action="store_true")
    a = ap.parse_args()
    for c in a.cases:
        if c not in CASES:
            sys.exit(f"hover_cases.py: unknown case {c}; one of {', '.join(CASES)}")
        if not a.plots_only:
            run_case(c, a.rota, a.jobs)
        PLOTS[c]()


if __name__ == "__main__":
    main()
