#!/usr/bin/env bash
# Runs the six optimizations O1-O3 x (J1, J2) into examples/optimization/results/ and prints the
# summary tables of docs/optimization.md. About 3-6 minutes each on two cores.
set -euo pipefail
cd "$(dirname "$0")/../.."
for c in o1_j1 o1_j2 o2_j1 o2_j2 o3_j1 o3_j2; do
  build/rota optimize "examples/optimization/$c.yaml" --threads 2 -o "examples/optimization/results/$c" \
    > "examples/optimization/results/$c.txt"
done
/usr/bin/python3 examples/optimization/summary.py examples/optimization/results
