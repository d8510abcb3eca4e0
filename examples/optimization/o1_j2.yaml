# Structural optimization O1 (NASA CR-4665 Chapter XI, "first configuration"): the two-cell composite
# soft-in-plane hingeless blade of examples/forward_flight/composite_two_cell_baseline.yaml (BO-105-like,
# R = 4.91 m, 425 rpm, AS4/3501-6 two-cell box spar 100 x 32 mm, 8 % R tip element), at mu = 0.3 in
# propulsive trim. The report's baseline tables are lost; this is ROTA's documented literature deck,
# with 1 % structural damping in every mode (a typical hingeless-blade value) so that the baseline is
# stable in forward flight (without it the 2L mode sits at Re s = +0.004/rev).
# Baseline: 1L 0.77, 1F 1.10, 2F 2.97, 1T 4.07, 2L 4.47 /rev in vacuo; least-damped Floquet 2L -0.040/rev.
#
# The design variables (docs/optimization.md): Lambda_h = top +Lambda_h, bottom -Lambda_h;
# Lambda_v = right (leading-edge side) +Lambda_v, left -Lambda_v, web +Lambda_v; tip sweep and
# anhedral. Run:  rota optimize examples/optimization/o1_j2.yaml -o out/o1_j2
rota: 1
units: SI
title: "Optimization O1, J2: two-cell composite soft-in-plane hingeless blade (configuration 1), mu = 0.3"
materials:
  # AS4/3501-6 graphite/epoxy, the values of the Chandra boxes (examples/chandra_cus15.yaml) in SI
  # (nu12 = 0.30 as in Chandra, Stemple & Chopra 1990).
  as4: {E1: 141.96e9, E2: 9.79e9, G12: 6.00e9, G23: 4.80e9, nu12: 0.30, nu23: 0.34, rho: 1540}
  # Lumped-equivalent non-structural mass (leading-edge weight, skin, core): not a real material.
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
flight:
  advance_ratio: 0.3
  weight_coefficient: 0.005
  flat_plate_area_ratio: 0.01
  cg: {x: 0, z: 0}
  trim: propulsive
# 8 harmonics: with 6 the coupled Newton iteration stalls at some ply angles
# (examples/forward_flight/README.md); at the baseline 6, 8 and 10 give 4/rev hub loads within 0.5 %.
solution: {modes: 8, harmonics: 8, structural_damping: 0.01}
optimization:
  design_variables:
    - {name: lambda_h, path: "sections.spar.walls.top.*.angle,-sections.spar.walls.bottom.*.angle", lower: -90, upper: 90}
    - {name: lambda_v, path: "sections.spar.walls.right.1.angle,-sections.spar.walls.left.1.angle,sections.spar.webs.0.plies.*.angle", lower: -90, upper: 90}
    - {name: sweep, path: blade.tip.sweep_deg, lower: 0, upper: 40}
    - {name: anhedral, path: blade.tip.anhedral_deg, lower: -20, upper: 20}
  objective:
    hub_loads: J2
  constraints:
    - {frequency: {mode: 1L, lower_per_rev: 0.6, upper_per_rev: 0.85}}
    - {frequency: {mode: 1T, lower_per_rev: 3.5, upper_per_rev: 5.5}}
    - {floquet: {max_real_per_rev: -0.005}}
  optimizer: {algorithm: slsqp, max_iterations: 40, tolerance: 1.0e-4}
