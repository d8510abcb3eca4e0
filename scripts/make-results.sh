#!/usr/bin/env bash
# Regenerates every shipped result under examples/: the parametric frequency studies
# (examples/studies), the hover cases (examples/hover/results), the forward-flight baselines and
# composite cases (examples/forward_flight/results) and the optimizations O1-O3
# (examples/optimization/results). Builds first. About 1.5 hours on 2 cores, most of it the six
# optimizations; the regression tests (ctest -L regression) compare points of these sets with
# fresh runs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh rota rota_study
build/rota_study
/usr/bin/python3 examples/hover/hover_cases.py --rota build/rota
bash examples/forward_flight/make_results.sh
bash examples/forward_flight/make_composite_results.sh
bash examples/optimization/make_results.sh
