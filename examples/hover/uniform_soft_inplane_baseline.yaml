# Cases H3 and H4 of the report's case list, baseline torsion frequency (NASA CR-4665, Figs. 9.7-9.8: tip
# sweep 0-40 deg; Figs. 9.11-9.12: tip anhedral -20 to +20 deg; Table 9.2): the isotropic
# soft-in-plane hingeless blade with a swept tip in hover, real and imaginary parts of the
# eigenvalues of the modes 1L, 1F, 2F, 2L, 1T, 3F [S: the figures' legend]. The report's finding
# (the report's stated trends): with the baseline torsion frequency, sweep couples flap and torsion without
# instability; with the torsion frequency lowered to 3.263/rev (next to 2F) it causes coalescence
# and instability (uniform_soft_inplane_torsion_3263.yaml); for anhedral the modified frequency is
# 4.340/rev (uniform_soft_inplane_torsion_4340.yaml).
# Results: examples/hover/results/h3/ and h4/, docs/hover-cases.md.
#
# Parameters and their sources. The report's Table 9.2 is lost. From the report's plots
# [S]: sweep range 0-40 deg, anhedral range -20..20 deg, the modified torsion frequencies
# 3.263/rev (sweep) and 4.340/rev (anhedral). Everything else is the UCLA (Friedmann-group)
# soft-in-plane hingeless baseline of the literature [L] (Friedmann & Shanthakumaran; Celi &
# Friedmann, "typical literature values, to be verified"):
#   4 blades, Lock number 5.5, solidity 0.07 (c/R = 0.055), a = 2 pi, C_d0 = 0.01, C_m0 = 0,
#   x_A = 0, no precone, no root offset                                                   [L, 12.1]
#   C_T/sigma = 0.07 (C_W ~ 0.005), trimmed at every sweep angle (`hover.ct_over_sigma`)  [L, 12.1]
#   rotating frequencies in vacuo with the tip straight: flap 1.12, lag 0.73 /rev          [L, 12.1]
#   torsion 5.0/rev: the literature gives "3-5/rev"; 5.0 (the Hodges-Ormiston value) is the choice
#     here because with 4.0 or 4.5 the torsion mode sits next to 2L (4.44/rev) and the 2L mode is
#     weakly unstable (real part +0.002 to +0.005 over the sweep), which the report's baseline
#     ("stable") does not show                                                  [L, choice]
#   swept tip: 8 % R (literature: 5-10 % R), one element; 11 straight elements          [L]
#   uniform, untwisted (the report gives no twist), mass 6.46 kg/m, polar mass radius of gyration
#     k_m = 0.025 R all chordwise (k_m1 = 0, k_m2 = 0.025 R: the UCLA nondimensional value) [L]
#   R = 4.91 m, 425 rpm (BO-105-like, as examples/uniform_blade_soft_inplane.yaml): scale only
# The stiffnesses are fixed (`properties`, not `uniform`, so that sweep and anhedral change the
# frequencies as they change the blade): EI_flap, EI_lag and GJ were tuned once, with the tip
# straight, to 1.12 / 0.73 / 5.000 /rev in vacuo (`rota modes`: 1L 0.730, 1F 1.120, 2F 3.362,
# 2L 4.442, 1T 5.000, 3F 7.457 /rev). EA = 1e8 N puts the first axial mode far above (~28/rev).
#
# Regenerate (script-free):
#   rota sweep examples/hover/uniform_soft_inplane_baseline.yaml --param blade.tip.sweep_deg \
#       --values 0:40:21 --analysis hover -o out/h3_baseline
#   rota sweep examples/hover/uniform_soft_inplane_baseline.yaml --param blade.tip.anhedral_deg \
#       --values=-20:20:21 --analysis hover -o out/h4_baseline
# `rota sweep` names its branches by the kinetic-energy labels of `rota hover`, which in hover
# can mislead (docs/hover-cases.md, "Mode names"); hover_sweep.py and the shipped CSV name them
# after the modes in vacuo. The shipped CSV and plots:
#   /usr/bin/python3 examples/hover/hover_cases.py h3 h4
rota: 1
units: SI
title: isotropic soft-in-plane hingeless blade with a swept tip (UCLA-type baseline), torsion 5.0/rev
rotor: {blades: 4, radius: 4.91, rpm: 425, precone_deg: 0, root_offset: 0, collective_deg: 0}
blade:
  elements: 11
  pretwist_deg: {root: 0, tip: 0}
  stations:
    - r: 0
      properties: {EA: 1.0e8, GJ: 44809.3, EI_flap: 74267.6, EI_lag: 225086.0, mass: 6.46, k_m1: 0.0, k_m2: 0.12275}
  tip: {length: 0.3928, sweep_deg: 0, anhedral_deg: 0, elements: 1}
  root: hingeless
aero: {solidity: 0.07, lock_number: 5.5, lift_slope: 6.283185307, drag_coefficient: 0.01}
hover: {ct_over_sigma: 0.07, inflow: momentum}
stability: {method: full, axial: kept}
modes: {count: 8}
