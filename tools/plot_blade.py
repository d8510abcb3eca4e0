#!/usr/bin/python3
"""Standard plots of the ROTA blade analyses.

Usage: /usr/bin/python3 tools/plot_blade.py KIND DIR

Reads the CSV tables written by `rota static|modes|fan -o DIR` (src/rota/output/blade_output.cpp) and
writes, for KIND
  static  DIR/deflection.png   lag u2, flap u3 and elastic twist against r (from deflections.csv);
  modes   DIR/mode_shapes.png  flap, lag and torsion shapes of the first modes against r, one
                               panel each (from modes.csv and mode_shapes.csv);
  fan     DIR/fan.png          the fan diagram, frequency against rotor speed, with the 1/rev,
                               2/rev, ... rays (from fan.csv);
  hover   DIR/deflection.png   as `static`, and DIR/eigenvalues.png: the hover eigenvalues in the
                               complex plane (real against imaginary part, per rev), labelled,
                               the unstable half-plane shaded (from eigenvalues.csv);
  flight  DIR/tip_response.png  tip lag, flap and twist against azimuth (tip_response.csv),
          DIR/hub_loads.png     the N_b/rev (and 2 N_b/rev) hub shears and moments as bars,
                                nondimensional (hub_loads.csv), and, after `rota floquet`,
          DIR/floquet.png       the characteristic exponents in the complex plane (floquet.csv).
The length unit is taken from DIR/result.json when it is there. Exits with status 2 and a
one-line message on a missing or malformed file.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
from plot_common import branch_style, save  # noqa: E402

MAX_SHAPES = 6  # modes drawn in mode_shapes.png
MAX_RAYS = 20   # n/rev rays drawn in fan.png


class InputError(Exception):
    """A missing or malformed input file; the message names the file and the problem."""


def read_table(path, required):
    """Rows of a CSV file as dicts; every column of `required` must be in the header."""
    try:
        with open(path, newline="") as f:
            rows = [r for r in csv.reader(f) if r and any(c.strip() for c in r)]
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}")
    if not rows:
        raise InputError(f"{path} is empty")
    header = [c.strip() for c in rows[0]]
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError(f"{path}: missing column(s) {', '.join(missing)}")
    out = []
    for line, r in enumerate(rows[1:], start=2):
        if len(r) != len(header):
            raise InputError(f"{path}:{line}: {len(r)} fields, the header has {len(header)}")
        out.append((line, dict(zip(header, r))))
    return out


def number(row, column, path, line, allow_empty=False):
    text = row[column].strip()
    if allow_empty and text == "":
        return math.nan
    try:
        x = float(text)
    except ValueError:
        raise InputError(f"{path}:{line}: {column} is not a number: {text!r}")
    if not math.isfinite(x):
        raise InputError(f"{path}:{line}: {column} is not finite: {text!r}")
    return x


def length_unit(directory):
    """The length unit of the run ("m", "in"), or "" when result.json is missing or unreadable."""
    try:
        with open(os.path.join(directory, "result.json")) as f:
            return str(json.load(f)["units"]["length"])
    except (OSError, ValueError, KeyError, TypeError):
        return ""


def with_unit(name, unit):
    return f"{name} [{unit}]" if unit else name


# ---------------------------------------------------------------------------------------------


def plot_static(directory):
    path = os.path.join(directory, "deflections.csv")
    cols = ["r", "tip_part", "u2", "u3", "twist"]
    rows = read_table(path, cols)
    if not rows:
        raise InputError(f"{path} has no nodes")
    data = {c: [number(r, c, path, line) for line, r in rows] for c in cols}
    unit = length_unit(directory)
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 8.5), sharex=True)
    panels = [("u2", "lag deflection u2", unit, 1.0),
              ("u3", "flap deflection u3", unit, 1.0),
              ("twist", "elastic twist", "deg", 180.0 / math.pi)]
    straight = [i for i, t in enumerate(data["tip_part"]) if t == 0]
    tip = [i for i, t in enumerate(data["tip_part"]) if t != 0]
    if straight and tip:
        tip = [straight[-1]] + tip  # joined at the sweep junction
    for ax, (key, title, u, scale) in zip(axes, panels):
        for part, style, label in ((straight, "o-", "straight part"), (tip, "s--", "tip")):
            if part:
                ax.plot([data["r"][i] for i in part], [scale * data[key][i] for i in part], style,
                        color="C0" if part is straight else "C3", markersize=3, label=label)
        ax.set_ylabel(with_unit(title, u))
        ax.grid(True, alpha=0.3)
        ax.axhline(0.0, color="0.6", linewidth=0.8)
    if tip:
        axes[0].legend(loc="best", fontsize=8)
    axes[-1].set_xlabel(with_unit("radial station r", unit))
    fig.suptitle("Static equilibrium of the rotating blade")
    out = os.path.join(directory, "deflection.png")
    save(fig, out)
    return [out]


def plot_modes(directory):
    mpath = os.path.join(directory, "modes.csv")
    spath = os.path.join(directory, "mode_shapes.csv")
    modes = read_table(mpath, ["index", "label", "frequency_hz", "frequency_per_rev"])
    shapes = read_table(spath, ["mode", "r", "flap", "lag", "torsion"])
    info = {}
    for line, r in modes:
        index = int(number(r, "index", mpath, line))
        info[index] = (r["label"], number(r, "frequency_hz", mpath, line),
                       number(r, "frequency_per_rev", mpath, line, allow_empty=True))
    curves = {}
    for line, r in shapes:
        m = int(number(r, "mode", spath, line))
        c = curves.setdefault(m, {"r": [], "flap": [], "lag": [], "torsion": []})
        for key in c:
            c[key].append(number(r, key, spath, line))
    drawn = sorted(curves)[:MAX_SHAPES]
    if not drawn:
        raise InputError(f"{spath} has no mode shapes")
    unit = length_unit(directory)
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 9.0), sharex=True)
    for ax, key, title in zip(axes, ("flap", "lag", "torsion"),
                              ("flap w", "lag v", "torsion phi")):
        for k, m in enumerate(drawn):
            label, hz, per_rev = info.get(m, (f"mode {m}", math.nan, math.nan))
            text = f"{m}: {label}, {hz:.4g} Hz"
            if per_rev > 0:
                text += f" ({per_rev:.3g}/rev)"
            ax.plot(curves[m]["r"], curves[m][key], markersize=3, label=text, **branch_style(k))
        ax.set_ylabel(f"{title} (normalized)")
        ax.grid(True, alpha=0.3)
        ax.axhline(0.0, color="0.6", linewidth=0.8)
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, borderaxespad=0.0)
    axes[-1].set_xlabel(with_unit("radial station r", unit))
    fig.suptitle(f"Mode shapes of the rotating blade (first {len(drawn)} modes)")
    out = os.path.join(directory, "mode_shapes.png")
    save(fig, out)
    return [out]


def plot_fan(directory):
    path = os.path.join(directory, "fan.csv")
    rows = read_table(path, ["branch", "label", "rpm", "frequency_hz"])
    branches = {}
    for line, r in rows:
        b = int(number(r, "branch", path, line))
        entry = branches.setdefault(b, {"label": r["label"], "rpm": [], "hz": [], "modes": []})
        entry["modes"].append(r.get("mode_label") or "")
        entry["rpm"].append(number(r, "rpm", path, line))
        entry["hz"].append(number(r, "frequency_hz", path, line))
    if not branches:
        raise InputError(f"{path} has no rows")
    rpm_max = max(max(b["rpm"]) for b in branches.values())
    rpm_min = min(min(b["rpm"]) for b in branches.values())
    f_max = max(max(b["hz"]) for b in branches.values())
    fig, ax = plt.subplots(figsize=(8.0, 6.0))
    top = 1.05 * f_max if f_max > 0 else 1.0
    if rpm_max > 0:
        n_rays = min(MAX_RAYS, max(1, math.ceil(top / (rpm_max / 60.0))))
        for n in range(1, n_rays + 1):
            f_end = n * rpm_max / 60.0
            r_end = rpm_max if f_end <= top else top * 60.0 / n
            ax.plot([0.0, r_end], [0.0, n * r_end / 60.0], color="0.65", linestyle="--", linewidth=0.8)
            ax.annotate(f"{n}/rev", (r_end, n * r_end / 60.0), textcoords="offset points",
                        xytext=(2, 2), fontsize=7, color="0.45")
    for k, b in enumerate(sorted(branches)):
        br = branches[b]
        # a branch that changes character (a veering) is named by both: "1F -> 1L"
        last = br["modes"][-1] if br["modes"] else ""
        name = f"{br['label']} \u2192 {last}" if last and last[-1:] != br["label"][-1:] else br["label"]
        ax.plot(br["rpm"], br["hz"], markersize=2.5, label=name, **branch_style(k))
    ax.set_xlim(min(0.0, rpm_min), rpm_max * 1.05 if rpm_max > 0 else 1.0)
    ax.set_ylim(0.0, top)
    ax.set_xlabel("rotor speed [rpm]")
    ax.set_ylabel("frequency [Hz]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, borderaxespad=0.0)
    ax.set_title("Fan diagram (branches followed by mode-shape correlation)", pad=14)
    out = os.path.join(directory, "fan.png")
    save(fig, out)
    return [out]


MAX_EIGENVALUES = 12      # lowest-frequency eigenvalues drawn in eigenvalues.png


def plot_complex_plane(directory, csv_name, png_name, xlabel, title):
    """The first MAX_EIGENVALUES rows of DIR/csv_name (label, real_per_rev, imag_per_rev) in the
    complex plane, labelled, the unstable half-plane shaded."""
    path = os.path.join(directory, csv_name)
    rows = read_table(path, ["label", "real_per_rev", "imag_per_rev"])
    if not rows:
        raise InputError(f"{path} has no eigenvalues")
    rows = rows[:MAX_EIGENVALUES]
    re = [number(r, "real_per_rev", path, line) for line, r in rows]
    im = [number(r, "imag_per_rev", path, line) for line, r in rows]
    fig, ax = plt.subplots(figsize=(7.5, 6.0))
    left = min(min(re), 0.0)
    right = max(max(re), 0.0)
    pad = 0.1 * max(right - left, 0.05)
    ax.axvspan(0.0, right + pad, color="#f4cccc", alpha=0.5, label="unstable (real part > 0)")
    ax.axvline(0.0, color="0.4", linewidth=0.8)
    ax.plot(re, im, "o", color="C0")
    for (line, r), x, y in zip(rows, re, im):
        ax.annotate(r["label"], (x, y), textcoords="offset points", xytext=(4, 3), fontsize=8)
    ax.set_xlim(left - pad, right + pad)
    ax.set_ylim(0.0, 1.08 * max(max(im), 1e-3))
    ax.set_xlabel(xlabel)
    ax.set_ylabel("imaginary part [per rev]  (frequency)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title(title.format(n=len(rows)))
    out = os.path.join(directory, png_name)
    save(fig, out)
    return [out]


def plot_eigenvalues(directory):
    return plot_complex_plane(directory, "eigenvalues.csv", "eigenvalues.png",
                              "real part [per rev]  (damping, < 0 stable)", "Hover eigenvalues, lowest {n}")


def plot_hover(directory):
    return plot_static(directory) + plot_eigenvalues(directory)


def plot_tip_response(directory):
    path = os.path.join(directory, "tip_response.csv")
    cols = ["psi_deg", "lag", "flap", "twist"]
    rows = read_table(path, cols)
    if not rows:
        raise InputError(f"{path} has no azimuths")
    data = {c: [number(r, c, path, line) for line, r in rows] for c in cols}
    # close the revolution
    for c in cols:
        data[c].append(data[c][0] + (360.0 if c == "psi_deg" else 0.0))
    unit = length_unit(directory)
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 8.5), sharex=True)
    panels = [("lag", "tip lag u2", unit, 1.0), ("flap", "tip flap u3", unit, 1.0),
              ("twist", "tip elastic twist", "deg", 180.0 / math.pi)]
    for ax, (key, title, u, scale) in zip(axes, panels):
        ax.plot(data["psi_deg"], [scale * v for v in data[key]], "-", color="C0")
        ax.set_ylabel(with_unit(title, u))
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("azimuth psi [deg]  (0: over the tail, 90: advancing side)")
    axes[-1].set_xticks(range(0, 361, 45))
    fig.suptitle("Tip response in forward flight")
    out = os.path.join(directory, "tip_response.png")
    save(fig, out)
    return [out]


def plot_hub_loads(directory):
    path = os.path.join(directory, "hub_loads.csv")
    rows = read_table(path, ["harmonic", "load", "amplitude_nondimensional"])
    try:
        with open(os.path.join(directory, "result.json")) as f:
            blades = json.load(f)["rotor"]["blades"]
    except (OSError, KeyError, ValueError):
        blades = 4
    names = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    width = 0.38
    for k, p in enumerate((1, 2)):
        vals = []
        for n in names:
            v = [number(r, "amplitude_nondimensional", path, line) for line, r in rows
                 if r["harmonic"].strip() == str(p * blades) and r["load"].strip() == n]
            vals.append(v[0] if v else 0.0)
        ax.bar([i + (k - 0.5) * width for i in range(6)], vals, width, label=f"{p * blades}/rev")
    ax.set_xticks(range(6))
    ax.set_xticklabels(["Fx long.", "Fy lat.", "Fz vert.", "Mx roll", "My pitch", "Mz yaw"])
    ax.set_ylabel("amplitude / (m0 Omega^2 R^2), moments / (m0 Omega^2 R^3)")
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Vibratory hub loads (fixed frame)")
    out = os.path.join(directory, "hub_loads.png")
    save(fig, out)
    return [out]


def plot_floquet(directory):
    return plot_complex_plane(directory, "floquet.csv", "floquet.png",
                              "real part of the characteristic exponent [per rev]  (< 0 stable)",
                              "Floquet characteristic exponents, least damped {n}")


def plot_flight(directory):
    out = plot_tip_response(directory) + plot_hub_loads(directory)
    if os.path.exists(os.path.join(directory, "floquet.csv")):
        out += plot_floquet(directory)
    return out


KINDS = {"static": plot_static, "modes": plot_modes, "fan": plot_fan, "hover": plot_hover, "flight": plot_flight}


def main(argv):
    if len(argv) != 3 or argv[1] not in KINDS:
        raise InputError("usage: plot_blade.py static|modes|fan|hover|flight DIR")
    written = KINDS[argv[1]](argv[2])
    print("plot_blade.py: wrote " + ", ".join(written), file=sys.stderr)


if __name__ == "__main__":
    try:
        main(sys.argv)
    except InputError as e:
        print(f"plot_blade.py: error: {e}", file=sys.stderr)
        sys.exit(2)
