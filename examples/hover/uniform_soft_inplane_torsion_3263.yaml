# Case H3 of the report's case list, modified torsion frequency (NASA CR-4665, Figs. 9.9-9.10:
# "TORSIONAL FREQUENCY = 3.263/REV", tip sweep 0-40 deg, modes 1L, 1F, 2F, 2L, 1T, 3F, "X" markers
# at the coalescence points, a region labelled "unstable" above zero real part). The report's
# finding (the report's stated trends): with the first torsion frequency next to the second flap frequency, tip
# sweep couples them into frequency coalescence and instability.
# Results: examples/hover/results/h3/, docs/hover-cases.md.
#
# The blade of uniform_soft_inplane_baseline.yaml (every parameter and its source there: the UCLA
# soft-in-plane baseline of the literature [L], flap 1.12 and lag 0.73 /rev, 4 blades, gamma 5.5,
# sigma 0.07, C_T/sigma 0.07, 8 % R tip) with only GJ changed so that the first torsion
# frequency in vacuo, tip straight, is the report's 3.263/rev [S, the report's plots] (`rota modes`:
# 1L 0.730, 1F 1.120, 1T 3.263, 2F 3.362, 2L 4.442, 3F 7.457 /rev).
#
# Regenerate (script-free):
#   rota sweep examples/hover/uniform_soft_inplane_torsion_3263.yaml --param blade.tip.sweep_deg \
#       --values 0:40:21 --analysis hover -o out/h3_modified
# `rota sweep` names its branches by the kinetic-energy labels of `rota hover`, which in hover
# can mislead (docs/hover-cases.md, "Mode names"); hover_sweep.py and the shipped CSV name them
# after the modes in vacuo. The shipped CSV and plots:
#   /usr/bin/python3 examples/hover/hover_cases.py h3
rota: 1
units: SI
title: isotropic soft-in-plane hingeless blade with a swept tip, torsion frequency 3.263/rev
rotor: {blades: 4, radius: 4.91, rpm: 425, precone_deg: 0, root_offset: 0, collective_deg: 0}
blade:
  elements: 11
  pretwist_deg: {root: 0, tip: 0}
  stations:
    - r: 0
      properties: {EA: 1.0e8, GJ: 17771.7, EI_flap: 74267.6, EI_lag: 225086.0, mass: 6.46, k_m1: 0.0, k_m2: 0.12275}
  tip: {length: 0.3928, sweep_deg: 0, anhedral_deg: 0, elements: 1}
  root: hingeless
aero: {solidity: 0.07, lock_number: 5.5, lift_slope: 6.283185307, drag_coefficient: 0.01}
hover: {ct_over_sigma: 0.07, inflow: momentum}
stability: {method: full, axial: kept}
modes: {count: 8}
