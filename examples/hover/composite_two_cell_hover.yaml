# Cases H6 and H7 of the report's case list with the two-cell composite blade in hover, zero ply angle,
# straight tip. H6 (NASA CR-4665, Figs. 9.21-9.22, Table 9.1): real and imaginary parts of the
# hover eigenvalues against the tip sweep, 0-40 deg. H7 (Figs. 9.23-9.29): root loci of 1L, 1F, 1T
# against the vertical-wall ply angle, and of 1L, 1F, 1T, 2F against the horizontal-wall ply angle
# at tip sweep 0 (this file) and 20 deg (composite_two_cell_hover_sweep20.yaml) [S: legend
# "Lambda_s = 0 deg and Lambda_s = 20 deg"]. The report's finding (the report's stated trends, Fig. 9.28): with
# 20 deg of sweep the torsion locus crosses into positive real part for some horizontal-wall ply
# angles and not for others: ply orientation can remove the sweep-induced instability.
# Results: examples/hover/results/h6/ and h7/, docs/hover-cases.md.
#
# The blade: examples/composite_blade_two_cell.yaml (the two-cell blade of the free-vibration study
# H2, docs/studies.md; every structural parameter and its source in that file's header: a
# literature fill-in [L] for the report's lost tables, BO-105-like soft-in-plane hingeless rotor, R = 4.91 m,
# 425 rpm, AS4/3501-6 graphite/epoxy two-cell box spar 100 x 32 mm with a web, lumped
# non-structural mass, 8 % R tip element; 1L 0.77, 1F 1.10, 2F 2.97, 1T 4.07, 2L 4.47 /rev in
# vacuo at zero ply angle). The blade definition below is that file's, unchanged except for the
# title.
# Layup convention (study::with_wall_angles, docs/studies.md): horizontal walls Lambda_h = top
# +Lambda_h, bottom -Lambda_h; vertical walls Lambda_v = right (leading-edge side) +Lambda_v, left
# -Lambda_v, web +Lambda_v (ROTA ply angles): fibres of opposite walls parallel in space.
# Aerodynamics and hover condition [L, UCLA-type baseline]: Lock number 5.5 and
# solidity 0.07 (c = 0.27 m, the BO-105 chord, c/R = 0.055), a = 2 pi, C_d0 = 0.01, C_m0 = 0,
# x_A = 0 (aerodynamic centre on the elastic axis, the shear centre of the box). The composite
# blade's own data agree: its non-structural mass was chosen for "Lock number 5.5 with
# c = 0.27 m" (its header). With its flap inertia (I_b = 254 kg m^2) that Lock number means an
# air density of 1.41 kg/m^3, 15 % above sea level: the nondimensional Lock number is what the
# fill-in prescribes, the dimensional density only follows from it.
#
# Regenerate H6 (script-free):
#   rota sweep examples/hover/composite_two_cell_hover.yaml --param blade.tip.sweep_deg \
#       --values 0:40:21 --analysis hover -o out/h6
# H7 sweeps several numbers at once (top +Lambda, bottom -Lambda; right +, left -, web +), which
# `rota sweep --param` cannot (one path); examples/hover/hover_sweep.py ties them:
#   /usr/bin/python3 examples/hover/hover_sweep.py examples/hover/composite_two_cell_hover.yaml \
#       --param "sections.spar.walls.right.*.angle,-sections.spar.walls.left.*.angle,sections.spar.webs.0.plies.*.angle" \
#       --values=-90:90:73 -o out/h7_lambda_v
#   /usr/bin/python3 examples/hover/hover_sweep.py examples/hover/composite_two_cell_hover.yaml \
#       --param "sections.spar.walls.top.*.angle,-sections.spar.walls.bottom.*.angle" \
#       --values=-90:90:73 -o out/h7_lambda_h_sweep0
# `rota sweep` names its branches by the kinetic-energy labels of `rota hover`, which in hover
# can mislead (docs/hover-cases.md, "Mode names"); hover_sweep.py and the shipped CSV name them
# after the modes in vacuo. The shipped CSV and plots:
#   /usr/bin/python3 examples/hover/hover_cases.py h6 h7
rota: 1
units: SI
title: Two-cell composite hingeless blade in hover (BO-105-like), zero ply angle, straight tip
materials:
  # AS4/3501-6 graphite/epoxy, the values of the Chandra boxes (examples/chandra_cus15.yaml) in SI
  # (a literature fill-in suggests nu12 = 0.42; 0.30 is the value of Chandra, Stemple & Chopra 1990).
  as4: {E1: 141.96e9, E2: 9.79e9, G12: 6.00e9, G23: 4.80e9, nu12: 0.30, nu23: 0.34, rho: 1540}
  # Lumped-equivalent non-structural mass (see the blade file named above): not a real material.
  ballast: {E: 1.0e8, nu: 0.3, rho: 23500}
sections:
  spar:
    type: box
    width: 0.100    # chordwise (x2)
    height: 0.032   # flapwise (x3): the 12 % thick airfoil's depth
    walls:
      # horizontal walls: 5 mm (plies from the outer surface inward)
      top:    [{material: as4, thickness: 0.001, angle: 0, repeat: 5}]
      bottom: [{material: as4, thickness: 0.001, angle: 0, repeat: 5}]
      # vertical walls: 8 mm (the spar's nose and rear caps, most of the lag bending stiffness),
      # the non-structural mass ply outside
      left:   [{material: ballast, thickness: 0.003}, {material: as4, thickness: 0.001, angle: 0, repeat: 8}]
      right:  [{material: ballast, thickness: 0.003}, {material: as4, thickness: 0.001, angle: 0, repeat: 8}]
    webs:
      - x2: 0.010   # front cell 0.04 m wide, rear cell 0.05 m (between the wall faces)
        plies: [{material: as4, thickness: 0.001, angle: 0, repeat: 3}]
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
