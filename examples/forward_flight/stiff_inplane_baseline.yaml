# The stiff-in-plane variant of soft_inplane_baseline.yaml (the report's case list, cases V6, V7, V9, V10):
# the same blade and helicopter with EI_lag raised so that the lag frequency in vacuo is 1.42 per
# rev (literature: "stiff-in-plane variant: omega_L ~ 1.4-1.5/rev, other parameters similar"
# [L]); flap 1.12, torsion 5.04 per rev.
#
#   rota floquet examples/forward_flight/stiff_inplane_baseline.yaml -o out/ff_stiff
#   rota sweep examples/forward_flight/stiff_inplane_baseline.yaml --param flight.advance_ratio \
#       --values 0:0.4:9 --analysis floquet -o out/ff_stiff_mu
rota: 1
units: SI
title: stiff-in-plane hingeless blade (UCLA-type, lag 1.42 per rev) in forward flight, mu = 0.3
rotor: {blades: 4, radius: 4.91, rpm: 425, precone_deg: 0, root_offset: 0, collective_deg: 0}
blade:
  elements: 10
  pretwist_deg: {root: 0, tip: 0}
  stations:
    - r: 0
      properties: {EA: 1.0e8, GJ: 44809.3, EI_flap: 74267.6, EI_lag: 1112700.0, mass: 6.46, k_m1: 0.0, k_m2: 0.12275}
  root: hingeless
aero: {solidity: 0.07, lock_number: 5.5, lift_slope: 6.283185307, drag_coefficient: 0.01}
flight:
  advance_ratio: 0.3
  weight_coefficient: 0.005
  flat_plate_area_ratio: 0.01
  cg: {x: 0, z: 0}
  trim: propulsive
solution: {modes: 8, harmonics: 6}
