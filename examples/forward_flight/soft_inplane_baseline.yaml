# ROTA's main job: forward flight of the soft-in-plane hingeless baseline (MODEL.md 11.5, cases
# V5, V7, V8, V10): propulsive trim at mu = 0.3, the periodic response by harmonic balance, the
# 4/rev hub loads and the Floquet stability.
#
# The blade is examples/hover/uniform_soft_inplane_baseline.yaml with the tip straight: the UCLA
# (Friedmann-group) soft-in-plane hingeless baseline of MODEL.md 12.1 [L, "typical literature
# values, to be verified"]: 4 blades, Lock number 5.5, solidity 0.07, a = 2 pi, C_d0 = 0.01,
# rotating frequencies in vacuo 1L 0.73, 1F 1.12, 1T 5.0 /rev, uniform and untwisted, no precone,
# no root offset; C_W = 0.005 (C_T / sigma ~ 0.07), f / (pi R^2) = 0.01, the c.g. and the centre of
# drag at the hub (MODEL.md 12.1: X_FA = X_FC = 0; Z offsets "a fraction of R": 0 here).
# The report's tables are lost; this is a documented literature deck, not the report's blade.
#
#   rota trim examples/forward_flight/soft_inplane_baseline.yaml -o out/ff
#   rota floquet examples/forward_flight/soft_inplane_baseline.yaml -o out/ff
rota: 1
units: SI
title: soft-in-plane hingeless baseline (UCLA-type) in forward flight, mu = 0.3
rotor: {blades: 4, radius: 4.91, rpm: 425, precone_deg: 0, root_offset: 0, collective_deg: 0}
blade:
  elements: 10
  pretwist_deg: {root: 0, tip: 0}
  stations:
    - r: 0
      properties: {EA: 1.0e8, GJ: 44809.3, EI_flap: 74267.6, EI_lag: 225086.0, mass: 6.46, k_m1: 0.0, k_m2: 0.12275}
  root: hingeless
aero: {solidity: 0.07, lock_number: 5.5, lift_slope: 6.283185307, drag_coefficient: 0.01}
flight:
  advance_ratio: 0.3
  weight_coefficient: 0.005
  flat_plate_area_ratio: 0.01
  cg: {x: 0, z: 0}
  trim: propulsive
solution: {modes: 8, harmonics: 6}
