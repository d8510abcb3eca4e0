#!/usr/bin/python3
"""Regression check of the shipped results (examples/*/results/): runs `rota` again on points of
each shipped set and compares the numbers, quantity by quantity, with relative and absolute
tolerances. A shipped result that the program no longer reproduces fails here; regenerate the
results with `bash scripts/make-results.sh` and commit them with the change that moved them.

Usage: /usr/bin/python3 tests/regression/check_shipped_results.py ROTA SOURCE_DIR SET
  SET: forward_flight_soft | forward_flight_stiff | hover_h3 | optimization

Tolerances. Every solution compared is converged to a residual of 1e-9 of its load scale (the
trims and the hover equilibrium) and its eigenvalues come from the same discretization, so two
machines agree to about 1e-9 relative (the BLAS kernels and the thread counts change the last
bits only). The tolerances below are 100 to 1000 times that, and far below any change of the
model that matters to an engineer (a model change moves these numbers by 1e-4 or more).
"""
import copy
import json
import math
import os
import subprocess
import sys
import tempfile

import yaml

# relative, absolute
TOL_ANGLE = (1e-6, 1e-6)       # controls, deg
TOL_COEFF = (1e-6, 1e-9)       # C_T / sigma, inflow
TOL_HUB = (1e-5, 1e-9)         # N_b/rev hub loads, nondimensional (1e-4 .. 1e-3)
TOL_EIGEN = (1e-6, 1e-6)       # eigenvalues and Floquet exponents, per rev
TOL_DEFLECTION = (1e-6, 1e-9)  # tip deflections / R, twist in rad

failures = []
checked = 0


def close(name, fresh, shipped, tol):
    global checked
    checked += 1
    rel, ab = tol
    if not (math.isfinite(fresh) and abs(fresh - shipped) <= ab + rel * abs(shipped)):
        failures.append(f"{name}: {fresh!r} now, {shipped!r} shipped (tolerance {rel:g} relative + {ab:g})")


def run_json(rota, command, case, cwd):
    p = subprocess.run([rota, command, case, "--json"], capture_output=True, text=True, cwd=cwd)
    if p.returncode != 0:
        sys.exit(f"rota {command} {case} failed ({p.returncode}): {p.stderr.strip()[-2000:]}")
    return json.loads(p.stdout)


def set_path(doc, path, value):
    """Sets a case number by its path (as `rota sweep --param`: `*` for every list item)."""
    parts = path.split(".")

    def walk(node, i):
        key, last = parts[i], i == len(parts) - 1
        keys = range(len(node)) if isinstance(node, list) and key == "*" else [int(key) if isinstance(node, list) else key]
        for k in keys:
            if last:
                node[k] = value
            else:
                walk(node[k], i + 1)

    walk(doc, 0)


def edited_case(source, edits, directory, stability_eigenvalues=None):
    """A copy of the case `source` with the tied paths of `edits` set; returns its file name."""
    with open(source, encoding="utf-8") as f:
        doc = yaml.safe_load(f)
    doc = copy.deepcopy(doc)
    if stability_eigenvalues:  # as examples/hover/hover_sweep.py asks of the full system's Arnoldi
        st = doc.setdefault("stability", {})
        if st.get("method", "full") == "full" and st.get("solver") != "dense" and not (
                {"eigenvalues", "max_frequency"} & set(st)):
            st["eigenvalues"] = stability_eigenvalues
    for spec, value in edits:
        for p in spec.split(","):
            p = p.strip()
            sign = -1.0 if p.startswith("-") else 1.0
            set_path(doc, p.lstrip("+-"), sign * value)
    doc.pop("optimization", None)
    fd, name = tempfile.mkstemp(suffix=".yaml", dir=directory)
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        yaml.safe_dump(doc, f, sort_keys=False)
    return name


def nb_rev_amplitudes(result):
    nb = result["rotor"]["blades"]
    h = next(x for x in result["hub_loads"]["harmonics"] if x["harmonic"] == nb)
    return {k: h[k]["amplitude_nondimensional"] for k in ("Fx", "Fy", "Fz", "Mx", "My", "Mz")}


def compare_eigenvalues(name, fresh, shipped):
    """Each shipped eigenvalue (re, im) against the nearest fresh one."""
    for re, im in shipped:
        best = min(fresh, key=lambda s: abs(complex(*s) - complex(re, im)))
        close(f"{name} {re:+.6f}{im:+.6f}i: real part", best[0], re, TOL_EIGEN)
        close(f"{name} {re:+.6f}{im:+.6f}i: imaginary part", best[1], im, TOL_EIGEN)


def forward_flight(rota, root, blade):
    shipped = json.load(open(os.path.join(root, f"examples/forward_flight/results/{blade}_mu03/result.json")))
    fresh = run_json(rota, "floquet", f"examples/forward_flight/{blade}_inplane_baseline.yaml", root)
    for k in ("collective_deg", "cyclic_cos_deg", "cyclic_sin_deg", "shaft_angle_deg"):
        close(f"trim {k}", fresh["trim"][k], shipped["trim"][k], TOL_ANGLE)
    close("trim inflow", fresh["trim"]["inflow"], shipped["trim"]["inflow"], TOL_COEFF)
    close("C_T / sigma", fresh["ct_over_sigma"], shipped["ct_over_sigma"], TOL_COEFF)
    a, b = nb_rev_amplitudes(fresh), nb_rev_amplitudes(shipped)
    for k in a:
        close(f"N_b/rev hub load {k}", a[k], b[k], TOL_HUB)
    compare_eigenvalues("Floquet exponent", [(e["real_per_rev"], e["imag_per_rev"]) for e in fresh["floquet"]],
                        [(e["real_per_rev"], e["imag_per_rev"]) for e in shipped["floquet"]])


def hover_h3(rota, root):
    """Rows of the tip-sweep study of the uniform soft-in-plane blade (examples/hover/hover_cases.py)."""
    import csv
    rows = list(csv.DictReader(open(os.path.join(root, "examples/hover/results/h3/baseline.csv"))))
    source = os.path.join(root, "examples/hover/uniform_soft_inplane_baseline.yaml")
    for row in (rows[0], rows[len(rows) // 2]):
        if row["ok"] != "1":
            continue
        sweep = float(row["value"])
        name = edited_case(source, [("blade.tip.sweep_deg", sweep)], os.path.dirname(source), 2 * 6 + 4)
        try:
            fresh = run_json(rota, "hover", name, root)
        finally:
            os.unlink(name)
        tag = f"sweep {sweep:g} deg"
        close(f"{tag}: collective", fresh["collective_deg"], float(row["collective_deg"]), TOL_ANGLE)
        close(f"{tag}: inflow", fresh["inflow"], float(row["inflow"]), TOL_COEFF)
        tip = fresh["tip"]
        for k in ("u1", "u2", "u3", "twist"):
            close(f"{tag}: tip {k}", tip[k], float(row[f"tip_{k}"]), TOL_DEFLECTION)
        shipped = []
        for key in row:
            if key.endswith("_real") and row[key] not in ("", "nan"):
                shipped.append((float(row[key]), float(row[key[:-5] + "_imag"])))
        fresh_eigen = [(e["real_per_rev"], e["imag_per_rev"]) for e in fresh["eigenvalues"]]
        compare_eigenvalues(f"{tag}: eigenvalue", fresh_eigen, shipped)


def optimization(rota, root, run):
    """The baseline and the optimum of an optimization run, each trimmed again by `rota floquet`."""
    shipped = json.load(open(os.path.join(root, f"examples/optimization/results/{run}/result.json")))
    source = os.path.join(root, f"examples/optimization/{run}.yaml")
    paths = {v["name"]: v["path"] for v in shipped["variables"]}
    names = {"collective": "collective_deg", "cyclic_cos": "cyclic_cos_deg", "cyclic_sin": "cyclic_sin_deg",
             "shaft": "shaft_angle_deg"}
    for which in ("baseline", "optimum"):
        block = shipped[which]
        for cond in block["conditions"]:
            tag = f"{run} {which} at mu = {cond['advance_ratio']:g}"
            edits = [(paths[n], x) for n, x in block["design"].items()] + [("flight.advance_ratio", cond["advance_ratio"])]
            name = edited_case(source, edits, os.path.dirname(source))
            try:
                fresh = run_json(rota, "floquet", name, root)
            finally:
                os.unlink(name)
            for k, v in cond["controls_deg"].items():
                close(f"{tag}: control {k}", fresh["trim"][names[k]], v, TOL_ANGLE)
            a = nb_rev_amplitudes(fresh)
            for k, v in cond["hub_loads"].items():
                close(f"{tag}: N_b/rev hub load {k}", a[k], v, TOL_HUB)
            if "least_damped" in cond:
                least = max(e["real_per_rev"] for e in fresh["floquet"])
                close(f"{tag}: least-damped Floquet real part", least, cond["least_damped"]["real_per_rev"], TOL_EIGEN)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    rota, root, which = os.path.abspath(sys.argv[1]), sys.argv[2], sys.argv[3]
    sets = {
        "forward_flight_soft": lambda: forward_flight(rota, root, "soft"),
        "forward_flight_stiff": lambda: forward_flight(rota, root, "stiff"),
        "hover_h3": lambda: hover_h3(rota, root),
        "optimization": lambda: [optimization(rota, root, run) for run in
                                 ("o1_j1", "o1_j2", "o2_j1", "o2_j2", "o3_j1", "o3_j2")],
    }
    if which not in sets:
        sys.exit(f"unknown set {which}; one of {', '.join(sets)}")
    sets[which]()
    for f in failures:
        print("MISMATCH", f)
    print(f"{which}: {checked - len(failures)} of {checked} quantities reproduced")
    return 1 if failures or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
