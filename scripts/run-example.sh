#!/usr/bin/env bash
# Quick start 1: install, build, and run the main job on a shipped example: the forward flight of
# the soft-in-plane baseline (trim, response, hub loads, Floquet; plots in out/forward_flight), then
# the section analysis of the Chandra CUS (15)6 box (stiffness printed, plots in out/chandra_cus15),
# then the rotating modes of a composite blade (out/composite_blade_single_cell), then a hover
# point of the Hodges-Ormiston isotropic blade: trim, deflections and stability (out/hover_isotropic),
# then a quick structural optimization of a swept tip's sweep and anhedral (out/optimization).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh rota
./build/rota floquet examples/forward_flight/soft_inplane_baseline.yaml -o out/forward_flight
./build/rota section examples/chandra_cus15.yaml -o out/chandra_cus15
./build/rota modes examples/composite_blade_single_cell.yaml -o out/composite_blade_single_cell
./build/rota hover examples/hover_isotropic_stiff_inplane.yaml -o out/hover_isotropic
./build/rota optimize examples/optimization/swept_tip_quick.yaml --threads 2 -o out/optimization
