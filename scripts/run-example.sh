#!/usr/bin/env bash
# Quick start 1: install, build, and run the main job on a shipped example:
# the section analysis of the Chandra CUS (15)6 box (stiffness printed, plots in out/chandra_cus15).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/rota section examples/chandra_cus15.yaml -o out/chandra_cus15
