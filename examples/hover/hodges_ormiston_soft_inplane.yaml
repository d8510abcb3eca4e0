# Cases V1 and V2 of the report's case list, soft in-plane variant (NASA CR-4665, Figs. 8.1-8.3, Table
# 8.1): the isotropic hingeless blade in hover against the collective pitch, 0 to 0.4 rad. V1:
# the nonlinear equilibrium tip deflections (flap, lag, twist); V2: the imaginary and real parts
# of the lag, flap and torsion eigenvalues. Results: examples/hover/results/v1_v2/,
# docs/hover-cases.md.
#
# Parameters and their sources. The report's Table 8.1 is lost; legible in the report's
# plots are only the collective range 0-0.400 (rad) and the frequency levels of Fig. 8.5 (lag near
# 1.5/rev, flap ~1/rev, torsion 4-6/rev). Everything else is a literature
# fill-in [L], the uniform hingeless blade of Hodges & Ormiston, NASA TN D-8192 (1976), which those
# levels identify:
#   rotating frequencies (in vacuo)  flap 1.15, lag 0.7 (soft variant), torsion 5.0 /rev  [L, H&O]
#   Lock number gamma = 5, solidity sigma = 0.1, c/R = pi/40, a = 2 pi, C_d0 = 0.01        [L, H&O]
#   uniform, untwisted, no precone, no root offset, x_A = 0, C_m0 = 0                       [L, H&O]
#   polar mass radius of gyration k_m = 0.025 R (the `uniform` default)                     [L, H&O]
#   4 blades (with c/R = pi/40 this gives sigma = 4 c / (pi R) = 0.1)                       [L]
#   R = 5 m, 300 rpm, 10 kg/m: arbitrary, they only set the scale (every result is per rev or /R)
#   inflow: uniform momentum inflow solved with the equilibrium (docs/theory-hover.md §2)              [S]
# The stiff in-plane blade the report's Fig. 8.5 suggests (lag 1.5/rev) is
# hodges_ormiston_stiff_inplane.yaml.
#
# Regenerate (script-free; 0.4 rad = 22.918 deg):
#   rota sweep examples/hover/hodges_ormiston_soft_inplane.yaml --param hover.collective_deg \
#       --values 0:22.918:21 --analysis hover -o out/v1_v2_soft
# `rota sweep` names its branches by the kinetic-energy labels of `rota hover`, which in hover
# can mislead (docs/hover-cases.md, "Mode names"); hover_sweep.py and the shipped CSV name them
# after the modes in vacuo. The shipped CSV and plots:
#   /usr/bin/python3 examples/hover/hover_cases.py v1_v2
rota: 1
units: SI
title: Hodges-Ormiston isotropic hingeless blade, soft in-plane (lag 0.7/rev), hover
rotor: {blades: 4, radius: 5.0, rpm: 300, precone_deg: 0, root_offset: 0, collective_deg: 0}
blade:
  elements: 10
  pretwist_deg: {root: 0, tip: 0}
  uniform: {flap_per_rev: 1.15, lag_per_rev: 0.7, torsion_per_rev: 5.0, mass_per_length: 10.0}
  root: hingeless
aero:
  chord: 0.392699082   # pi/40 R
  lock_number: 5.0
  lift_slope: 6.283185307
  drag_coefficient: 0.01
hover: {collective_deg: 11.459, inflow: momentum}   # 0.2 rad; swept 0 to 22.918 deg (0.4 rad)
stability: {method: full, axial: kept}
modes: {count: 8}
