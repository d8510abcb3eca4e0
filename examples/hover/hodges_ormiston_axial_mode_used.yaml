# Case V3 of the report's case list (NASA CR-4665, Figs. 8.4-8.6): the effect of the axial mode on the hover
# equilibrium and eigenvalues of the isotropic blade against the collective pitch (0 to 0.4 rad),
# "analysis with substitution", legend "axial mode used" (this file) / "axial mode not used"
# (hodges_ormiston_axial_mode_not_used.yaml, identical but for `axial_modes: 0`).
# Results: examples/hover/results/v3/, docs/hover-cases.md.
#
# The blade is that of V1/V2, hodges_ormiston_stiff_inplane.yaml (every parameter and its source
# there: the Hodges & Ormiston, NASA TN D-8192 (1976), uniform hingeless blade, the literature
# fill-in [L] for the report's lost tables; flap 1.15, lag 1.5, torsion 5.0 /rev, gamma 5, sigma 0.1,
# c/R = pi/40, a = 2 pi, C_d0 = 0.01). Legible in the report [S]: collective 0.000-0.400 on the
# x axis, frequencies 0-6 /rev (lag near 1.5, flap, torsion 4-6), real parts +0.20 to -0.40.
# The stability is solved on a basis of six rotating modes (docs/theory-forward-flight.md §3: 1L, 1F, 2F, 2L, 1T, 3F in
# the report's hover figures [S]) with the axial dofs substituted by their quasi-static solution
# (docs/theory-forward-flight.md §3, "substitution" [S]); `axial_modes` adds axial modes to the basis [R].
# NOTE: ROTA solves the equilibrium on the full finite-element model whatever `stability` says, so
# the equilibrium (Fig. 8.4) is the same with and without the axial mode; only the eigenvalues
# (Figs. 8.5-8.6) differ.
#
# Regenerate (script-free; 0.4 rad = 22.918 deg):
#   rota sweep examples/hover/hodges_ormiston_axial_mode_used.yaml --param hover.collective_deg \
#       --values 0:22.918:21 --analysis hover -o out/v3_used
# `rota sweep` names its branches by the kinetic-energy labels of `rota hover`, which in hover
# can mislead (docs/hover-cases.md, "Mode names"); hover_sweep.py and the shipped CSV name them
# after the modes in vacuo. The shipped CSV and plots:
#   /usr/bin/python3 examples/hover/hover_cases.py v3
rota: 1
units: SI
title: Hodges-Ormiston isotropic blade, hover, modal stability with substitution, axial mode used
rotor: {blades: 4, radius: 5.0, rpm: 300, precone_deg: 0, root_offset: 0, collective_deg: 0}
blade:
  elements: 10
  pretwist_deg: {root: 0, tip: 0}
  uniform: {flap_per_rev: 1.15, lag_per_rev: 1.5, torsion_per_rev: 5.0, mass_per_length: 10.0}
  root: hingeless
aero:
  chord: 0.392699082   # pi/40 R
  lock_number: 5.0
  lift_slope: 6.283185307
  drag_coefficient: 0.01
hover: {collective_deg: 11.459, inflow: momentum}   # 0.2 rad; swept 0 to 22.918 deg (0.4 rad)
stability: {method: modal, modes: 6, axial: substitution, axial_modes: 1}
modes: {count: 8}
