# Isotropic hingeless blade in hover, after Hodges and Ormiston (NASA TN D-8192, 1976), the blade
# the report's hover validation (cases V1-V3) appears to use (a literature fill-in for the report's lost tables):
# uniform, untwisted, no precone or offset, rotating frequencies 1.15 (flap), 1.5 (lag) and 5.0
# (torsion) per rev; Lock number 5, solidity 0.1, c/R = pi/40, a = 2 pi, C_d0 = 0.01. The
# dimensional values (R = 5 m, 300 rpm, 10 kg/m) only set the scale.
#   rota hover examples/hover_isotropic_stiff_inplane.yaml
#   rota sweep examples/hover_isotropic_stiff_inplane.yaml --param hover.collective_deg --values 0:22.9:21 -o out/v1
rota: 1
units: SI
title: Hodges-Ormiston isotropic hingeless blade, stiff in-plane, hover
rotor: {blades: 4, radius: 5.0, rpm: 300, precone_deg: 0, root_offset: 0, collective_deg: 0}
blade:
  elements: 8
  uniform: {flap_per_rev: 1.15, lag_per_rev: 1.5, torsion_per_rev: 5.0, mass_per_length: 10.0}
aero:
  chord: 0.392699082   # pi/40 R
  lock_number: 5.0
  lift_slope: 6.283185307
  drag_coefficient: 0.01
hover: {collective_deg: 11.46}   # 0.2 rad
stability: {method: full}
modes: {count: 8}
