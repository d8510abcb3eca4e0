# Two-cell composite hingeless rotor blade: the two-cell blade of the free-vibration study
# (NASA CR-4665, Figs. 9.3-9.6 and Fig. 7.1; the report's case list case H2; docs/studies.md). The report's
# baseline (its Table 9.1) is lost, so this is a literature fill-in [L]: the
# BO-105-like soft-in-plane hingeless rotor of composite_blade_single_cell.yaml, with a wider
# graphite/epoxy box spar split into a front and a rear cell by a vertical web. Units SI.
#
# Layup convention of the study (apps/rota_study, study::with_wall_angles): every ply of a wall
# family has the same angle, the fibres of opposite walls parallel in space (CAS pairs):
#   horizontal walls, Lambda_h: top +Lambda_h, bottom -Lambda_h (ROTA angles, docs/conventions.md 4)
#     -> flap bending-torsion coupling;
#   vertical walls, Lambda_v: right (leading-edge side, +x2) +Lambda_v, left -Lambda_v, and the
#     web +Lambda_v (its fibres parallel to the right wall's) -> lag bending-torsion coupling.
# The baseline written here is the report's "zero ply angle" blade: every ply at 0 deg.
# Each `as4` entry is a 1.0 mm group of plies at one angle (about eight 0.127 mm plies).
#
# Non-structural mass: the spar alone weighs 2.1 kg/m, a real blade about 6.3 kg/m (Lock number
# 5.5 with c = 0.27 m). The rest (skin, core, leading-edge weight, trailing edge)
# is the `ballast` ply on the outer face of the front and rear walls: a LUMPED-EQUIVALENT material
# (density 23,500 kg/m^3, heavier than tungsten; stiffness negligible, E = 0.1 GPa); the blade
# weighs 6.42 kg/m. The web 10 mm ahead of the box centre puts the shear centre 0.8 mm ahead of
# the box centre, 0.6 mm ahead of the mass centre.
#
# Rotating frequencies at the baseline (rota_study, with Coriolis coupling): 1L 0.77, 1F 1.10,
# 2F 2.97, 1T 4.07, 2L 4.47, 3F 5.84 /rev (the report's plots, the report's two-cell levels: 1L 0.70-0.77,
# 1F 1.02-1.15, 2F 2.7-3.4, 1T 3.0-3.8 /rev).
rota: 1
units: SI
title: Two-cell composite hingeless blade (BO-105-like, graphite/epoxy two-cell box spar)
materials:
  # AS4/3501-6 graphite/epoxy, the values of the Chandra boxes (examples/chandra_cus15.yaml) in SI
  # (a literature fill-in suggests nu12 = 0.42; 0.30 is the value of Chandra, Stemple & Chopra 1990).
  as4: {E1: 141.96e9, E2: 9.79e9, G12: 6.00e9, G23: 4.80e9, nu12: 0.30, nu23: 0.34, rho: 1540}
  # Lumped-equivalent non-structural mass (see above): not a real material.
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
