#!/usr/bin/env bash
# Regenerates examples/forward_flight/results/composite/: the two-cell composite blade at mu = 0.3
# with its ply angles, tip sweep and tip anhedral varied (cases F1-F5 of the report's case list), then the
# plots (composite_plots.py). Needs build/rota; about 2 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")"
R=../../build/rota
OUT=results/composite
mkdir -p "$OUT/f1"
# The design parameters (docs/studies.md layup convention): horizontal walls top +L, bottom -L;
# vertical walls right +L, left -L (their ply entry 1: entry 0 is the ballast layer), web +L.
LH="sections.spar.walls.top.*.angle,-sections.spar.walls.bottom.*.angle"
LV="sections.spar.walls.right.1.angle,-sections.spar.walls.left.1.angle,sections.spar.webs.0.plies.*.angle"
sweep() {  # CASE PARAM VALUES NAME: trim, hub loads and Floquet at each value (F2-F5)
  $R sweep "$1" --param "$2" --values="$3" --analysis floquet -o "$OUT/$4" > "$OUT/$4.txt" || echo "$4: some points failed (see $OUT/$4.txt)"
}
sweep composite_two_cell_baseline.yaml "$LH" -90:90:19 lambda_h
sweep composite_two_cell_baseline.yaml "$LV" -90:90:19 lambda_v
sweep composite_two_cell_baseline.yaml blade.tip.sweep_deg 0:30:13 sweep
sweep composite_two_cell_baseline.yaml blade.tip.anhedral_deg -20:20:9 anhedral
sweep composite_two_cell_sweep20.yaml "$LH" -90:90:19 lambda_h_sweep20
sweep composite_two_cell_sweep20.yaml "$LV" -90:90:19 lambda_v_sweep20

# F1: the tip response of the baseline and of one change at a time (the report's pairs)
variant() {  # NAME SED-SCRIPT
  sed "$2" composite_two_cell_baseline.yaml > "$OUT/f1/$1.yaml"
  $R trim "$OUT/f1/$1.yaml" --json > "$OUT/f1/$1.json"
}
variant baseline ''
variant lambda_h_p15 '/^      top:/s/angle: 0/angle: 15/; /^      bottom:/s/angle: 0/angle: -15/'
variant lambda_h_m15 '/^      top:/s/angle: 0/angle: -15/; /^      bottom:/s/angle: 0/angle: 15/'
variant lambda_v_p15 '/^      right:/s/angle: 0/angle: 15/; /^      left:/s/angle: 0/angle: -15/; /^        plies:/s/angle: 0/angle: 15/'
variant lambda_v_m15 '/^      right:/s/angle: 0/angle: -15/; /^      left:/s/angle: 0/angle: 15/; /^        plies:/s/angle: 0/angle: -15/'
variant sweep_10 's/sweep_deg: 0,/sweep_deg: 10,/'
variant sweep_20 's/sweep_deg: 0,/sweep_deg: 20,/'
variant anhedral_p10 's/anhedral_deg: 0,/anhedral_deg: 10,/'
variant anhedral_m10 's/anhedral_deg: 0,/anhedral_deg: -10,/'
rm -f "$OUT"/f1/*.yaml
/usr/bin/python3 composite_plots.py "$OUT"
