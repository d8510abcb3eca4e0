# Single-cell composite hingeless rotor blade: the single-cell blade of the free-vibration study
# (NASA CR-4665, Figs. 9.1-9.2; case H1; docs/studies.md). The report's baseline
# (its Table 8.2) is lost, so this is a literature fill-in: a BO-105-like
# soft-in-plane four-bladed hingeless rotor, R = 4.91 m, 425 rpm (BO-105: R = 4.91 m, c = 0.27 m,
# NACA 23012, 424-425 rpm), with a graphite/epoxy box spar and a uniform blade. Units SI.
#
# Layup convention of the study (apps/rota_study, study::with_wall_angles): every ply of a wall
# family has the same angle, the fibres of opposite walls parallel in space (CAS pairs):
#   horizontal walls, Lambda_h: top +Lambda_h, bottom -Lambda_h (ROTA angles, docs/conventions.md 4)
#     -> flap bending-torsion coupling;
#   vertical walls, Lambda_v: right (leading-edge side, +x2) +Lambda_v, left -Lambda_v
#     -> lag bending-torsion coupling.
# The baseline written here is the report's "zero ply angle" blade: every ply at 0 deg.
# Each `as4` entry is a 1.0 mm group of plies at one angle (about eight 0.127 mm plies).
#
# Non-structural mass: the spar alone weighs 2.06 kg/m, a real blade about 6.3 kg/m (Lock number
# 5.5 with c = 0.27 m). The rest (skin, core, leading-edge weight, trailing edge)
# is the `ballast` ply on the outer face of the two vertical walls: a LUMPED-EQUIVALENT material
# (density 23,500 kg/m^3, heavier than tungsten; stiffness negligible, E = 0.1 GPa), placed front
# and rear symmetrically so that the mass centre stays on the shear centre; the blade weighs
# 6.34 kg/m, with a polar mass radius of gyration of 0.040 m.
#
# Rotating frequencies at the baseline (rota_study, with Coriolis coupling): 1L 0.72, 1F 1.10,
# 2F 2.96, 2L 4.15, 1T 4.38, 3F 5.79 /rev (the report's summary: omega_F ~ 1.12, omega_L ~ 0.73,
# omega_T ~ 3-5 /rev).
rota: 1
units: SI
title: Single-cell composite hingeless blade (BO-105-like, graphite/epoxy box spar)
materials:
  # AS4/3501-6 graphite/epoxy, the values of the Chandra boxes (examples/chandra_cus15.yaml) in SI
  # (nu12 = 0.30 as in Chandra, Stemple & Chopra 1990).
  as4: {E1: 141.96e9, E2: 9.79e9, G12: 6.00e9, G23: 4.80e9, nu12: 0.30, nu23: 0.34, rho: 1540}
  # Lumped-equivalent non-structural mass (see above): not a real material.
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
      left:   [{material: ballast, thickness: 0.003}, {material: as4, thickness: 0.001, angle: 0, repeat: 8}]
      right:  [{material: ballast, thickness: 0.003}, {material: as4, thickness: 0.001, angle: 0, repeat: 8}]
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
