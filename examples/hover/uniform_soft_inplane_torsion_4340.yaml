# Case H4 of the report's case list, modified torsion frequency (NASA CR-4665, Figs. 9.13-9.14:
# "TORSIONAL FREQUENCY = 4.340/REV", tip anhedral -20 to +20 deg, an "unstable" label above zero
# real part). 4.340/rev is next to the second lag frequency of a soft-in-plane hingeless blade
# (4.44/rev here), which suggests a lag-torsion coupling study (the report's plots, an inference).
# Results: examples/hover/results/h4/, docs/hover-cases.md.
#
# The blade of uniform_soft_inplane_baseline.yaml (every parameter and its source there: the UCLA
# soft-in-plane baseline of the literature [L], flap 1.12 and lag 0.73 /rev, 4 blades, gamma 5.5,
# sigma 0.07, C_T/sigma 0.07, 8 % R tip) with only GJ changed so that the first torsion
# frequency in vacuo, tip straight, is the report's 4.340/rev [S, the report's plots] (`rota modes`:
# 1L 0.730, 1F 1.120, 2F 3.362, 1T 4.340, 2L 4.442, 3F 7.457 /rev).
# Anhedral: ROTA's `anhedral_deg` is positive UP, as in the report (docs/user-guide.md).
#
# Regenerate (script-free):
#   rota sweep examples/hover/uniform_soft_inplane_torsion_4340.yaml --param blade.tip.anhedral_deg \
#       --values=-20:20:21 --analysis hover -o out/h4_modified
# `rota sweep` names its branches by the kinetic-energy labels of `rota hover`, which in hover
# can mislead (docs/hover-cases.md, "Mode names"); hover_sweep.py and the shipped CSV name them
# after the modes in vacuo. The shipped CSV and plots:
#   /usr/bin/python3 examples/hover/hover_cases.py h4
rota: 1
units: SI
title: isotropic soft-in-plane hingeless blade with a drooped tip, torsion frequency 4.340/rev
rotor: {blades: 4, radius: 4.91, rpm: 425, precone_deg: 0, root_offset: 0, collective_deg: 0}
blade:
  elements: 11
  pretwist_deg: {root: 0, tip: 0}
  stations:
    - r: 0
      properties: {EA: 1.0e8, GJ: 33196.9, EI_flap: 74267.6, EI_lag: 225086.0, mass: 6.46, k_m1: 0.0, k_m2: 0.12275}
  tip: {length: 0.3928, sweep_deg: 0, anhedral_deg: 0, elements: 1}
  root: hingeless
aero: {solidity: 0.07, lock_number: 5.5, lift_slope: 6.283185307, drag_coefficient: 0.01}
hover: {ct_over_sigma: 0.07, inflow: momentum}
stability: {method: full, axial: kept}
modes: {count: 8}
