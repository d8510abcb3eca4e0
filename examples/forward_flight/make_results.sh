#!/usr/bin/env bash
# Regenerates examples/forward_flight/results/: the soft- and stiff-in-plane baselines at mu = 0.3
# (trim, tip response, 4/rev hub loads, Floquet: cases V7, V10) and against the advance ratio
# 0-0.4 (trim, 4/rev hub loads, Floquet damping: cases V5, V6, V8, V9, V10). Needs build/rota.
set -euo pipefail
cd "$(dirname "$0")"
R=../../build/rota
for b in soft stiff; do
  $R floquet ${b}_inplane_baseline.yaml -o results/${b}_mu03 > results/${b}_mu03.txt
  $R sweep ${b}_inplane_baseline.yaml --param flight.advance_ratio --values 0:0.4:9 --analysis floquet \
    -o results/${b}_mu > results/${b}_mu.txt
done
