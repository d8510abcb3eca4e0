#!/usr/bin/python3
"""Checks that the library's includes run down its layers (docs/architecture.md).

Usage: /usr/bin/python3 tools/check_layers.py [SOURCE_DIR]

Every file under src/rota/<folder>/ may include files of its own folder and of the folders below
it in LAYERS; the programs under apps/ may include any of them. An include that runs up (or names
a folder not in LAYERS) is printed as FILE:LINE: message, and the exit status is 1.
"""
import os
import re
import sys

# From the bottom up. A folder may include its own files and those of every folder before it.
LAYERS = [
    "core",       # errors, automatic differentiation, hashing, threads, keyed caches
    "numerics",   # dense and band solvers, eigenproblems, BLAS, convergence tests, MAC tracking
    "aero",       # airfoil tables, inflow, strip theory
    "section",    # cross-section analysis
    "beam",       # the blade's beam model: kinematics, elements, mesh, loads
    "structure",  # static equilibrium, free vibration, fan diagram, mode labels, tuning
    "hover",      # hover equilibrium and aeroelastic stability
    "flight",     # forward flight: modal blade, trim, harmonic balance, Floquet, time marching
    "study",      # parameter sweeps and parametric studies
    "optimize",   # structural optimization
    "input",      # case files: schema, reading, the resolved case, assembling the blade
    "output",     # writers of results and plots
]
INCLUDE = re.compile(r'^\s*#\s*include\s+"rota/(\w+)/[^"]+"')


def check(root):
    rank = {name: i for i, name in enumerate(LAYERS)}
    problems = []
    src = os.path.join(root, "src", "rota")
    for folder in sorted(os.listdir(src)):
        path = os.path.join(src, folder)
        if not os.path.isdir(path):
            continue
        if folder not in rank:
            problems.append(f"{path}: folder not in the layer list of tools/check_layers.py")
            continue
        for name in sorted(os.listdir(path)):
            file = os.path.join(path, name)
            with open(file, encoding="utf-8") as f:
                for line_no, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    target = m.group(1)
                    if target not in rank:
                        problems.append(f"{file}:{line_no}: includes unknown folder rota/{target}")
                    elif rank[target] > rank[folder]:
                        problems.append(f"{file}:{line_no}: {folder}/ includes {target}/, a layer above it")
    return problems


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    problems = check(root)
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} include(s) against the layer order")
        return 1
    print(f"includes run down the layers ({' < '.join(LAYERS)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
