#!/usr/bin/python3
"""A hover parameter sweep by repeated `rota hover --json` runs, for what `rota sweep --analysis
hover` does not do: a parameter that is several numbers of the case at once (the antisymmetric
ply angles of a pair of box walls: top +L, bottom -L), and branches named after the rotating
modes in vacuo rather than by the kinetic-energy labels of `rota hover` (docs/hover-cases.md,
"Mode names"). For one number, `rota sweep` gives the same eigenvalues (checked for case H3).

Usage:
  /usr/bin/python3 examples/hover/hover_sweep.py CASE.yaml --param SPEC --values A:B:N -o DIR
      [--rota PATH] [--jobs N] [--modes N]

SPEC is one or more comma-separated case paths, each optionally prefixed by '-' (set to minus
the value): e.g. `blade.tip.sweep_deg`, or, for the horizontal-wall ply angle of a box,
`sections.spar.walls.top.*.angle,-sections.spar.walls.bottom.*.angle` ('*': every item of a
list). Paths are dot-separated as in `rota sweep --param` (list items by index from 0).

Writes DIR/sweep.csv in the layout of `rota sweep -o DIR` (value, ok, the scalars collective_deg,
ct_over_sigma, inflow, tip_u1, tip_u2, tip_u3, tip_twist, then <label>_real, <label>_imag,
<label>_zeta per branch). The eigenvalues are followed from point to point as branches (the JSON
of `rota hover` has no eigenvectors, so by the eigenvalue itself, extrapolated from the previous
points, and the flap/lag/torsion participations); a branch is named by its label at the first
value.
"""
import argparse
import concurrent.futures as cf
import copy
import itertools
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import re

import yaml


class Loader(yaml.SafeLoader):
    """YAML 1.2 numbers: PyYAML (YAML 1.1) reads 1.0e8 or 3e4 as strings."""


Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?[0-9][0-9_]*\.[0-9_]*(?:[eE][-+]?[0-9]+)?
    |[-+]?[0-9][0-9_]*[eE][-+]?[0-9]+
    |[-+]?\.[0-9_]+(?:[eE][-+]?[0-9]+)?
    |[-+]?\.(?:inf|Inf|INF)
    |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."))

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCALARS = ["collective_deg", "ct_over_sigma", "inflow", "tip_u1", "tip_u2", "tip_u3", "tip_twist"]


def parse_values(text):
    a, b, n = text.split(":")
    a, b, n = float(a), float(b), int(n)
    return [a] if n == 1 else [a + (b - a) * k / (n - 1) for k in range(n)]


def set_path(doc, path, value):
    parts = path.split(".")

    def walk(node, i):
        key = parts[i]
        last = i == len(parts) - 1
        if isinstance(node, list):
            items = range(len(node)) if key == "*" else [int(key)]
            for k in items:
                if last:
                    node[k] = value
                else:
                    walk(node[k], i + 1)
        elif isinstance(node, dict):
            if last:
                node[key] = value
            else:
                if key not in node:
                    raise KeyError(f"{path}: no key {key}")
                walk(node[key], i + 1)
        else:
            raise KeyError(f"{path}: {key} is not in a map or list")

    walk(doc, 0)


def edited(doc, spec, value):
    d = copy.deepcopy(doc)
    for p in spec.split(","):
        p = p.strip()
        sign = -1.0 if p.startswith("-") else 1.0
        set_path(d, p.lstrip("+-"), sign * value if value != 0 else 0.0)
    return d


def run_point(rota, case_dir, doc, spec, value):
    d = edited(doc, spec, value)
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", dir=case_dir, delete=False) as f:
        yaml.safe_dump(d, f, sort_keys=False)
        name = f.name
    try:
        p = subprocess.run([rota, "hover", name, "--json"], capture_output=True, text=True)
    finally:
        os.unlink(name)
    if p.returncode != 0:
        return {"ok": False, "error": p.stderr.strip().splitlines()[-1] if p.stderr.strip() else str(p.returncode)}
    r = json.loads(p.stdout)
    r["ok"] = True
    return r


def track(points, n_modes, vacuum=None):
    """Branches: {label: [eigenvalue dict or None per point]}, followed by continuity.

    The branches are the n_modes oscillatory eigenvalues of lowest frequency at the first
    converged point. They are named after the rotating modes in vacuo `vacuum` [(label,
    frequency per rev, lag share)] by the assignment of least total cost |f - f_vacuum| +
    |lag share - lag share in vacuo| (the lag share separates the lag modes from the flap and
    torsion modes, whose kinetic-energy shares the airloads mix), else by their own labels."""
    first = next((p for p in points if p["ok"]), None)
    if first is None:
        return {}
    ev0 = sorted((e for e in first["eigenvalues"] if e["imag_per_rev"] > 1e-6),
                 key=lambda e: e["imag_per_rev"])[:n_modes]
    names = [e["label"] for e in ev0]
    if vacuum:
        best = None
        for perm in itertools.permutations(range(len(vacuum)), len(ev0)):
            cost = sum(abs(e["imag_per_rev"] - vacuum[j][1]) + abs(e["participation"]["lag"] - vacuum[j][2])
                       for e, j in zip(ev0, perm))
            if best is None or cost < best[0]:
                best = (cost, perm)
        names = [vacuum[j][0] for j in best[1]]
    labels, seen = [], {}
    for lab in names:
        seen[lab] = seen.get(lab, 0) + 1
        labels.append(lab if seen[lab] == 1 else f"{lab}_{seen[lab]}")
    hist = {lab: [] for lab in labels}  # list of (k, eigen)
    out = {lab: [None] * len(points) for lab in labels}
    started = False
    for k, p in enumerate(points):
        if not p["ok"]:
            continue
        cand = sorted(p["eigenvalues"], key=lambda e: e["imag_per_rev"])[: n_modes + 4]
        if not started:
            for lab, e in zip(labels, ev0):
                out[lab][k] = e
                hist[lab].append((k, e))
            started = True
            continue
        costs = []
        for lab in labels:
            h = hist[lab]
            (k1, e1) = h[-1]
            pr, pi = e1["real_per_rev"], e1["imag_per_rev"]
            if len(h) >= 2:  # linear extrapolation in the point index
                (k0, e0) = h[-2]
                t = (k - k1) / max(k1 - k0, 1)
                pr += t * (e1["real_per_rev"] - e0["real_per_rev"])
                pi += t * (e1["imag_per_rev"] - e0["imag_per_rev"])
            for j, c in enumerate(cand):
                ds = math.hypot(c["real_per_rev"] - pr, c["imag_per_rev"] - pi)
                dp = sum(abs(c["participation"][q] - e1["participation"][q]) for q in ("flap", "lag", "torsion"))
                costs.append((ds + 0.05 * dp, lab, j))
        costs.sort()
        used_l, used_c = set(), set()
        for cost, lab, j in costs:
            if lab in used_l or j in used_c:
                continue
            used_l.add(lab)
            used_c.add(j)
            out[lab][k] = cand[j]
            hist[lab].append((k, cand[j]))
    return out


def vacuum_modes(rota, case_dir, doc, count):
    """The rotating modes in vacuo (`rota modes`) in ascending frequency, [(label, per rev, lag
    share)]: the names of the hover branches. In hover the kinetic-energy labels of `rota hover`
    can mislead (a torsion mode that drives a large flap response is labelled F)."""
    d = copy.deepcopy(doc)
    d.setdefault("modes", {})["count"] = count
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", dir=case_dir, delete=False) as f:
        yaml.safe_dump(d, f, sort_keys=False)
        name = f.name
    try:
        p = subprocess.run([rota, "modes", name, "--json"], capture_output=True, text=True)
    finally:
        os.unlink(name)
    if p.returncode != 0:
        return None
    modes = sorted(json.loads(p.stdout)["modes"], key=lambda m: m["frequency_per_rev"])
    return [(m["label"], m["frequency_per_rev"], m["participation"]["lag"]) for m in modes]


def sweep(case, param, values, rota, jobs=2, n_modes=6, vacuum_names=True):
    """Runs the sweep; (points, branches)."""
    with open(case) as f:
        doc = yaml.load(f, Loader=Loader)
    # the full system by Arnoldi (the default above 60 dofs) gives the lowest eigenvalues only:
    # enough of them for the branches' candidates
    st = doc.setdefault("stability", {})
    if st.get("method", "full") == "full" and st.get("solver") != "dense" and not (
            {"eigenvalues", "max_frequency"} & set(st)):
        st["eigenvalues"] = 2 * n_modes + 4
    case_dir = os.path.dirname(os.path.abspath(case))
    with cf.ThreadPoolExecutor(jobs) as ex:
        points = list(ex.map(lambda v: run_point(rota, case_dir, doc, param, v), values))
    for v, p in zip(values, points):
        if not p["ok"]:
            print(f"hover_sweep.py: {case}: {param} = {v:g} failed: {p['error']}", file=sys.stderr)
    vacuum = None
    if vacuum_names:
        k0 = next((k for k, p in enumerate(points) if p["ok"]), 0)
        vacuum = vacuum_modes(rota, case_dir, edited(doc, param, values[k0]), n_modes + 2)
    return points, track(points, n_modes, vacuum)


def write_csv(path, values, points, branches):
    header = ["value", "ok"] + SCALARS
    for lab in branches:
        header += [f"{lab}_real", f"{lab}_imag", f"{lab}_zeta"]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for k, (v, p) in enumerate(zip(values, points)):
            row = [f"{v:.10g}", 1 if p["ok"] else 0]
            if p["ok"]:
                t = p["tip"]
                row += [f"{x:.10g}" for x in (p["collective_deg"], p["ct_over_sigma"], p["inflow"],
                                              t["u1"], t["u2"], t["u3"], t["twist"])]
            else:
                row += [""] * len(SCALARS)
            for lab, b in branches.items():
                e = b[k]
                row += ["", "", ""] if e is None else [f"{e['real_per_rev']:.10g}", f"{e['imag_per_rev']:.10g}",
                                                        f"{e['damping_ratio']:.10g}"]
            w.writerow(row)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--param", required=True)
    ap.add_argument("--values", required=True, help="A:B:N (write --values=-20:20:9 for a negative A)")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--rota", default=os.environ.get("ROTA", os.path.join(ROOT, "build", "rota")))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--modes", type=int, default=6, help="branches followed (lowest frequencies)")
    a = ap.parse_args()
    points, branches = sweep(a.case, a.param, parse_values(a.values), a.rota, a.jobs, a.modes)
    os.makedirs(a.output, exist_ok=True)
    write_csv(os.path.join(a.output, "sweep.csv"), parse_values(a.values), points, branches)
    print(f"hover_sweep.py: wrote {os.path.join(a.output, 'sweep.csv')}", file=sys.stderr)


if __name__ == "__main__":
    main()
