# Structural optimization O3 (NASA CR-4665 Chapter XI, "third configuration"): a stiff-in-plane two-cell
# composite hingeless blade: the O1 blade's rotor and aerodynamics with a wider spar (180 x 32 mm, two
# equal cells), 6 mm horizontal walls and half the non-structural mass in the vertical walls, at mu = 0.3
# in propulsive trim, 1 % structural damping in every mode.
# Baseline: 1F 1.14, 1L 1.59, 2F 3.31, 1T 4.10 /rev in vacuo; least-damped Floquet 1L -0.040/rev.
#
# The design variables (docs/optimization.md): Lambda_h = top +Lambda_h, bottom -Lambda_h;
# Lambda_v = right (leading-edge side) +Lambda_v, left -Lambda_v, web +Lambda_v; tip sweep and
# anhedral. Run:  rota optimize examples/optimization/o3_j1.yaml -o out/o3_j1
rota: 1
units: SI
title: "Optimization O3, J1: two-cell composite stiff-in-plane hingeless blade (configuration 3), mu = 0.3"
materials:
  # AS4/3501-6 graphite/epoxy, the values of the Chandra boxes (examples/chandra_cus15.yaml) in SI
  # (nu12 = 0.30 as in Chandra, Stemple & Chopra 1990).
  as4: {E1: 141.96e9, E2: 9.79e9, G12: 6.00e9, G23: 4.80e9, nu12: 0.30, nu23: 0.34, rho: 1540}
  # Lumped-equivalent non-structural mass (leading-edge weight, skin, core): not a real material.
  ballast: {E: 1.0e8, nu: 0.3, rho: 23500}
sections:
  spar:
    type: box
    width: 0.180    # chordwise (x2): wide enough for a stiff-in-plane blade
    height: 0.032   # flapwise (x3): the 12 % thick airfoil's depth
    walls:
      # horizontal walls: 6 mm (plies from the outer surface inward)
      top:    [{material: as4, thickness: 0.001, angle: 0, repeat: 6}]
      bottom: [{material: as4, thickness: 0.001, angle: 0, repeat: 6}]
      # vertical walls: 8 mm (the spar's nose and rear caps, most of the lag bending stiffness),
      # the non-structural mass ply outside
      left:   [{material: ballast, thickness: 0.0015}, {material: as4, thickness: 0.001, angle: 0, repeat: 8}]
      right:  [{material: ballast, thickness: 0.0015}, {material: as4, thickness: 0.001, angle: 0, repeat: 8}]
    webs:
      - x2: 0.0     # two equal cells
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
    hub_loads: J1
  constraints:
    - {frequency: {mode: 1L, lower_per_rev: 1.3, upper_per_rev: 1.8}}
    - {frequency: {mode: 1T, lower_per_rev: 3.5, upper_per_rev: 5.5}}
    - {floquet: {max_real_per_rev: -0.005}}
  optimizer: {algorithm: slsqp, max_iterations: 40, tolerance: 1.0e-4}
