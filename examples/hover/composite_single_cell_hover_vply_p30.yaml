# Case V4 of the report's case list (NASA CR-4665, Figs. 8.7-8.8, Table 8.2): the lag damping (real part of
# 1L) of the single-cell composite blade in hover against C_T/sigma from 0 to 0.10, vertical-wall
# ply angle Lambda_v = +30 deg (the report's legend: "ver. ply = -30 deg" and two other
# vertical-wall
# angles, illegible [S, the report's plots]; the three here are -30, 0 and +30 deg). The other angles:
# composite_single_cell_hover.yaml (0 deg) and composite_single_cell_hover_vply_m30.yaml.
# Results: examples/hover/results/v4/, docs/hover-cases.md.
#
# The blade: examples/composite_blade_single_cell.yaml (the single-cell blade of the free-vibration
# study H1, docs/studies.md; every structural parameter and its source in that file's header: a
# literature fill-in [L] for the report's lost tables, BO-105-like soft-in-plane hingeless rotor, R = 4.91 m,
# 425 rpm, AS4/3501-6 graphite/epoxy box spar 90 x 32 mm, lumped non-structural mass, 8 % R tip
# element; 1L 0.72, 1F 1.10, 2F 2.96, 2L 4.15, 1T 4.38 /rev in vacuo at zero ply angle). The blade
# definition below is that file's, unchanged except for the title, and the ply angles of the
# vertical walls (the `right` and `left` as4 entries: +30 and -30 deg).
# Layup convention (study::with_wall_angles, docs/studies.md): vertical walls Lambda_v = right
# (leading-edge side) +Lambda_v, left -Lambda_v; horizontal walls Lambda_h = top +Lambda_h,
# bottom -Lambda_h (ROTA ply angles): fibres of opposite walls parallel in space.
# Aerodynamics and hover condition [L, UCLA-type baseline]: Lock number 5.5 and
# solidity 0.07 (c = 0.27 m, the BO-105 chord, c/R = 0.055), a = 2 pi, C_d0 = 0.01, C_m0 = 0,
# x_A = 0 (aerodynamic centre on the elastic axis, the shear centre of the box). The composite
# blade's own data agree: its non-structural mass was chosen for "Lock number 5.5 with
# c = 0.27 m" (its header). With its flap inertia (I_b = 250 kg m^2) that Lock number means an
# air density of 1.40 kg/m^3, 14 % above sea level: the nondimensional Lock number is what the
# fill-in prescribes, the dimensional density only follows from it.
#
# Regenerate (script-free):
#   rota sweep examples/hover/composite_single_cell_hover_vply_p30.yaml --param hover.ct_over_sigma \
#       --values 0:0.1:11 --analysis hover -o out/v4_vply_p30
# `rota sweep` names its branches by the kinetic-energy labels of `rota hover`, which in hover
# can mislead (docs/hover-cases.md, "Mode names"); hover_sweep.py and the shipped CSV name them
# after the modes in vacuo. The shipped CSV and plots:
#   /usr/bin/python3 examples/hover/hover_cases.py v4
rota: 1
units: SI
title: Single-cell composite hingeless blade in hover (BO-105-like), vertical-wall ply +30 deg
materials:
  # AS4/3501-6 graphite/epoxy, the values of the Chandra boxes (examples/chandra_cus15.yaml) in SI
  # (a literature fill-in suggests nu12 = 0.42; 0.30 is the value of Chandra, Stemple & Chopra 1990).
  as4: {E1: 141.96e9, E2: 9.79e9, G12: 6.00e9, G23: 4.80e9, nu12: 0.30, nu23: 0.34, rho: 1540}
  # Lumped-equivalent non-structural mass (see the blade file named above): not a real material.
  ballast: {E: 1.0e8, nu: 0.3, rho: 23500}
sections:
  spar:
    type: box
    width: 0.090    # chordwise (x2), about a third of the 0.27 m chord
    height: 0.032   # flapwise (x3): the 12 % thick airfoil's depth
    walls:
      # horizontal walls: 6 mm, carry the flap bending stiffness (plies from the outer surface inward)
      top:    [{material: as4, thickness: 0.001, angle: 0, repeat: 6}]
      bottom: [{material: as4, thickness: 0.001, angle: 0, repeat: 6}]
      # vertical walls: 8 mm (the spar's nose and rear caps, most of the lag bending stiffness),
      # the non-structural mass ply outside
      left:   [{material: ballast, thickness: 0.003}, {material: as4, thickness: 0.001, angle: -30, repeat: 8}]
      right:  [{material: ballast, thickness: 0.003}, {material: as4, thickness: 0.001, angle: 30, repeat: 8}]
rotor:
  blades: 4
  # Hub centre to the blade tip along the unrolled elastic axis, the tip included
  # (beam::RotorInput): the straight part ends at radius - tip.length = 4.5172 m.
  radius: 4.91
  rpm: 425
  precone_deg: 0     # the BO-105's 2.5 deg is left out: in vacuo it would only droop the blade
  root_offset: 0.1964   # 4 % R; with 11 straight elements they are as long as the tip (0.3928 m)
  collective_deg: 0
blade:
  elements: 11
  pretwist_deg: {root: 0, tip: 0}   # untwisted (BO-105: -8 deg), so that flap and lag stay uncoupled
  stations:
    - {r: 0.1964, section: spar}
    - {r: 4.91, section: spar}
  tip: {length: 0.3928, sweep_deg: 0, anhedral_deg: 0, elements: 1}   # 8 % R, straight at baseline
  root: hingeless
aero: {solidity: 0.07, lock_number: 5.5, lift_slope: 6.283185307, drag_coefficient: 0.01}
hover: {ct_over_sigma: 0.07, inflow: momentum}
stability: {method: full, axial: kept}
modes: {count: 8}
