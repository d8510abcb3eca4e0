# Cases F1-F5 of the report's case list (NASA CR-4665 Chapter X): the two-cell composite hingeless blade
# in forward flight at mu = 0.30 [S: every forward-flight result of Chapters X-XI is at mu = 0.3],
# propulsive trim, with its ply angles, tip sweep and tip anhedral varied one at a time:
#   F1 tip lag, flap and torsion response against azimuth: Lambda_h = +-15, Lambda_v = +-15,
#      Lambda_s = 10 / 20, Lambda_a = +-10 deg against the baseline;
#   F2 trim variables, F3 4/rev hub shears and moments, F4 Floquet damping of the first six modes,
#      against Lambda_h and Lambda_v (-90 to 90 deg), Lambda_s and Lambda_a;
#   F5 tip sweep combined with ply orientation: 4/rev hub loads and Floquet damping against the
#      ply angles at Lambda_s = 0 (this file) and 20 deg (composite_two_cell_sweep20.yaml).
# The report's baseline data (its Table 10.1) are lost; this is ROTA's documented
# literature deck: the blade of examples/hover/composite_two_cell_hover.yaml (cases H6, H7; the
# blade of the free-vibration study H2, examples/composite_blade_two_cell.yaml: BO-105-like
# soft-in-plane hingeless rotor, R = 4.91 m, 425 rpm, AS4/3501-6 two-cell box spar 100 x 32 mm,
# 8 % R tip element; 1L 0.76, 1F 1.10, 2F 2.96, 1T 4.05, 2L 4.52 /rev in vacuo at the hover
# reference), with the UCLA-type flight condition of soft_inplane_baseline.yaml: Lock number 5.5,
# solidity 0.07, C_W = 0.005, f / (pi R^2) = 0.01, c.g. and centre of drag at the hub.
# Layup convention (docs/studies.md): Lambda_h = top +Lambda_h, bottom -Lambda_h; Lambda_v = right
# (leading-edge side) +Lambda_v, left -Lambda_v, web +Lambda_v: fibres of opposite walls parallel
# in space. As `rota sweep` parameters (docs/user-guide.md, `rota sweep`):
#   Lambda_h: "sections.spar.walls.top.*.angle,-sections.spar.walls.bottom.*.angle"
#   Lambda_v: "sections.spar.walls.right.1.angle,-sections.spar.walls.left.1.angle,sections.spar.webs.0.plies.*.angle"
#
#   rota floquet examples/forward_flight/composite_two_cell_baseline.yaml -o out/f
#   rota sweep examples/forward_flight/composite_two_cell_baseline.yaml --param blade.tip.sweep_deg \
#       --values 0:30:7 --analysis floquet -o out/f_sweep
# All of F1-F5, with the plots: examples/forward_flight/make_composite_results.sh (results/composite/).
# This file: the baseline with the tip swept back 20 deg (F5).
rota: 1
units: SI
title: Two-cell composite hingeless blade (BO-105-like) in forward flight, mu = 0.3, zero ply angle, 20 deg tip sweep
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
  tip: {length: 0.3928, sweep_deg: 20, anhedral_deg: 0, elements: 1}   # 8 % R, swept back 20 deg
  root: hingeless
aero: {solidity: 0.07, lock_number: 5.5, lift_slope: 6.283185307, drag_coefficient: 0.01}
flight:
  advance_ratio: 0.3
  weight_coefficient: 0.005
  flat_plate_area_ratio: 0.01
  cg: {x: 0, z: 0}
  trim: propulsive
# 8 harmonics: with 6, the coupled Newton iteration stalls at |f| ~ 3e-3 for the vertical-wall ply
# angle -15 deg (examples/forward_flight/README.md); at the baseline 6, 8 and 10 harmonics give
# 4/rev hub loads within 0.5 % of each other.
solution: {modes: 8, harmonics: 8}
